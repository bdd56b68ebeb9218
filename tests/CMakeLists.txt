# Unit tests (label unit) and the paper's numerical example (label reproduce).
add_subdirectory(model)
add_subdirectory(reference)
add_subdirectory(reproduce)
add_subdirectory(robustness)
add_subdirectory(optimized)
add_subdirectory(cli)
add_subdirectory(adversaries)
add_subdirectory(verification)
