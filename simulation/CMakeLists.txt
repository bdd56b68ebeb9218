# The run of `dpmsr simulate` below the CLI: a scenario stepped on the exact
# or the fast engine with the safety watch, its trajectory outputs, the
# progress line (shared with `dpmsr verify`) and the summary on stderr.
# Adaptive adversaries run on the exact engine first (adversaries), so the
# library sits in the studies layer.
# OpenMP: the per-step safety check runs across the engine's threads.
find_package(OpenMP REQUIRED COMPONENTS CXX)
dpmsr_add_library(NAME simulation LAYER studies
  SOURCES progress_line.cc simulation.cc
  PUBLIC dpmsr::model dpmsr::trajectory
  PRIVATE dpmsr::adversaries dpmsr::optimized dpmsr::reference OpenMP::OpenMP_CXX
          nlohmann_json::nlohmann_json fmt::fmt)
