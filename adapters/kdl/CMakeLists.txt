# marionette::kdl — Orocos KDL + kdl_parser: serial-chain FK and Jacobians that cross-check
# marionette::core kinematics and give benchmarks a baseline. KDL headers stay in src/.
#
# Debian's kdl_parser CMake config drags in ROS urdf -> pluginlib -> ament_cmake, which runs
# whichever python3 is first in PATH and fails at configure time without `ament_package` (a
# pyenv shim, for instance). The header and the shared library are all we need, so find them
# directly; libkdl_parser.so carries its own dependencies (urdfdom, tinyxml, rosconsole).
find_path(MARIONETTE_KDL_INCLUDE_DIR kdl/chainjnttojacsolver.hpp)
find_library(MARIONETTE_KDL_LIBRARY NAMES orocos-kdl)
find_path(MARIONETTE_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_library(MARIONETTE_KDL_PARSER_LIBRARY NAMES kdl_parser)
find_path(MARIONETTE_URDFDOM_HEADERS_INCLUDE_DIR urdf_model/model.h)  # kdl_parser.hpp includes it
foreach(var MARIONETTE_KDL_INCLUDE_DIR MARIONETTE_KDL_LIBRARY MARIONETTE_KDL_PARSER_INCLUDE_DIR
            MARIONETTE_KDL_PARSER_LIBRARY MARIONETTE_URDFDOM_HEADERS_INCLUDE_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "MARIONETTE_WITH_KDL is ON but ${var} was not found (Debian: apt install "
                        "liborocos-kdl-dev libkdl-parser-dev liburdfdom-headers-dev), or configure "
                        "with -DMARIONETTE_WITH_KDL=OFF")
  endif()
endforeach()

add_library(marionette_kdl src/kdl_tree.cc src/kdl_chain_kinematics.cc src/kdl_chain_dynamics.cc)
add_library(marionette::kdl ALIAS marionette_kdl)
marionette_target_defaults(marionette_kdl)
target_include_directories(marionette_kdl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(marionette_kdl SYSTEM PRIVATE
  ${MARIONETTE_KDL_INCLUDE_DIR} ${MARIONETTE_KDL_PARSER_INCLUDE_DIR}
  ${MARIONETTE_URDFDOM_HEADERS_INCLUDE_DIR})
target_link_libraries(marionette_kdl PUBLIC marionette::core
                      PRIVATE ${MARIONETTE_KDL_PARSER_LIBRARY} ${MARIONETTE_KDL_LIBRARY})

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME kdl_cross_check_test SOURCES test/kdl_cross_check_test.cc
                      LIBS marionette::kdl marionette::urdf)
  marionette_add_test(NAME kdl_dynamics_test SOURCES test/kdl_dynamics_test.cc
                      LIBS marionette::kdl marionette::urdf)
endif()
