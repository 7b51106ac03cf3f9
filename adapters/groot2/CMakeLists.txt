# marionette::groot2 — Groot2 live monitor (ZeroMQ: cppzmq + libzmq) and .btlog transition logs.
find_package(cppzmq REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(marionette_groot2 src/groot2_publisher.cc src/transition_log.cc src/bt_json.cc)
add_library(marionette::groot2 ALIAS marionette_groot2)
marionette_target_defaults(marionette_groot2)
target_include_directories(marionette_groot2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# nlohmann appears in bt_json.h (the JSON form of blackboards), hence PUBLIC.
target_link_libraries(marionette_groot2 PUBLIC marionette::bt_xml nlohmann_json::nlohmann_json
                      PRIVATE cppzmq)

if(MARIONETTE_BUILD_TESTS)
  # A protocol-level Groot2 client over loopback, and .btlog write/read/replay.
  marionette_add_test(NAME groot2_test SOURCES test/groot2_test.cc LIBS marionette::groot2 cppzmq)
endif()
