cmake_minimum_required(VERSION 3.22)
project(marionette VERSION 0.1.0 LANGUAGES CXX)

# Build options. An option adds or removes an adapter; it never changes core behaviour.
option(MARIONETTE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MARIONETTE_BUILD_TESTS "Build the gtest suite" ON)
option(MARIONETTE_WITH_KDL "Build the KDL cross-check adapter (tests, benchmarks)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MarionetteHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

if(MARIONETTE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

# Where the data files (robots, worlds, configs) live; the binary finds them at run time
# through MARIONETTE_DATA_DIR or this compiled-in default.
set(MARIONETTE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(MARIONETTE_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared")

add_subdirectory(firmware)
add_subdirectory(core)
add_subdirectory(adapters)
add_subdirectory(missions)
add_subdirectory(tools)
add_subdirectory(apps)
if(MARIONETTE_BUILD_TESTS)
  # The training-photo collector (scripts/collect_backgrounds.sh) on a made-up package tree.
  add_test(NAME collect_backgrounds_test COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/test/collect_backgrounds_test.sh)
  set_tests_properties(collect_backgrounds_test PROPERTIES LABELS "unit")
  # The object-picture collector (scripts/collect_objects.sh), likewise.
  add_test(NAME collect_objects_test COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/test/collect_objects_test.sh)
  set_tests_properties(collect_objects_test PROPERTIES LABELS "unit")
  # The independent spot compositor (scripts/composite_spots.py) and `laser eval` on its output.
  add_test(NAME composite_spots_test COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/test/composite_spots_test.sh $<TARGET_FILE:marionette>)
  set_tests_properties(composite_spots_test PROPERTIES LABELS "unit" SKIP_RETURN_CODE 77)
endif()
