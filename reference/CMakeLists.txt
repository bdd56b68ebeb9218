# The exact reference engine (rationals, GMP), the matrix forms of the
# lemmas and the safety intervals.
dpmsr_add_library(NAME reference LAYER engines
  SOURCES exact_engine.cc safety_interval.cc matrix_forms.cc
  PUBLIC dpmsr::model Eigen3::Eigen)
