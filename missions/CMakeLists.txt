# marionette::missions — simulated experiments: scene set-up, scripted operators, success
# checks from the simulator state, and their reports.
find_package(nlohmann_json 3 REQUIRED)

add_library(marionette_missions
  # common/: the rig every mission shares — robot, recorder, checks, registry, sweeps
  src/common/mission_registry.cc
  src/common/end_effector_forces.cc
  src/common/simulated_robot.cc
  src/common/mission_recorder.cc
  src/common/mission_checks.cc
  src/common/mission_sweep.cc
  # humans/: the simulated people (TPO Suit wearer and its command channels, laser pointer holder)
  src/humans/simulated_operator.cc
  src/humans/pointing_operator.cc
  src/humans/operator_commands.cc
  # reach/: whole-body control demo
  src/reach/reach_demo.cc
  # tpo/: TelePhysicalOperation (thesis ch. 4)
  src/tpo/tpo_setup.cc
  src/tpo/tpo_rig.cc
  src/tpo/tpo_haptics.cc
  src/tpo/tpo_arms_workspace.cc
  src/tpo/tpo_teaching.cc
  src/tpo/tpo_button.cc
  src/tpo/tpo_locomotion_box.cc
  # haptics/: wearable haptics for TPO (thesis ch. 5)
  src/haptics/bottle_scene.cc
  src/haptics/bottle_operator.cc
  src/haptics/haptic_bottle.cc
  src/haptics/haptics_study.cc
  # autonomy/: autonomy for TPO (thesis ch. 6)
  src/autonomy/vtr_three_buttons.cc
  src/autonomy/bimanual_rig.cc
  src/autonomy/bimanual_grasp_phases.cc
  src/autonomy/mass_estimation.cc
  src/autonomy/mass_study.cc
  src/autonomy/object_operator.cc
  src/autonomy/operator_carry.cc
  src/autonomy/bimanual_box_transport.cc
  src/autonomy/block_into_container.cc
  # laser/: laser-guided locomanipulation (thesis ch. 7)
  src/laser/laser_rig.cc
  src/laser/laser_waypoints.cc
  src/laser/laser_path.cc
  src/laser/laser_pick_place.cc
  # assistive/: the assistive laser interface (thesis ch. 8)
  src/assistive/assistive_planning.cc
  src/assistive/plan_benchmark.cc
  src/assistive/assistive_rig.cc
  src/assistive/assist_block.cc
  src/assistive/assist_ball.cc
  src/assistive/assist_bread.cc
  src/assistive/assist_bottle.cc
  src/assistive/screw_thread.cc
  src/humans/assistive_user.cc
  src/humans/healthy_hand.cc
)
add_library(marionette::missions ALIAS marionette_missions)
marionette_target_defaults(marionette_missions)
target_include_directories(marionette_missions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(marionette_missions
  PUBLIC marionette::core marionette::mujoco marionette::config marionette::report nlohmann_json::nlohmann_json
         marionette::operator_input marionette::perception marionette::haptics marionette::planning marionette::render
  PRIVATE marionette::viewer marionette::laser_sim marionette::laser_nn marionette::bt_xml)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME mission_checks_test SOURCES test/mission_checks_test.cc LIBS marionette::missions)
  marionette_add_test(NAME pointing_operator_test SOURCES test/pointing_operator_test.cc LIBS marionette::missions)
  marionette_add_test(NAME operator_commands_test SOURCES test/operator_commands_test.cc LIBS marionette::missions)
  # Contact forces from joint torque sensing (momentum observer) against MuJoCo's contact forces.
  marionette_add_test(NAME force_estimation_test SOURCES test/force_estimation_test.cc LIBS marionette::missions)
  marionette_add_test(NAME reach_demo_test SOURCES test/reach_demo_test.cc
                      LIBS marionette::missions LABELS integration)
  # Manipulability-aware sharing (VTR) against the thesis's control-point switching.
  marionette_add_test(NAME autonomy_missions_test SOURCES test/autonomy_missions_test.cc
                      LIBS marionette::missions LABELS integration)
  # The haptics study's mission in conditions A, B, C (about 40 s).
  marionette_add_test(NAME haptics_missions_test SOURCES test/haptics_missions_test.cc
                      LIBS marionette::missions LABELS integration)
  marionette_add_test(NAME tpo_missions_test SOURCES test/tpo_missions_test.cc
                      LIBS marionette::missions marionette::operator_input LABELS integration)
  # The perception chain with the shipped SpotNet weights: rendered laser lab -> NN -> depth -> 3D.
  marionette_add_test(NAME laser_perception_test SOURCES test/laser_perception_test.cc
                      LIBS marionette::laser_nn marionette::laser_sim marionette::render marionette::perception marionette::mujoco
                      LABELS integration)
  # The bimanual objects' ArUco marker through the rendered head camera.
  marionette_add_test(NAME marker_pose_test SOURCES test/marker_pose_test.cc
                      LIBS marionette::missions marionette::render marionette::perception marionette::mujoco)
  # The laser-guided missions with the shipped SpotNet in the loop (about 3 minutes).
  marionette_add_test(NAME laser_missions_test SOURCES test/laser_missions_test.cc
                      LIBS marionette::missions LABELS integration)
  marionette_add_test(NAME laser_pick_place_test SOURCES test/laser_pick_place_test.cc
                      LIBS marionette::missions LABELS integration)
  # The assistive rig: dwell -> planned motion, keyboard presses, with SpotNet in the loop.
  marionette_add_test(NAME assistive_rig_test SOURCES test/assistive_rig_test.cc
                      LIBS marionette::missions LABELS integration)
  # The bottle world's thread and healthy hand (assist-bottle), no robot in the loop.
  marionette_add_test(NAME screw_thread_test SOURCES test/screw_thread_test.cc LIBS marionette::missions)
  # The ball world's contacts (assist-ball), no robot in the loop.
  marionette_add_test(NAME ball_world_test SOURCES test/ball_world_test.cc LIBS marionette::missions)
  # The assistive missions end to end (about 2 minutes).
  marionette_add_test(NAME assistive_missions_test SOURCES test/assistive_missions_test.cc
                      LIBS marionette::missions LABELS integration)
  # Data models (worlds, robots, cameras, grasp) checked in simulation; reads the reference
  # CENTAURO URDF from the shared folder when present.
  marionette_add_test(NAME worlds_test SOURCES test/worlds_test.cc
                      LIBS marionette::missions marionette::urdf marionette::render
                      LABELS integration)
endif()
