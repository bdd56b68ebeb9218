# Unit tests (label unit), `dpmsr reproduce` end to end (label reproduce),
# the symbolic proofs (label proof) and the mutation harness's CI subset
# (label mutation).
add_subdirectory(model)
add_subdirectory(reference)
add_subdirectory(reproduce)
add_subdirectory(robustness)
add_subdirectory(optimized)
add_subdirectory(engines)
add_subdirectory(trajectory)
add_subdirectory(crosscheck)
add_subdirectory(cli)
add_subdirectory(adversaries)
add_subdirectory(verification)
add_subdirectory(claims)
add_subdirectory(proofs)
add_subdirectory(mutation)
