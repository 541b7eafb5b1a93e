cmake_minimum_required(VERSION 3.25)
project(slideview VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the per-frame paths (subdivision tables, renderer uploads) are
# only meaningful optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(SLV_BUILD_TESTS "Build the test suite" ON)
option(SLV_BUILD_BENCH "Build the benchmarks in tests/bench" ON)

add_compile_options(-Wall -Wextra)
# CGAL and Boost headers are third-party: never let their warnings fail or flood us.
set(SLV_THIRD_PARTY_WARNINGS_OFF -Wno-deprecated-declarations)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(slv_dependencies)
include(slv_helpers)

set(SLV_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "The shared folder beside the checkout (spec, corpus)")

slv_add_module(core)
slv_add_module(shaders)
slv_add_module(tcl)
slv_add_module(app)

if(SLV_BUILD_TESTS)
  enable_testing()
  slv_add_module(tests)
endif()
