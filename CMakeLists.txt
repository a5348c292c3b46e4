cmake_minimum_required(VERSION 3.25)
project(fastnav VERSION 0.1.0 LANGUAGES CXX)

# One build for every target; options choose what is built, never #ifdefs in core or app.
option(FASTNAV_BUILD_TESTS "Build the Catch2 test suites" ON)
option(FASTNAV_BUILD_HOST "Build the host tools (app, linux_pc target)" ON)
option(FASTNAV_FUZZ "Build the fuzz targets with libFuzzer, ASan and UBSan (clang only; scripts/fuzz)" OFF)
# Cross targets (toolchains/, scripts/cross-test): the onboard computer's controller and the
# bare-metal image of the core. CPU flags come from cmake/cpu/<FASTNAV_CPU>.cmake, never from
# a toolchain file.
option(FASTNAV_BUILD_LINUX_ARM "Build targets/linux_arm: fastnav-arm, the controller for an Arm Linux onboard computer" OFF)
option(FASTNAV_BUILD_CORTEX_M "Build targets/cortex_m: the bare-metal image of the static core (arm-none-eabi)" OFF)
set(FASTNAV_CPU "" CACHE STRING "CPU flags of a cross build: cmake/cpu/<FASTNAV_CPU>.cmake, e.g. cortex-m4f")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FastnavWarnings)
include(FastnavSanitizers)
include(FastnavModule)  # fastnav_add_module(), fastnav_add_tests()
# A sanitizer build does not build and run the libFuzzer targets again: they are clang
# binaries with ASan + UBSan whatever the build type, built and run by the Release suite.
# It replays the same corpora through the standalone driver instead, under its own sanitizers.
if(CMAKE_BUILD_TYPE MATCHES "[Ss]an$")
  set(FASTNAV_CLANGXX_LIBFUZZER OFF CACHE INTERNAL "clang++ links -fsanitize=fuzzer")
endif()
if(FASTNAV_CPU)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/cpu/${FASTNAV_CPU}.cmake)
endif()

cmake_path(SET _fastnav_shared NORMALIZE "${CMAKE_CURRENT_SOURCE_DIR}/../shared")
set(FASTNAV_SHARED_DIR "${_fastnav_shared}" CACHE PATH "The shared/ data folder (Moving AI maps, protocol recordings)")

if(FASTNAV_BUILD_TESTS)
  enable_testing()  # before the subdirectories, so the tests beside each module are registered
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_library(fastnav_test_main OBJECT tests/catch_main.cpp)
  target_link_libraries(fastnav_test_main PUBLIC Catch2::Catch2)
  # Catch2's runner is third-party code that no test measures: unoptimised and uninstrumented
  # it compiles in a tenth of the time (18 s against 194 s in the ASan build, 34 s in Release).
  set_source_files_properties(tests/catch_main.cpp PROPERTIES COMPILE_OPTIONS "-O0;-g0;-fno-sanitize=all")
  # Catch2's header, precompiled once for every test executable of the build (fastnav_add_tests:
  # fastnav_precompile in cmake/FastnavModule.cmake), with the tests' own flags, instead of
  # parsed again in each of the 90 test sources (about 0.7 s of CPU each, 30 % of their time).
  add_library(fastnav_test_pch OBJECT tests/support/test_pch.cpp)
  target_link_libraries(fastnav_test_pch PRIVATE Catch2::Catch2 fastnav_warnings)
  fastnav_precompile(fastnav_test_pch HEADERS <catch2/catch.hpp>)
  # Every module's own test executables (fastnav_add_tests, the fuzzers' standalone replays):
  # what `ctest -L module` runs, without the tools the end-to-end tests start.
  add_custom_target(fastnav_module_tests)
  target_include_directories(fastnav_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests/support)
  # The recorded Pioneer session's reader, for every suite that replays it.
  fastnav_add_module(test_hexlog
    SOURCES tests/support/fastnav_test/hexlog.cpp
    INCLUDE_DIR tests/support)
  target_compile_definitions(fastnav_test_hexlog PUBLIC FASTNAV_SHARED_DIR="${FASTNAV_SHARED_DIR}")
endif()

# Fixed-size Eigen for the core; found here so every folder sees the same imported target.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_subdirectory(core)
if(FASTNAV_BUILD_HOST)
  add_subdirectory(hal)
  add_subdirectory(host_sim)
  add_subdirectory(app)
  add_subdirectory(targets/linux_pc)
  add_subdirectory(targets/robot_sim)
endif()
if(FASTNAV_BUILD_LINUX_ARM)
  add_subdirectory(targets/linux_arm)
endif()
if(FASTNAV_BUILD_CORTEX_M)
  enable_testing()  # the image's run on qemu-system-arm and its link proofs
  add_subdirectory(targets/cortex_m)  # the image, with its scenario
elseif(FASTNAV_BUILD_TESTS)
  add_subdirectory(targets/cortex_m/scenario)  # the image's scenario here, checked against the original core types
endif()
if(FASTNAV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
