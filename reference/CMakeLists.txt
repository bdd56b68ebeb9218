# The exact reference engine (rationals, GMP), the matrix forms of the
# lemmas and the safety intervals.
add_library(dpmsr_reference
  exact_engine.cc
  safety_interval.cc
  matrix_forms.cc
)
add_library(dpmsr::reference ALIAS dpmsr_reference)
target_link_libraries(dpmsr_reference PUBLIC dpmsr::model Eigen3::Eigen)
