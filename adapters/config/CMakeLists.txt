# marionette::config — YAML configuration files (yaml-cpp), validated at load.
find_package(yaml-cpp REQUIRED)

add_library(marionette_config src/robot_config.cc src/tpo_config.cc src/bimanual_config.cc src/haptics_config.cc src/assistive_config.cc)
add_library(marionette::config ALIAS marionette_config)
marionette_target_defaults(marionette_config)
target_include_directories(marionette_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marionette_config PUBLIC Eigen3::Eigen marionette::core PRIVATE yaml-cpp)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME robot_config_test SOURCES test/robot_config_test.cc test/assistive_config_test.cc LIBS marionette::config)
endif()
