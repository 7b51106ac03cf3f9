# marionette::core — Eigen + std only: kinematics, control laws, engines. No I/O, no clocks.
add_library(marionette_core
  src/kinematics/rigid_transform.cc
  src/kinematics/kinematic_model.cc
  src/kinematics/forward_kinematics.cc
  src/dynamics/rigid_body_dynamics.cc
  src/dynamics/momentum_observer.cc
  src/autonomy/vtr.cc
  src/autonomy/vtr_force_shaper.cc
  src/autonomy/bimanual_grasp.cc
  src/control/joint_velocity_bounds.cc
  src/control/differential_ik.cc
  src/control/whole_body_controller.cc
  src/tpo/virtual_force.cc
  src/tpo/joint_admittance.cc
  src/tpo/pose_trajectory.cc
  src/tpo/tpo_controller.cc
  src/bt/value.cc
  src/bt/blackboard.cc
  src/bt/script.cc
  src/bt/tree_node.cc
  src/bt/builtin_nodes.cc
  src/bt/controls.cc
  src/bt/decorators.cc
  src/bt/actions.cc
  src/bt/factory.cc
  src/bt/tree.cc
  src/bt/tree_builder.cc
  src/laser/spot_filter.cc
  src/laser/spot_tracker.cc
  src/laser/spot_depth.cc
  src/laser/robot_body_filter.cc
  src/laser/spot_appearance.cc
  src/laser/spot_pipeline.cc
  src/laser/operating_point.cc
  src/geometry/camera_intrinsics.cc
  src/locomanip/action_request.cc
  src/locomanip/capability_controller.cc
  src/locomanip/action_nodes.cc
  src/locomanip/whole_body_mapping.cc
  src/study/questionnaire.cc
  src/text/csv_fields.cc
  src/haptics/haptic_feedback.cc
  src/assistive/dwell_goal.cc
  src/assistive/paper_keyboard.cc
  src/assistive/laser_modes.cc
  src/planning/joint_trajectory.cc
  src/planning/pose_ik.cc
)
add_library(marionette::core ALIAS marionette_core)
marionette_target_defaults(marionette_core)
target_include_directories(marionette_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marionette_core PUBLIC Eigen3::Eigen)
# Lets tests assert that control steps never allocate (Eigen::internal::set_is_malloc_allowed).
target_compile_definitions(marionette_core PUBLIC EIGEN_RUNTIME_NO_MALLOC)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME kinematics_test SOURCES test/kinematics_test.cc LIBS marionette::core)
  # Rigid-body dynamics: RNEA, CRBA, gravity, Coriolis against independent routes.
  marionette_add_test(NAME dynamics_test SOURCES test/dynamics_test.cc LIBS marionette::core)
  # Manipulability-aware arm/base sharing: VTR, weights, split.
  marionette_add_test(NAME vtr_test SOURCES test/autonomy/vtr_test.cc test/autonomy/vtr_force_shaper_test.cc
                              test/autonomy/bimanual_grasp_test.cc
                      LIBS marionette::core)
  # Wearable haptics: belt squeeze mapping, ring buttons and their acknowledgements.
  marionette_add_test(NAME haptics_test SOURCES test/haptics/haptic_feedback_test.cc LIBS marionette::core)
  # User-study questionnaires: NASA-TLX (weighted), SUS, one-vs-one comparison scores.
  # Assistive laser interface: dwell goals and the paper keyboard.
  marionette_add_test(NAME assistive_test SOURCES test/assistive/dwell_goal_test.cc test/assistive/paper_keyboard_test.cc
                              test/assistive/laser_modes_test.cc
                      LIBS marionette::core)
  # Motion planning support: time parameterisation of joint paths.
  marionette_add_test(NAME planning_core_test SOURCES test/planning/joint_trajectory_test.cc LIBS marionette::core)
  marionette_add_test(NAME study_test SOURCES test/study/questionnaire_test.cc LIBS marionette::core)
  marionette_add_test(NAME differential_ik_test SOURCES test/differential_ik_test.cc LIBS marionette::core)
  marionette_add_test(NAME tpo_test SOURCES test/tpo_test.cc LIBS marionette::core)
  # Laser spot 3D tracking: filter, gating, depth lookup, robot-body filter.
  marionette_add_test(NAME laser_core_test SOURCES test/laser/laser_core_test.cc LIBS marionette::core)
  # Laser-guided locomanipulation: action requests, capability controller, tree leaves.
  marionette_add_test(NAME locomanip_test
                      SOURCES test/locomanip/action_request_test.cc test/locomanip/capability_controller_test.cc
                              test/locomanip/action_nodes_test.cc test/locomanip/whole_body_mapping_test.cc
                      LIBS marionette::core)
  # Behavior-tree engine: values, blackboard, scripting, every node type and condition.
  marionette_add_test(NAME bt_test
                      SOURCES test/bt/bt_value_test.cc test/bt/bt_script_test.cc test/bt/bt_nodes_test.cc
                              test/bt/bt_alloc_test.cc
                      LIBS marionette::core)
endif()
