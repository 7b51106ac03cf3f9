# marionette::render — headless RGB-D images of a MuJoCo scene (MuJoCo + EGL, no display).
find_package(mujoco REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
endif()

add_library(marionette_render
  src/egl_context.cc
  src/mujoco_camera.cc
  src/offscreen_renderer.cc
)
add_library(marionette::render ALIAS marionette_render)
marionette_target_defaults(marionette_render)
target_include_directories(marionette_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Public headers expose Eigen and only forward declarations of MuJoCo's structs.
target_link_libraries(marionette_render
  PUBLIC marionette::core Eigen3::Eigen
  PRIVATE mujoco::mujoco OpenGL::EGL OpenGL::OpenGL)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME offscreen_renderer_test SOURCES test/offscreen_renderer_test.cc
                      LIBS marionette::render mujoco::mujoco)
endif()
