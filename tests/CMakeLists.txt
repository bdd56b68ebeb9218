# Unit tests (ctest label unit).
add_subdirectory(robustness)
add_subdirectory(optimized)
