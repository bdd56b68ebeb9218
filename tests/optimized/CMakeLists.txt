# What only the fast double engine does: the paper's examples against the
# exact engine, threads, huge values and the forward error bound.
find_package(OpenMP REQUIRED COMPONENTS CXX)
dpmsr_add_test(NAME fast_engine_test SOURCES fast_engine_test.cc LABEL unit
               LIBS dpmsr::optimized dpmsr::reference dpmsr::crosscheck dpmsr::test_support
                    fmt::fmt OpenMP::OpenMP_CXX)
# The kernel paths (scalar and each Highway target): the group kernels
# against the reference rule, exhaustively on small ternary vectors and on
# random doubles; whole trajectories bit-identical across paths.
dpmsr_add_test(NAME trimming_kernel_test SOURCES trimming_kernel_test.cc LABEL unit
               LIBS dpmsr::optimized dpmsr::reference)
dpmsr_add_test(NAME kernel_paths_test SOURCES kernel_paths_test.cc LABEL unit
               LIBS dpmsr::optimized)
# The synchronous step written independently in NumPy
# (bench/optimized/numpy_step.py, the benchmark's comparison) against
# `dpmsr simulate --engine fast` step by step, at f = 2 and f = 5. Debian's
# python3, where python3-numpy is installed.
foreach(case "10;2" "20;5")
  list(GET case 0 degree)
  list(GET case 1 f)
  add_test(NAME numpy_step_agrees_k${degree}_f${f}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/optimized/numpy_step.py check
                   --dpmsr $<TARGET_FILE:dpmsr> --n 500 --degree ${degree} --f ${f})
  set_tests_properties(numpy_step_agrees_k${degree}_f${f} PROPERTIES LABELS unit TIMEOUT 60
                       SKIP_RETURN_CODE 77)
endforeach()
