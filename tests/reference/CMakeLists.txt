# Unit tests of the exact engine, its trimming rule and matrix forms, and the
# exact engine against an independent Python fractions model. The trimming
# test also runs on the double engine's trimming kernel (dpmsr::optimized).
dpmsr_add_test(NAME trimming_test SOURCES trimming_test.cc LABEL unit
               LIBS dpmsr::reference dpmsr::optimized)
dpmsr_add_test(NAME exact_engine_test SOURCES exact_engine_test.cc LABEL unit LIBS dpmsr::reference)
add_test(NAME python_cross_check
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/python_cross_check.sh $<TARGET_FILE:dpmsr> ${PROJECT_SOURCE_DIR})
set_tests_properties(python_cross_check PROPERTIES LABELS unit TIMEOUT 120)
dpmsr_add_test(NAME matrix_forms_test SOURCES matrix_forms_test.cc LABEL unit LIBS dpmsr::reference)
