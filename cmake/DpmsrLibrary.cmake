# dpmsr_add_library(NAME <name> LAYER <layer> [INTERFACE]
#                   [SOURCES <files...>] [PUBLIC <libs...>] [PRIVATE <libs...>])
#
# The one helper that defines a project library: target dpmsr_<name> with
# the alias dpmsr::<name>, in layer <layer> (one of DPMSR_LAYERS, lowest
# first). Its include root exports only its own folder: a directory in the
# build tree holding one link, <folder> -> this source folder, so that
# `#include "<folder>/x.h"` compiles only in targets that link the library.
# The layering check (cmake/check_layering.py, ctest test layering_check)
# reads what this helper records.
#
# Every library outside the testing layer is also installed (`cmake
# --install`): the library into CMAKE_INSTALL_LIBDIR, every header of its
# folder into CMAKE_INSTALL_INCLUDEDIR/dpmsr/<folder>/ (so that installed
# code includes "<folder>/x.h" as the tree does), and the target into the
# export set dpmsrTargets as dpmsr::<name> (dpmsr_install_package writes
# the package). The project's warnings stay in the build tree.
set(DPMSR_LAYERS model distribution engines analyses studies claims testing cli)
set(DPMSR_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/dpmsr)
set(DPMSR_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/dpmsr)

