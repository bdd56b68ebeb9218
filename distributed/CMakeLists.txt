# Distributing a stream of work items over processes (distribution.h): one
# process, or MPI ranks when built with DPMSR_MPI and launched by mpirun or
# srun; and the resumable outputs of the streams (resume.h).
set(sources distribution.cc resume.cc)
if(DPMSR_HAVE_MPI)
  list(APPEND sources mpi_distribution.cc)
endif()
dpmsr_add_library(NAME distributed LAYER distribution
  SOURCES ${sources}
  PUBLIC dpmsr::model
  PRIVATE fmt::fmt Threads::Threads)
# The build links FindMPI's MPI::MPI_C, which needs the C language; the
# installed static library asks for Open MPI's C library through pkg-config
# instead (PkgConfig::dpmsr_mpi, made by dpmsrConfig.cmake), so that a
# C++-only project can link it.
if(DPMSR_HAVE_MPI)
  target_link_libraries(dpmsr_distributed PRIVATE $<BUILD_INTERFACE:MPI::MPI_C>
                        INTERFACE $<INSTALL_INTERFACE:$<LINK_ONLY:PkgConfig::dpmsr_mpi>>)
  # The C API only (mpi.h from C++ would pull in the deprecated C++ bindings).
  target_compile_definitions(dpmsr_distributed PRIVATE DPMSR_HAVE_MPI=1 OMPI_SKIP_MPICXX=1
                                                       MPICH_SKIP_MPICXX=1)
endif()
