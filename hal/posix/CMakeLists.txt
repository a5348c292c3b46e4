# hal/posix: the Linux backends — termios serial, TCP client and listener, pty endpoint,
# monotonic clock — each a hal::ByteStream or hal::Clock. May use the heap; only core/ may not.
fastnav_add_module(posix
  SOURCES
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
    src/tty_raw.cpp
  DEPENDS fastnav::hal)

# Real devices: a hang must fail the test, not stall the suite.
fastnav_add_tests(posix_tests PREFIX "posix: " TIMEOUT 60
  SOURCES
    tests/test_clock.cpp
    tests/test_pty_endpoint.cpp
    tests/test_robot_address.cpp
    tests/test_serial_port.cpp
    tests/test_tcp.cpp
    tests/test_socketcan_host.cpp
    tests/test_udp_can_bus.cpp
  DEPENDS fastnav::posix)
