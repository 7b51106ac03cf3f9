# marionette::firmware — the wearable haptics board's logic (firmware/README.md): the wire
# protocol, vibration patterns, squeeze -> servo mapping, debouncing. C++17 and the C/C++ standard
# library only (no OS, no heap allocation, no exceptions thrown), so the same files build for an
# ESP32 (the sketch in sketch/) and for the host, where the controller's haptics adapter uses the
# same protocol code.
add_library(marionette_firmware
  src/json_reader.cc
  src/protocol.cc
  src/feedback.cc
  src/haptic_board.cc
)
add_library(marionette::firmware ALIAS marionette_firmware)
marionette_target_defaults(marionette_firmware)
target_include_directories(marionette_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(marionette_firmware PRIVATE -fno-exceptions)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME firmware_test
                      SOURCES test/json_reader_test.cc test/protocol_test.cc test/feedback_test.cc
                              test/haptic_board_test.cc
                      LIBS marionette::firmware)
endif()
