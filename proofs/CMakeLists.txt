# Symbolic proofs with Z3 (Debian's libz3-dev, C++ API; docs/proofs.md) of
# the matrix lemmas' side conditions, about the closed-form entries of
# reference/matrix_entries.h. Used by the proof tests and the claims.
pkg_check_modules(Z3 REQUIRED IMPORTED_TARGET z3)
dpmsr_add_library(NAME proofs LAYER analyses
  SOURCES matrix_proofs.cc
  PUBLIC dpmsr::model
  PRIVATE dpmsr::reference PkgConfig::Z3 fmt::fmt)
