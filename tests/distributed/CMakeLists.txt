# The single-process distribution and the resumable outputs (unit).
dpmsr_add_test(NAME distribution_test SOURCES distribution_test.cc LABEL unit
               LIBS dpmsr::distributed dpmsr::model)

# dpmsr verify and stream robustness on MPI ranks against one process
# (label mpi; only in an MPI build): identical outputs and counterexamples
# at -np 2 and 3, a rank killed then --resume, cut outputs resumed, bad
# input exiting 2 on every rank with one error line. Needs nauty-geng.
# Measured: 94-148 s wall (32 s CPU) in Release on the 2-core machine at a
# load average of 13; at a load average of 25-29 it ran past the 600 s
# timeout.
if(DPMSR_HAVE_MPI)
  add_test(NAME mpi_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.py
                   $<TARGET_FILE:dpmsr> ${DPMSR_MPIEXEC}
                   ${PROJECT_SOURCE_DIR}/tests/verification/digraphs5.d6
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(mpi_test PROPERTIES LABELS mpi TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
