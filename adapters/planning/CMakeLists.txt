# marionette::planning — collision-free arm motion: OMPL 1.5 (planners, shortcutting), FCL 0.7
# (collision checks), OctoMap 1.9 (the workspace from depth images). Their headers stay in src/.
#
# Debian's OMPL config has no imported target (lower-case find_package only) and its
# OMPL_LIBRARIES names Boost -dev libraries libompl-dev does not pull in: link libompl.so alone.
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)       # target `fcl` (brings ccd, Eigen, octomap)
find_package(octomap REQUIRED)   # targets octomap, octomath
find_library(MARIONETTE_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS})
if(NOT MARIONETTE_OMPL_LIBRARY)
  message(FATAL_ERROR "libompl.so not found (Debian: apt install libompl-dev)")
endif()

add_library(marionette_planning src/occupancy_map.cc src/collision_scene.cc src/arm_planner.cc src/shape_distance.cc)
add_library(marionette::planning ALIAS marionette_planning)
marionette_target_defaults(marionette_planning)
target_include_directories(marionette_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(marionette_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(marionette_planning PUBLIC marionette::core PRIVATE ${MARIONETTE_OMPL_LIBRARY} fcl octomap octomath)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME planning_test
                      SOURCES test/occupancy_map_test.cc test/collision_scene_test.cc test/arm_planner_test.cc
                      LIBS marionette::planning marionette::mujoco)
endif()
