# marionette::transport — POSIX datagram transport shared by the live links (the TPO operator's
# UDP stream, the wearable haptics boards): a non-blocking IPv4 UDP socket. POSIX sockets only.
add_library(marionette_transport src/udp_socket.cc)
add_library(marionette::transport ALIAS marionette_transport)
marionette_target_defaults(marionette_transport)
target_include_directories(marionette_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
