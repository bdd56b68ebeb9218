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
set(DPMSR_LAYERS model engines analyses studies claims testing cli)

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
  if(L_INTERFACE)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${root})
    target_link_libraries(${target} INTERFACE ${L_PUBLIC})
  else()
    add_library(${target} ${L_SOURCES})
    target_include_directories(${target} PUBLIC ${root})
    target_link_libraries(${target} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE} dpmsr::warnings)
  endif()
  add_library(dpmsr::${L_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES DPMSR_LAYER ${L_LAYER} DPMSR_FOLDER ${folder})
  set_property(GLOBAL APPEND PROPERTY DPMSR_LIBRARIES ${target})
endfunction()

# dpmsr_add_executable(NAME <name> SOURCES <files...> [LIBS <libs...>]):
# an executable built with the project's warnings and seen by the layering
# check.
function(dpmsr_add_executable)
  cmake_parse_arguments(E "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${E_NAME} ${E_SOURCES})
  target_link_libraries(${E_NAME} PRIVATE ${E_LIBS} dpmsr::warnings)
  set_property(GLOBAL APPEND PROPERTY DPMSR_EXECUTABLES ${E_NAME})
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