function(dpmsr_add_library)
  cmake_parse_arguments(L "INTERFACE" "NAME;LAYER" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(NOT L_LAYER IN_LIST DPMSR_LAYERS)
    message(FATAL_ERROR "dpmsr_add_library(${L_NAME}): LAYER must be one of ${DPMSR_LAYERS}")
  endif()
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(root ${PROJECT_BINARY_DIR}/include_roots/${L_NAME})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${folder} SYMBOLIC)
  set(target dpmsr_${L_NAME})
  set(includes $<BUILD_INTERFACE:${root}> $<INSTALL_INTERFACE:${DPMSR_INSTALL_INCLUDEDIR}>)
  if(L_INTERFACE)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${includes})
    target_link_libraries(${target} INTERFACE ${L_PUBLIC})
  else()
    add_library(${target} ${L_SOURCES})
    target_include_directories(${target} PUBLIC ${includes})
    target_link_libraries(${target} PUBLIC ${L_PUBLIC}
                          PRIVATE ${L_PRIVATE} $<BUILD_INTERFACE:dpmsr::warnings>)
  endif()
  add_library(dpmsr::${L_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES DPMSR_LAYER ${L_LAYER} DPMSR_FOLDER ${folder}
                                             EXPORT_NAME ${L_NAME})
  set_property(GLOBAL APPEND PROPERTY DPMSR_LIBRARIES ${target})
  if(NOT L_LAYER STREQUAL "testing")
    install(TARGETS ${target} EXPORT dpmsrTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
            RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
    install(FILES ${headers} DESTINATION ${DPMSR_INSTALL_INCLUDEDIR}/${folder})
  endif()
endfunction()

# dpmsr_add_executable(NAME <name> SOURCES <files...> [LIBS <libs...>]
#                      [INSTALL]):
# an executable built with the project's warnings and seen by the layering
# check; with INSTALL, `cmake --install` puts it into CMAKE_INSTALL_BINDIR.
function(dpmsr_add_executable)
  cmake_parse_arguments(E "INSTALL" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${E_NAME} ${E_SOURCES})
  target_link_libraries(${E_NAME} PRIVATE ${E_LIBS} dpmsr::warnings)
  set_property(GLOBAL APPEND PROPERTY DPMSR_EXECUTABLES ${E_NAME})
  if(E_INSTALL)
    install(TARGETS ${E_NAME} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endfunction()

# dpmsr_install_package(): installs the CMake package of the libraries that
# dpmsr_add_library installed, into DPMSR_INSTALL_CMAKEDIR:
# dpmsrConfig.cmake (cmake/dpmsrConfig.cmake.in: finds the libraries'
# dependencies, then loads the targets), dpmsrConfigVersion.cmake (the
# project's version; a 0.y release accepts requests of the same 0.y, as
# minor versions may change the interface), the exported targets
# dpmsrTargets.cmake with the namespace dpmsr::, and the find module of
# each dependency that has no package of its own (cmake/FindCaDiCaL.cmake).
# Call once, after every library is defined.
function(dpmsr_install_package)
  include(CMakePackageConfigHelpers)
  set(dir ${PROJECT_BINARY_DIR}/package)
  # Substituted into the config: the static dpmsr::trajectory links libhdf5
  # only when the build found it (trajectory/CMakeLists.txt).
  set(DPMSR_PKG_CONFIG_HDF5 "")
  if(DPMSR_HAVE_HDF5)
    set(DPMSR_PKG_CONFIG_HDF5 dpmsr_hdf5:hdf5:libhdf5-dev)
  endif()
  # Likewise dpmsr::distributed links Open MPI's C library only in an MPI
  # build (distributed/CMakeLists.txt).
  set(DPMSR_PKG_CONFIG_MPI "")
  if(DPMSR_HAVE_MPI)
    set(DPMSR_PKG_CONFIG_MPI dpmsr_mpi:ompi-c:libopenmpi-dev)
  endif()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/dpmsrConfig.cmake.in
                                ${dir}/dpmsrConfig.cmake
                                INSTALL_DESTINATION ${DPMSR_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${dir}/dpmsrConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${dir}/dpmsrConfig.cmake ${dir}/dpmsrConfigVersion.cmake
                ${PROJECT_SOURCE_DIR}/cmake/FindCaDiCaL.cmake
          DESTINATION ${DPMSR_INSTALL_CMAKEDIR})
  install(EXPORT dpmsrTargets NAMESPACE dpmsr:: DESTINATION ${DPMSR_INSTALL_CMAKEDIR})
endfunction()

# Writes ${PROJECT_BINARY_DIR}/layering.json: for every library and
# executable, its folder, sources, layer and direct links (public and
# private), for cmake/check_layering.py. Call once, after every target is
# defined.
function(dpmsr_write_layering_manifest)
  get_property(libraries GLOBAL PROPERTY DPMSR_LIBRARIES)
  get_property(executables GLOBAL PROPERTY DPMSR_EXECUTABLES)
  set(entries "")
  foreach(target ${libraries} ${executables})
    get_target_property(type ${target} TYPE)
    get_target_property(dir ${target} SOURCE_DIR)
    set(sources "")
    set(links "")
    set(public "")
    if(type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(public ${target} INTERFACE_LINK_LIBRARIES)
    else()
      get_target_property(sources ${target} SOURCES)
      get_target_property(links ${target} LINK_LIBRARIES)
      get_target_property(public ${target} INTERFACE_LINK_LIBRARIES)
    endif()
    foreach(var sources links public)
      if(NOT ${var})
        set(${var} "")
      endif()
      set(quoted "")
      foreach(item ${${var}})
        # Aliases name their target; generator expressions are kept as text.
        if(TARGET ${item})
          get_target_property(aliased ${item} ALIASED_TARGET)
          if(aliased)
            set(item ${aliased})
          endif()
        endif()
        string(REPLACE "\\" "\\\\" item "${item}")
        string(REPLACE "\"" "\\\"" item "${item}")
        list(APPEND quoted "\"${item}\"")
      endforeach()
      list(JOIN quoted ", " ${var}_json)
    endforeach()
    set(layer "")
    set(folder "")
    if(NOT target IN_LIST executables)
      get_target_property(layer ${target} DPMSR_LAYER)
      get_target_property(folder ${target} DPMSR_FOLDER)
    endif()
    string(APPEND entries "  \"${target}\": {\"kind\": \"${type}\", \"dir\": \"${dir}\", "
           "\"layer\": \"${layer}\", \"folder\": \"${folder}\",\n"
           "    \"sources\": [${sources_json}],\n    \"links\": [${links_json}],\n"
           "    \"public\": [${public_json}]},\n")
  endforeach()
  string(REGEX REPLACE ",\n$" "\n" entries "${entries}")
  list(JOIN DPMSR_LAYERS "\", \"" layers)
  file(WRITE ${PROJECT_BINARY_DIR}/layering.json
       "{\"source_dir\": \"${PROJECT_SOURCE_DIR}\",\n \"layers\": [\"${layers}\"],\n"
       " \"targets\": {\n${entries} }}\n")
endfunction()
