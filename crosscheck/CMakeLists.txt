# The differential check of the two double engines (fast and naive) against
# the exact engine, a test oracle used by the tests and properties
# (crosscheck/differential.h).
dpmsr_add_library(NAME crosscheck LAYER analyses
  SOURCES differential.cc
  PUBLIC dpmsr::model PRIVATE dpmsr::reference dpmsr::optimized)
