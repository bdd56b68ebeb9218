# The theorems as properties under the omniscient adversaries, one suite
# named after the claims (theorem_properties.cc); the generators of
# decided-robustness graphs and attacks are in properties/attack_generators.h.
dpmsr_add_test(NAME theorem_properties SOURCES theorem_properties.cc LABEL property
               LIBS dpmsr::adversaries dpmsr::crosscheck dpmsr::generators
               RC_PARAMS "seed=20261217 max_success=1000")
