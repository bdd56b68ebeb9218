# Small-scope exhaustive checking of the theorems over whole graph families
# (docs/verification.md): each graph's class decided exactly, then the
# checks its class implies, against the adversary library.
dpmsr_add_library(NAME verification LAYER studies
  SOURCES verify.cc certified.cc
  PUBLIC dpmsr::model
  PRIVATE dpmsr::adversaries dpmsr::optimized dpmsr::reference dpmsr::robustness fmt::fmt)
