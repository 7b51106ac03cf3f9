# marionette::laser_sim — a simulated laser pointer in MuJoCo worlds (beam casting, the spot as
# a camera sees it) and a D435-like depth noise model for rendered RGB-D frames.
find_package(mujoco REQUIRED)

add_library(marionette_laser_sim
  src/laser_pointer.cc
  src/laser_spot_drawing.cc
  src/depth_noise.cc
  src/laser_scene_generator.cc
)
add_library(marionette::laser_sim ALIAS marionette_laser_sim)
marionette_target_defaults(marionette_laser_sim)
target_include_directories(marionette_laser_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marionette_laser_sim PUBLIC marionette::core marionette::render PRIVATE mujoco::mujoco)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME laser_sim_test SOURCES test/laser_sim_test.cc
                      LIBS marionette::laser_sim marionette::core mujoco::mujoco)
endif()
