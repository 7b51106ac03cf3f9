# The `marionette` command-line tool: wiring only.
find_package(nlohmann_json 3 REQUIRED)

add_executable(marionette
  main.cc
  cli_args.cc
  robot_description.cc
  command_model.cc
  command_missions.cc
  command_sweep.cc
  command_bench.cc
  command_view.cc
  command_bt.cc
  command_tpo.cc
  command_laser.cc
  command_bench_laser.cc
  command_bench_dynamics.cc
  command_bench_plan.cc
  command_marker.cc
  command_mass_study.cc
  command_study.cc
  command_haptics.cc
)
marionette_target_defaults(marionette)
target_link_libraries(marionette PRIVATE marionette::core marionette::urdf marionette::mujoco marionette::render marionette::viewer
                      marionette::missions marionette::laser_tools marionette::perception marionette::laser_nn marionette::laser_sim marionette::operator_input marionette::config marionette::bt_xml marionette::groot2 marionette::haptics marionette::planning
                      nlohmann_json::nlohmann_json)
if(MARIONETTE_WITH_KDL)
  target_link_libraries(marionette PRIVATE marionette::kdl)
  target_compile_definitions(marionette PRIVATE MARIONETTE_WITH_KDL=1)
endif()
target_compile_definitions(marionette PRIVATE MARIONETTE_DEFAULT_DATA_DIR="${MARIONETTE_DATA_DIR}")
install(TARGETS marionette RUNTIME DESTINATION bin)

if(MARIONETTE_BUILD_TESTS)
  # Runs the real binary: the command-line contract (JSON shapes, exit codes, error lines).
  marionette_add_test(NAME cli_test SOURCES test/cli_test.cc LIBS nlohmann_json::nlohmann_json marionette::perception)
  target_compile_definitions(cli_test PRIVATE MARIONETTE_BINARY="$<TARGET_FILE:marionette>")
  add_dependencies(cli_test marionette)
  marionette_add_test(NAME haptics_device_test SOURCES test/haptics_device_test.cc LIBS nlohmann_json::nlohmann_json marionette::haptics)
  target_compile_definitions(haptics_device_test PRIVATE MARIONETTE_BINARY="$<TARGET_FILE:marionette>")
  add_dependencies(haptics_device_test marionette)
  marionette_add_test(NAME bt_cli_test SOURCES test/bt_cli_test.cc LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(bt_cli_test PRIVATE MARIONETTE_BINARY="$<TARGET_FILE:marionette>")
  add_dependencies(bt_cli_test marionette)
endif()
