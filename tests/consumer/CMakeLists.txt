# A project outside dpmsr, built against its installed package by the ctest
# test package_consumer (run_consumer.cmake): find_package(dpmsr) from the
# prefix given in CMAKE_PREFIX_PATH, every library target linked, every
# installed header compiled, and consumer.cc run.
cmake_minimum_required(VERSION 3.25)
project(dpmsr_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(dpmsr 0.1 REQUIRED)
message(STATUS "dpmsr ${dpmsr_VERSION} from ${dpmsr_DIR}")

# Every library a user may link, each with its folder of headers; the
# testing layer's libraries are not part of the package.
set(libraries model distributed reference optimized robustness trajectory crosscheck proofs
              adversaries verification simulation claims cli)
get_target_property(include_dir dpmsr::model INTERFACE_INCLUDE_DIRECTORIES)
foreach(library IN LISTS libraries)
  if(NOT TARGET dpmsr::${library})
    message(FATAL_ERROR "dpmsr::${library}: not a target of the installed package")
  endif()
  file(GLOB headers ${include_dir}/${library}/*.h)
  if(NOT headers)
    message(FATAL_ERROR "dpmsr::${library}: no headers in ${include_dir}/${library}/")
  endif()
endforeach()
foreach(testing IN ITEMS test_support generators)
  if(TARGET dpmsr::${testing})
    message(FATAL_ERROR "dpmsr::${testing}: a test-only library is in the installed package")
  endif()
endforeach()

# One translation unit including every installed header: each must find
# what it includes among the installed headers and the dependencies.
file(GLOB_RECURSE installed_headers RELATIVE ${include_dir} ${include_dir}/*.h)
set(all_headers_source "// Every header installed under ${include_dir}.\n")
foreach(header IN LISTS installed_headers)
  string(APPEND all_headers_source "#include \"${header}\"\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cc "${all_headers_source}")

list(TRANSFORM libraries PREPEND dpmsr:: OUTPUT_VARIABLE targets)
add_executable(consumer consumer.cc ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cc)
target_link_libraries(consumer PRIVATE ${targets})
target_compile_options(consumer PRIVATE -Wall -Wextra)
