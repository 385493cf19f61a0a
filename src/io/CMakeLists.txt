# granhydro_io: host code that reads and writes files (HDF5 snapshots and checkpoints, XDMF, CSV
# logs, the durable-replace protocol). A leaf: it includes nothing of granhydro outside io/.
add_library(granhydro_io STATIC
  durable_file.cpp
  hdf5_util.cpp
  hdf5_parallel.cpp
  snapshot.cpp
  xdmf_series.cpp
  checkpoint.cpp
  checkpoint_read.cpp
  checkpoint_integrity.cpp
  csv_log.cpp
)
target_include_directories(granhydro_io PUBLIC ${PROJECT_SOURCE_DIR}/include)

# HDF5 linked statically (with szip/aec/zlib): the binary then needs only libstdc++, libgomp,
# libgcc_s and glibc (plus the CUDA driver), e.g. to carry it to a GPU machine without Debian's
# packages. The static archive does not pull in the ROS3 driver, so no curl/crypto either.
option(GRANHYDRO_HDF5_STATIC "Link HDF5, szip, aec and zlib statically" OFF)
set(GRANHYDRO_HDF5_LINK ${HDF5_C_LIBRARIES})
if(GRANHYDRO_HDF5_STATIC)
  list(GET HDF5_C_LIBRARIES 0 _h5)
  get_filename_component(_h5dir "${_h5}" DIRECTORY)
  find_library(GRANHYDRO_HDF5_A NAMES libhdf5.a libhdf5_serial.a HINTS ${_h5dir} REQUIRED)
  find_library(GRANHYDRO_SZ_A NAMES libsz.a)
  find_library(GRANHYDRO_AEC_A NAMES libaec.a)
  find_library(GRANHYDRO_Z_A NAMES libz.a REQUIRED)
  set(GRANHYDRO_HDF5_LINK ${GRANHYDRO_HDF5_A})
  foreach(_a GRANHYDRO_SZ_A GRANHYDRO_AEC_A)
    if(${_a})
      list(APPEND GRANHYDRO_HDF5_LINK ${${_a}})
    endif()
  endforeach()
  list(APPEND GRANHYDRO_HDF5_LINK ${GRANHYDRO_Z_A} ${CMAKE_DL_LIBS} m)
  message(STATUS "granhydro: HDF5 linked statically: ${GRANHYDRO_HDF5_LINK}")
endif()
target_include_directories(granhydro_io PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(granhydro_io PUBLIC ${GRANHYDRO_HDF5_LINK} PRIVATE granhydro_warnings)
if(HDF5_IS_PARALLEL)
  if(NOT TARGET MPI::MPI_C)
    find_package(MPI REQUIRED COMPONENTS C)
  endif()
  target_link_libraries(granhydro_io PUBLIC MPI::MPI_C)  # parallel HDF5's headers include <mpi.h>
endif()
