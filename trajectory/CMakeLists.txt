# The trajectory outputs of `dpmsr simulate` and the exact reading of a
# double trajectory: which steps and agents are written (--every,
# --agents), the CSV writer, the HDF5 writer, and the exact comparison of
# doubles with rational bounds and extremes. It knows only the model.
#
# HDF5 (Debian's libhdf5-dev, C API) is optional: DPMSR_HDF5=AUTO uses it
# when found, ON requires it, OFF leaves it out. Without it `--hdf5` is
# refused with a message saying how to get it (hdf5_absent.cc).
set(DPMSR_HDF5 AUTO CACHE STRING "Write HDF5 trajectories (libhdf5-dev): AUTO, ON or OFF")
set_property(CACHE DPMSR_HDF5 PROPERTY STRINGS AUTO ON OFF)
if(NOT DPMSR_HDF5 MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "DPMSR_HDF5: expected AUTO, ON or OFF, got '${DPMSR_HDF5}'")
endif()
set(DPMSR_HAVE_HDF5 OFF)
if(NOT DPMSR_HDF5 STREQUAL "OFF")
  # FindHDF5 checks its C compiler wrapper with the C compiler.
  enable_language(C)
  find_package(HDF5 COMPONENTS C)
  if(HDF5_FOUND)
    set(DPMSR_HAVE_HDF5 ON)
    # Seen by the tests that read the files back with the C API.
    set_target_properties(HDF5::HDF5 PROPERTIES IMPORTED_GLOBAL TRUE)
  elseif(DPMSR_HDF5 STREQUAL "ON")
    message(FATAL_ERROR "DPMSR_HDF5=ON but HDF5 was not found (install libhdf5-dev)")
  endif()
endif()
set(DPMSR_HAVE_HDF5 ${DPMSR_HAVE_HDF5} PARENT_SCOPE)
message(STATUS "dpmsr: HDF5 trajectories ${DPMSR_HAVE_HDF5} (DPMSR_HDF5=${DPMSR_HDF5})")

# The build links FindHDF5's HDF5::HDF5, which needs the C language; the
# installed static library asks for libhdf5 through pkg-config instead
# (PkgConfig::dpmsr_hdf5, made by dpmsrConfig.cmake), so that a C++-only
# project can link it.
if(DPMSR_HAVE_HDF5)
  set(hdf5_source hdf5_writer.cc)
  set(hdf5_library $<BUILD_INTERFACE:HDF5::HDF5>)
else()
  set(hdf5_source hdf5_absent.cc)
  set(hdf5_library "")
endif()
dpmsr_add_library(NAME trajectory LAYER engines
  SOURCES csv_writer.cc exact_doubles.cc selection.cc ${hdf5_source}
  PUBLIC dpmsr::model
  PRIVATE fmt::fmt ${hdf5_library})
if(DPMSR_HAVE_HDF5)
  target_link_libraries(dpmsr_trajectory
                        INTERFACE $<INSTALL_INTERFACE:$<LINK_ONLY:PkgConfig::dpmsr_hdf5>>)
endif()
