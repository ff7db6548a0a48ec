cmake_minimum_required(VERSION 3.20)
project(libMPS VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(MPS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MPS_BUILD_TESTS "Build the test suite" ON)
option(MPS_BUILD_BENCHMARKS "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(MPS_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# IOParallelXML: the pieces and .pvtp summary of a decomposed run's output (io/VTKWriter)
# IOGeometry, IOLegacy, FiltersCore, FiltersGeneral: the surfaces of constant/triSurface (STL,
# OBJ, VTP, VTK read; cleaned, checked for holes, cut by a 2-D case's plane; written as drawn,
# a 2-D section filled by the contour triangulator)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOParallelXML
                                       IOGeometry IOLegacy FiltersCore FiltersGeneral)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
# hypre (Debian's libhypre-dev: headers in /usr/include/hypre, no pkg-config file), built with
# MPI; only its C interface is used, so MPI's C++ bindings are left out
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)

add_subdirectory(libMPS)
add_subdirectory(applications)

if(MPS_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(MPS_BUILD_BENCHMARKS AND EXISTS ${CMAKE_SOURCE_DIR}/benchmarks/CMakeLists.txt)
    add_subdirectory(benchmarks)
endif()
