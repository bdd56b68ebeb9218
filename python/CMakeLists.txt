# The Python module `dpmsr` (docs/python.md): the C++ extension _dpmsr
# (pybind11, module.cc) on the libraries the CLI uses, and the pure-Python
# package part (dpmsr/: NetworkX and Fraction conversions, the result
# classes, the type stubs). DPMSR_PYTHON: AUTO builds it when pybind11 and
# the headers of the interpreter DPMSR_PYTHON_EXECUTABLE are found (not
# under the sanitizers or libFuzzer, whose runtimes an interpreter does not
# load), ON requires them, OFF skips it. The package is assembled in
# ${PROJECT_BINARY_DIR}/python (PYTHONPATH for the tests) and installed into
# DPMSR_PYTHON_INSTALL_DIR.
if(DPMSR_PYTHON STREQUAL "OFF")
  return()
endif()
if(DPMSR_PYTHON STREQUAL "AUTO" AND (DPMSR_SANITIZE OR DPMSR_FUZZ))
  message(STATUS "dpmsr Python module: off under the sanitizers or libFuzzer (DPMSR_PYTHON=AUTO)")
  return()
endif()
set(quiet "")
set(required REQUIRED)
if(DPMSR_PYTHON STREQUAL "AUTO")
  set(quiet QUIET)
  set(required "")
endif()
# Debian's interpreter, whose NumPy, NetworkX and pytest the tests use (a
# pyenv shim earlier on PATH has none of them).
if(EXISTS /usr/bin/python3)
  set(default_python /usr/bin/python3)
else()
  set(default_python python3)
endif()
set(DPMSR_PYTHON_EXECUTABLE ${default_python} CACHE FILEPATH
    "The interpreter the dpmsr Python module is built for")
set(Python_EXECUTABLE ${DPMSR_PYTHON_EXECUTABLE})
find_package(Python 3.9 ${quiet} ${required} COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG ${quiet} ${required})
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "dpmsr Python module: off (pybind11-dev or the headers of "
                 "${DPMSR_PYTHON_EXECUTABLE} not found; DPMSR_PYTHON=AUTO)")
  return()
endif()
message(STATUS "dpmsr Python module: on, for ${Python_EXECUTABLE} (${Python_VERSION})")

# The libraries are static; the extension is a shared object, so their code
# is compiled position-independent.
get_property(dpmsr_libraries GLOBAL PROPERTY DPMSR_LIBRARIES)
set_target_properties(${dpmsr_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(package_dir ${PROJECT_BINARY_DIR}/python/dpmsr)
pybind11_add_module(dpmsr_python module.cc)
set_target_properties(dpmsr_python PROPERTIES OUTPUT_NAME _dpmsr LIBRARY_OUTPUT_DIRECTORY
                                                                ${package_dir})
target_link_libraries(dpmsr_python PRIVATE dpmsr::simulation dpmsr::adversaries
                      dpmsr::verification dpmsr::robustness dpmsr::reference dpmsr::claims
                      dpmsr::trajectory dpmsr::model dpmsr::warnings fmt::fmt)
set(package_files __init__.py __init__.pyi py.typed)
foreach(file ${package_files})
  configure_file(dpmsr/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# Installed as the package dpmsr under CMAKE_INSTALL_PREFIX, by default in
# Debian's layout, PREFIX/lib/python3/dist-packages (on Debian's sys.path
# for the prefix /usr); for any other prefix PYTHONPATH names the folder
# (docs/python.md).
set(DPMSR_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the package dpmsr, relative to CMAKE_INSTALL_PREFIX")
list(TRANSFORM package_files PREPEND ${package_dir}/ OUTPUT_VARIABLE installed_files)
install(TARGETS dpmsr_python LIBRARY DESTINATION ${DPMSR_PYTHON_INSTALL_DIR}/dpmsr
        COMPONENT python)
install(FILES ${installed_files} DESTINATION ${DPMSR_PYTHON_INSTALL_DIR}/dpmsr COMPONENT python)

# The module against the CLI (python/tests/test_dpmsr.py, label python).
if(DPMSR_BUILD_TESTS)
  add_test(NAME python_test
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_tests.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  math(EXPR timeout "300 * ${DPMSR_TIMEOUT_SCALE}")
  set_tests_properties(python_test PROPERTIES
    LABELS python TIMEOUT ${timeout} SKIP_RETURN_CODE 77
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;DPMSR_CLI=$<TARGET_FILE:dpmsr>;DPMSR_EXAMPLES=${PROJECT_SOURCE_DIR}/examples")
endif()
