# marionette::laser_nn — SpotNet, the neural-network laser-spot detector, and its training
# (libtorch inside; public headers use core types only).
find_package(Torch REQUIRED)

add_library(marionette_laser_nn
  src/spot_net.cc
  src/nn_spot_detector.cc
  src/spot_net_patches.cc
  src/spot_net_training.cc
)
add_library(marionette::laser_nn ALIAS marionette_laser_nn)
marionette_target_defaults(marionette_laser_nn)
target_include_directories(marionette_laser_nn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marionette_laser_nn PUBLIC marionette::core PRIVATE marionette::perception ${TORCH_LIBRARIES})

if(MARIONETTE_BUILD_TESTS)
  marionette_add_test(NAME laser_nn_test SOURCES test/laser_nn_test.cc
                      LIBS marionette::laser_nn marionette::perception ${TORCH_LIBRARIES})
endif()
