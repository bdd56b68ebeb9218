# The adaptive adversaries choosing from double positions against the
# exact search (docs/benchmarks.md, "Certified verification").
dpmsr_add_executable(NAME adversary_spreads SOURCES adversary_spreads.cc
                     LIBS dpmsr::verification dpmsr::adversaries dpmsr::reference
                     dpmsr::robustness dpmsr::test_support fmt::fmt)
