# marionette::mujoco — MuJoCo simulation, MJCF kinematics and the simulated RobotIo.
find_package(mujoco REQUIRED)

add_library(marionette_mujoco
  src/simulation.cc
  src/mujoco_kinematics.cc
  src/mujoco_robot_io.cc
  src/proximity.cc
  src/body_capsules.cc
)
add_library(marionette::mujoco ALIAS marionette_mujoco)
marionette_target_defaults(marionette_mujoco)
target_include_directories(marionette_mujoco PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Public headers take mjModel/mjData: MuJoCo is part of this adapter's interface.
target_link_libraries(marionette_mujoco PUBLIC marionette::core mujoco::mujoco)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME mujoco_kinematics_test SOURCES test/mujoco_kinematics_test.cc
                      LIBS marionette::mujoco)
  marionette_add_test(NAME mujoco_dynamics_test SOURCES test/mujoco_dynamics_test.cc
                      LIBS marionette::mujoco)
  marionette_add_test(NAME mujoco_proximity_test SOURCES test/proximity_test.cc
                      LIBS marionette::mujoco)
  marionette_add_test(NAME mujoco_robot_io_test SOURCES test/mujoco_robot_io_test.cc
                      LIBS marionette::mujoco)
endif()
