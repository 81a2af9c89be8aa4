cmake_minimum_required(VERSION 3.22)
project(hydrofrac VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the simulator is useless in Debug for real scenes.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HYDROFRAC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HYDROFRAC_BUILD_BENCH "Build the benchmarks" ON)
option(HYDROFRAC_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# As waLBerla's WALBERLA_OPTIMIZE_FOR_LOCALHOST: the lattice kernels need the CPU's vector
# units (AVX2/FMA: 26 -> 44 MLUPS on 1024^2, docs/performance.md). Turn off for binaries that
# must run on other CPUs than the one that built them.
option(HYDROFRAC_NATIVE "Optimise for the CPU of the build machine (-march=native)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(HYDROFRAC_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native HYDROFRAC_HAS_MARCH_NATIVE)
  if(HYDROFRAC_HAS_MARCH_NATIVE)
    # No fused multiply-add contraction: the vectorised row kernel and the per-cell routine
    # must give the same bits (tests/verification/fluid/lattice_test.cpp), whichever the
    # compiler fuses where.
    add_compile_options(-march=native -mno-avx512f -ffp-contract=off)
  endif()
endif()
option(HYDROFRAC_FUZZ "Build the libFuzzer harnesses (clang; scripts/fuzz.sh)" OFF)
if(HYDROFRAC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HYDROFRAC_FUZZ needs clang (libFuzzer): configure with CXX=clang++ (scripts/fuzz.sh)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HYDROFRAC_SANITIZE)
  # UB aborts (instead of printing and going on) so that a test run under the preset fails on it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# All executables land in one folder so the coupler finds the participants beside itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(FlatBuffers REQUIRED)
find_package(cppzmq REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Gmsh ships no CMake package on Debian: find its C++ API by hand (package libgmsh-dev).
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)

add_subdirectory(messages)   # protocol schemas, codec, transport, participant runtime
add_subdirectory(output)     # HDF5 arrays and XDMF for what users open
add_subdirectory(solid)      # solid participants
add_subdirectory(fluid)      # fluid participants
add_subdirectory(coupler)    # the coupler library and process

if(HYDROFRAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HYDROFRAC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HYDROFRAC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
