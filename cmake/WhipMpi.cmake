# The optional MPI engine of the sweep runner (apps/mpi). WHIP_WITH_MPI: AUTO
# (default: use MPI when found), ON (required; .ci/run passes it) or OFF.
# Sets WHIP_HAVE_MPI.
set(WHIP_WITH_MPI AUTO CACHE STRING "Build the MPI engine of whip sweep: AUTO, ON or OFF")
set_property(CACHE WHIP_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
set(WHIP_HAVE_MPI OFF)

if(WHIP_WITH_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS CXX QUIET)
elseif(WHIP_WITH_MPI)
  find_package(MPI COMPONENTS CXX REQUIRED)
endif()

if(MPI_CXX_FOUND AND TARGET MPI::MPI_CXX)
  set(WHIP_HAVE_MPI ON)
  find_program(WHIP_MPIEXEC NAMES mpirun mpiexec HINTS ${MPI_CXX_COMPILER_DIRECTORY})
  message(STATUS "MPI ${MPI_CXX_VERSION} found: building the MPI sweep engine (apps/mpi); launcher ${WHIP_MPIEXEC}")
else()
  message(STATUS "MPI NOT FOUND (WHIP_WITH_MPI=${WHIP_WITH_MPI}): whip sweep runs on threads only "
                 "(Debian: libopenmpi-dev openmpi-bin)")
endif()
