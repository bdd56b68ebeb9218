# Unit tests (label unit), `dpmsr reproduce` end to end (label reproduce),
# the symbolic proofs (label proof) and the mutation harness's CI subset
# (label mutation).
add_subdirectory(model)
add_subdirectory(reference)
add_subdirectory(reproduce)
add_subdirectory(robustness)
add_subdirectory(optimized)
add_subdirectory(engines)
add_subdirectory(trajectory)
add_subdirectory(crosscheck)
add_subdirectory(cli)
add_subdirectory(adversaries)
add_subdirectory(verification)
add_subdirectory(claims)
add_subdirectory(proofs)
add_subdirectory(mutation)
add_subdirectory(distributed)

# The installed package (label package; docs/library.md): `cmake --install`
# of this build into a fresh prefix, the installed binary run, then
# tests/consumer/ configured with find_package(dpmsr) against that prefix,
# built and run. Not in sanitized builds, whose libraries need the
# sanitizers' runtime. Measured: 62 s with a cold compiler cache on the
# 2-core machine at a load average of 10-13 (15 s of CPU, nearly all the
# consumer's two files).
if(NOT DPMSR_SANITIZE)
  add_test(NAME package_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer
                   -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DVERSION=${PROJECT_VERSION}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(package_consumer PROPERTIES LABELS package TIMEOUT 300)
endif()
