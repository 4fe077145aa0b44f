cmake_minimum_required(VERSION 3.18)
project(NamiSPH VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

# A build of the dictionary fuzzer only (clang, sanitizers): tests/fuzz/CMakeLists.txt.
option(NAMI_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)
if(NAMI_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

# The pair loops gain about 20 % from this CPU's instruction set (FMA, AVX), measured on
# the dam break (bench/README.md). A build for other machines turns it off.
option(NAMI_NATIVE "Compile for the building machine's CPU (-march=native)" ON)
# Every target with the same instruction set: the pair loops' Lanes (src/nami/core/Lanes.hpp)
# pass through inline functions that executables and tests include too, and one vector
# type must mean one calling convention throughout.
include(CheckCXXCompilerFlag)
if(NAMI_NATIVE)
  check_cxx_compiler_flag(-march=native NAMI_HAS_MARCH_NATIVE)
  if(NAMI_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
    # The eight doubles of Lanes in one AVX-512 register where the CPU has them: split in
    # two halves they went through memory around the square root (a store-forwarding
    # stall that cost a third of the density pass). Only there: without AVX-512, Lanes
    # are four doubles (one AVX register; src/nami/core/Lanes.hpp).
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_FLAGS -march=native)
    check_cxx_source_compiles("
      #ifndef __AVX512F__
      #error no AVX-512
      #endif
      int main() { return 0; }" NAMI_NATIVE_HAS_AVX512)
    unset(CMAKE_REQUIRED_FLAGS)
    check_cxx_compiler_flag(-mprefer-vector-width=512 NAMI_HAS_PREFER_512)
    if(NAMI_NATIVE_HAS_AVX512 AND NAMI_HAS_PREFER_512)
      add_compile_options(-mprefer-vector-width=512)
    endif()
  endif()
endif()
# Profile-guided optimisation (GCC): etc/build compiles with NAMI_PGO=generate, runs the
# short training cases of etc/pgoTrain, then rebuilds with NAMI_PGO=use. The profiles
# change branch layout, inlining and unrolling, not the formulas: results the same to
# round-off, not bit for bit (bench/README.md, fourteenth round: the dam break 7-11 %
# faster).
set(NAMI_PGO "off" CACHE STRING "Profile-guided optimisation: off, generate or use")
set_property(CACHE NAMI_PGO PROPERTY STRINGS off generate use)
set(NAMI_PGO_DIR "${CMAKE_BINARY_DIR}/pgo" CACHE PATH "Where the training runs' profiles go")
if(NOT NAMI_PGO STREQUAL "off")
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    message(WARNING "NAMI_PGO=${NAMI_PGO} needs GCC; building without profiles")
  elseif(NAMI_PGO STREQUAL "generate")
    # (single-threaded counters: the training runs use one thread)
    add_compile_options(-fprofile-generate=${NAMI_PGO_DIR} -fprofile-update=single)
    add_link_options(-fprofile-generate=${NAMI_PGO_DIR})
  elseif(NAMI_PGO STREQUAL "use")
    # Code the training did not run is optimised as without profiles; a source edited
    # since the training loses its profile (a warning, not an error) until etc/build -retrain.
    add_compile_options(-fprofile-use=${NAMI_PGO_DIR} -fprofile-partial-training
                        -Wno-missing-profile -Wno-error=coverage-mismatch)
  else()
    message(FATAL_ERROR "NAMI_PGO must be off, generate or use, not '${NAMI_PGO}'")
  endif()
endif()
# (No -Wno-psabi: GCC's note that a vector type is wider than the target's registers
# ("AVX512F vector return without AVX512F enabled") is the one sign of lanes the CPU
# runs a lane at a time; bench/README.md, sixteenth round.)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options filesystem)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMath IOXML)

# Executables land in build/bin so etc/bashrc can put one folder on PATH.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

add_subdirectory(src)
add_subdirectory(applications)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

install(DIRECTORY etc/ DESTINATION etc USE_SOURCE_PERMISSIONS)
install(DIRECTORY tutorials/ DESTINATION tutorials USE_SOURCE_PERMISSIONS)
