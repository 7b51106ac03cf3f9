# marionette::perception — laser-spot detection in colour images (OpenCV inside): the
# classical HSV baseline, image reading/writing with clear errors; ArUco marker pose (aruco module,
# Debian libopencv-contrib-dev).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
find_package(nlohmann_json 3 REQUIRED)

add_library(marionette_perception
  src/hsv_spot_detector.cc
  src/image_io.cc
  src/image_augment.cc
  src/laser_labels.cc
  src/aruco_marker.cc
  src/keyboard_sheet.cc
)
add_library(marionette::perception ALIAS marionette_perception)
marionette_target_defaults(marionette_perception)
target_include_directories(marionette_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(marionette_perception SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(marionette_perception PUBLIC marionette::core PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME perception_test SOURCES test/perception_test.cc
                      LIBS marionette::perception ${OpenCV_LIBS})
  target_include_directories(perception_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
