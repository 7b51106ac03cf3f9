# marionette::report — mission outputs: CSV time series, gnuplot PNG plots, PNG images,
# ffmpeg MP4 video and an HTML report page. gnuplot and ffmpeg are run as programs at run time.
find_package(nlohmann_json 3 REQUIRED)
find_path(MARIONETTE_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

add_library(marionette_report
  src/html_report.cc
  src/plot.cc
  src/png_file.cc
  src/subprocess.cc
  src/time_series_log.cc
  src/video_writer.cc
)
add_library(marionette::report ALIAS marionette_report)
marionette_target_defaults(marionette_report)
target_include_directories(marionette_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Third-party headers stay inside: the public headers use std only.
target_include_directories(marionette_report SYSTEM PRIVATE ${MARIONETTE_STB_INCLUDE_DIR})
target_link_libraries(marionette_report PRIVATE nlohmann_json::nlohmann_json)

if(MARIONETTE_BUILD_TESTS)
  foreach(name time_series_log plot png_file video_writer html_report)
    marionette_add_test(NAME ${name}_test SOURCES test/${name}_test.cc LIBS marionette::report)
  endforeach()
  # The PNG test decodes with stb_image as a second opinion.
  target_include_directories(png_file_test SYSTEM PRIVATE ${MARIONETTE_STB_INCLUDE_DIR})
endif()
