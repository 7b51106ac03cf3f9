# marionette::bt_xml — BehaviorTree.CPP v4 XML (tinyxml2) for the core behavior-tree engine.
find_package(tinyxml2 REQUIRED)

add_library(marionette_bt_xml src/bt_xml.cc)
add_library(marionette::bt_xml ALIAS marionette_bt_xml)
marionette_target_defaults(marionette_bt_xml)
target_include_directories(marionette_bt_xml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marionette_bt_xml PUBLIC marionette::core PRIVATE tinyxml2::tinyxml2)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME bt_xml_test SOURCES test/bt_xml_test.cc test/bt_semantics_test.cc
                      LIBS marionette::bt_xml)
  # libFuzzer target for the XML and script parsers, built with clang by the script and run for
  # a few seconds; skipped (exit 77) when clang or libFuzzer is missing.
  add_test(NAME bt_parsers_fuzz
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/fuzz 10)
  set_tests_properties(bt_parsers_fuzz PROPERTIES LABELS "fuzz" SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
