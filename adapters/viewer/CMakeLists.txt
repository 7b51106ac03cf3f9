# marionette::viewer — interactive window on a running MuJoCo simulation (MuJoCo + GLFW).
find_package(mujoco REQUIRED)
find_package(glfw3 3.3 REQUIRED)

add_library(marionette_viewer
  src/window_viewer.cc
)
add_library(marionette::viewer ALIAS marionette_viewer)
marionette_target_defaults(marionette_viewer)
target_include_directories(marionette_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The public header exposes OverlayArrow (marionette::render, Eigen) and only forward
# declarations of MuJoCo's structs; GLFW stays inside.
target_link_libraries(marionette_viewer
  PUBLIC marionette::render
  PRIVATE mujoco::mujoco glfw)

if(MARIONETTE_BUILD_TESTS)
  # Skips (passes) without a display; run under `xvfb-run -a` to exercise the window.
  marionette_add_test(NAME window_viewer_test SOURCES test/window_viewer_test.cc
                      LIBS marionette::viewer mujoco::mujoco)
  marionette_add_test(NAME real_time_pacer_test SOURCES test/real_time_pacer_test.cc)
  target_include_directories(real_time_pacer_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  # The same test with a virtual display, so the window really opens in CI.
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME window_viewer_xvfb_test COMMAND ${XVFB_RUN} -a $<TARGET_FILE:window_viewer_test>)
    set_tests_properties(window_viewer_xvfb_test PROPERTIES LABELS "unit")
  endif()
endif()
