# RapidCheck property suites (ctest label property).
add_subdirectory(robustness)
add_subdirectory(optimized)
