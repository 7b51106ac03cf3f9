find_package(tinyxml2 REQUIRED)

add_library(marionette_urdf src/urdf_reader.cc)
add_library(marionette::urdf ALIAS marionette_urdf)
marionette_target_defaults(marionette_urdf)
target_include_directories(marionette_urdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marionette_urdf PUBLIC marionette::core PRIVATE tinyxml2::tinyxml2)

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME urdf_reader_test SOURCES test/urdf_reader_test.cc
                      LIBS marionette::urdf)
endif()
