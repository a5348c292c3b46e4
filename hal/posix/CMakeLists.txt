# hal/posix: the Linux backends — termios serial, TCP client and listener, pty endpoint,
# monotonic clock — each a hal::ByteStream or hal::Clock. May use the heap; only core/ may not.
add_library(fastnav_posix STATIC
  src/clock.cpp
  src/deadline.cpp
  src/errno_text.cpp
  src/fd_stream.cpp
  src/pty_endpoint.cpp
  src/robot_address.cpp
  src/serial_port.cpp
  src/socket_setup.cpp
  src/socketcan.cpp
  src/udp_can_bus.cpp
  src/tcp_listener.cpp
  src/tcp_stream.cpp
  src/tty_raw.cpp)
add_library(fastnav::posix ALIAS fastnav_posix)
target_include_directories(fastnav_posix PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fastnav_posix PUBLIC fastnav::hal PRIVATE fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_executable(posix_tests
    tests/test_clock.cpp
    tests/test_pty_endpoint.cpp
    tests/test_robot_address.cpp
    tests/test_serial_port.cpp
    tests/test_tcp.cpp
    tests/test_socketcan_host.cpp
    tests/test_udp_can_bus.cpp)
  target_link_libraries(posix_tests PRIVATE fastnav_test_main fastnav::posix fastnav_warnings)
  # Real devices: a hang must fail the test, not stall the suite.
  catch_discover_tests(posix_tests TEST_PREFIX "posix: " PROPERTIES TIMEOUT 60)
endif()
