cmake_minimum_required(VERSION 3.25)
project(Candela VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Only the GL and OSMesa entry points are exported from the shared library (they carry GLAPI).
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

option(CANDELA_WERROR "Treat warnings as errors" ON)
option(CANDELA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CANDELA_BUILD_TESTS "Build the test suites" ON)
option(CANDELA_BUILD_BENCH "Build the benchmarks" ON)

# Warnings apply to Candela's own targets only (not to imported ones).
add_library(candela_warnings INTERFACE)
target_compile_options(candela_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${CANDELA_WERROR}>:-Werror>)

# No contraction of a * b + c into FMA (GCC contracts by default in C++, also in ISO mode): the
# SIMD paths compiled for AVX2 / AVX-512 must round every product and sum as the scalar reference
# compiled for baseline x86-64 does, so that they are bit-identical (docs/numerics.md).
add_compile_options(-ffp-contract=off)

if(CANDELA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PNG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(hwy CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(Python3 COMPONENTS Interpreter REQUIRED) # scripts/gen-gl-entrypoints.py

add_subdirectory(src)
add_subdirectory(apps/candela)
if(EXISTS ${PROJECT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()

include(cmake/Install.cmake)

if(CANDELA_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()

if(CANDELA_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
