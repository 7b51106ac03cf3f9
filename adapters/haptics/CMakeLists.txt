# marionette::haptics — the controller's side of the wearable haptics boards: the protocol link
# (docs/haptics-protocol.md) over marionette::transport's UDP socket, using the firmware's own
# protocol code, and the boards behind a socket (BoardServer).
add_library(marionette_haptics
  src/haptic_link.cc
  src/board_script.cc
  src/board_server.cc
)
add_library(marionette::haptics ALIAS marionette_haptics)
marionette_target_defaults(marionette_haptics)
target_include_directories(marionette_haptics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marionette_haptics PUBLIC marionette::core marionette::firmware marionette::transport)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME haptic_link_test SOURCES test/haptic_link_test.cc LIBS marionette::haptics)
endif()
