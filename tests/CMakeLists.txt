# Unit tests (ctest label unit).
add_subdirectory(model)
add_subdirectory(reference)
add_subdirectory(robustness)
add_subdirectory(optimized)
