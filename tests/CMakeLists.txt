# Unit tests (label unit), `dpmsr reproduce` end to end (label reproduce) and
# the symbolic proofs (label proof).
add_subdirectory(model)
add_subdirectory(reference)
add_subdirectory(reproduce)
add_subdirectory(robustness)
add_subdirectory(optimized)
add_subdirectory(cli)
add_subdirectory(adversaries)
add_subdirectory(verification)
add_subdirectory(claims)
add_subdirectory(proofs)
