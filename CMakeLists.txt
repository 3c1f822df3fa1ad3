# fdas: fictitious domain / active strain FSI on deal.II.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4.0 QUIET HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT ${deal.II_FOUND})
  message(FATAL_ERROR
    "\n*** deal.II >= 9.4 was not found. On Debian 12 run scripts/install-dependencies"
    " (it installs libdeal.ii-dev), or pass -DDEAL_II_DIR=/path/to/deal.II.\n")
endif()

# Check every deal.II feature fdas relies on and list all missing ones at once.
set(_fdas_missing "")
foreach(_feature MPI TRILINOS P4EST UMFPACK)
  if(NOT DEAL_II_WITH_${_feature})
    list(APPEND _fdas_missing "DEAL_II_WITH_${_feature}")
  endif()
endforeach()
if(NOT DEAL_II_TRILINOS_WITH_SACADO)
  list(APPEND _fdas_missing "DEAL_II_TRILINOS_WITH_SACADO")
endif()
if(_fdas_missing)
  message(FATAL_ERROR
    "\n*** The deal.II found at ${DEAL_II_PATH} lacks features fdas needs:\n"
    "***   ${_fdas_missing}\n"
    "*** Use Debian's libdeal.ii-dev (scripts/install-dependencies) or rebuild deal.II with them.\n")
endif()

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

deal_ii_initialize_cached_variables()
project(fdas CXX)

find_path(FFTW_INCLUDE_DIR fftw3.h)
find_library(FFTW_LIBRARY fftw3)
find_library(FFTW_MPI_LIBRARY fftw3_mpi)
find_library(FFTW_THREADS_LIBRARY fftw3_threads)
if(NOT FFTW_INCLUDE_DIR OR NOT FFTW_LIBRARY OR NOT FFTW_MPI_LIBRARY)
  message(FATAL_ERROR
    "\n*** FFTW 3 with its MPI part was not found (fftw3.h, libfftw3, libfftw3_mpi).\n"
    "*** On Debian 12: scripts/install-dependencies (libfftw3-dev libfftw3-mpi-dev).\n")
endif()

# zlib compresses the binary VTK output (deal.II links it too).
find_package(ZLIB REQUIRED)

# Sources are collected by area; a new plugin is one new .cc file, found on the next cmake run.
file(GLOB_RECURSE FDAS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM FDAS_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)

# A shared library: self-registering plugins would be dropped from a static archive.
add_library(fdas_lib SHARED ${FDAS_SOURCES})
set_target_properties(fdas_lib PROPERTIES OUTPUT_NAME fdas)
target_include_directories(fdas_lib PUBLIC ${CMAKE_SOURCE_DIR}/include ${FFTW_INCLUDE_DIR})
deal_ii_setup_target(fdas_lib)
# The toolchain links with --as-needed: an executable that calls nothing in
# libfdas directly (a test using plugins only through their registries) would
# drop the library and with it every self-registering plugin.
target_link_options(fdas_lib INTERFACE "LINKER:--no-as-needed")
target_link_libraries(fdas_lib ${FFTW_MPI_LIBRARY} ${FFTW_LIBRARY} ZLIB::ZLIB)
if(FFTW_THREADS_LIBRARY)
  target_link_libraries(fdas_lib ${FFTW_THREADS_LIBRARY})
endif()

add_executable(fdas ${CMAKE_SOURCE_DIR}/source/main.cc)
deal_ii_setup_target(fdas)
target_link_libraries(fdas fdas_lib)
target_compile_definitions(fdas_lib PUBLIC FDAS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# deal.II 9.4's headers include <boost/bind.hpp>, which prints a deprecation
# message about its global placeholders (_1, _2, ...) in every build; deal.II
# relies on them, so keep them and silence the message (also in the tests).
target_compile_definitions(fdas_lib PUBLIC BOOST_BIND_GLOBAL_PLACEHOLDERS)

# The parameter reference, doc/parameters.md in the build tree: written from
# `fdas --print-parameters 2` and `3` whenever fdas changes, so it is never out
# of date and a new plugin touches no committed file.
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/doc/parameters.md
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/generate_parameter_doc.py
          --fdas $<TARGET_FILE:fdas> --output ${CMAKE_BINARY_DIR}/doc/parameters.md
  DEPENDS fdas fdas_lib ${CMAKE_SOURCE_DIR}/scripts/generate_parameter_doc.py
  COMMENT "Writing the parameter reference doc/parameters.md"
  VERBATIM)
add_custom_target(parameters-doc ALL DEPENDS ${CMAKE_BINARY_DIR}/doc/parameters.md)

enable_testing()
add_subdirectory(tests)
add_subdirectory(benchmarks)
