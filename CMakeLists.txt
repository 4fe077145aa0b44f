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
option(NAMI_NATIVE "Compile the library for the building machine's CPU (-march=native)" ON)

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
