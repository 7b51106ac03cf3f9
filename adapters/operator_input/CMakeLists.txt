# marionette::operator_input — TPO operator input sources behind core's PoseSource: CSV
# playback (and writing), a UDP text stream (marionette::transport), scripted keyframes; the public
# headers use core and std types.
add_library(marionette_operator_input
  src/operator_csv_row.cc
  src/csv_pose_source.cc
  src/udp_pose_source.cc
  src/scripted_pose_source.cc
)
add_library(marionette::operator_input ALIAS marionette_operator_input)
marionette_target_defaults(marionette_operator_input)
target_include_directories(marionette_operator_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marionette_operator_input PUBLIC marionette::core PRIVATE marionette::transport)

if(MARIONETTE_BUILD_TESTS)
  foreach(name csv_pose_source udp_pose_source scripted_pose_source)
    marionette_add_test(NAME ${name}_test SOURCES test/${name}_test.cc LIBS marionette::operator_input)
  endforeach()
endif()
