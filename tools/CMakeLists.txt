# marionette::laser_tools — laser-spot datasets (rendered, procedural, photographs; COCO-style
# labels) and detector evaluation: what `marionette laser dataset|eval|calibrate` run. Tools
# beside the missions, not missions: they build and judge data, they play no experiment.
find_package(nlohmann_json 3 REQUIRED)

add_library(marionette_laser_tools
  src/laser_dataset.cc
  src/laser_evaluation.cc
)
add_library(marionette::laser_tools ALIAS marionette_laser_tools)
marionette_target_defaults(marionette_laser_tools)
target_include_directories(marionette_laser_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marionette_laser_tools
  PUBLIC marionette::core marionette::perception nlohmann_json::nlohmann_json
  PRIVATE marionette::laser_sim)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME laser_dataset_test SOURCES test/laser_dataset_test.cc LIBS marionette::laser_tools)
endif()
