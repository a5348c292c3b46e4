# hal/bridge: the host bridge. The ISO-TP segmentation codec and the telemetry codec are pure
# code (no I/O, no heap, no exceptions: fastnav_bridge_codec, fuzzed and unit-tested alone);
# fastnav_bridge adds the byte stream over a CAN bus, the in-process loopback bus, the CAN
# bus over a byte stream, the relay engine and the telemetry publisher (host code: threads,
# heap at set-up). Both depend on hal interfaces only, and fastnav_bridge on the Pioneer codec
# (it carries the Pioneer link; its SipWatcher reads the SIPs in it for telemetry), never on the
# Pioneer client; targets/ opens the posix devices.
set(FASTNAV_BRIDGE_CODEC_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/isotp.cpp)
fastnav_add_module(bridge_codec STATIC_RULES
  SOURCES ${FASTNAV_BRIDGE_CODEC_SOURCES}
  DEPENDS fastnav::hal)

find_package(Threads REQUIRED)
fastnav_add_module(bridge
  SOURCES
    src/can_byte_stream.cpp
    src/endpoint.cpp
    src/loopback_can.cpp
    src/relay.cpp
    src/stream_can_bus.cpp
    src/telemetry.cpp
    src/telemetry_publisher.cpp
  DEPENDS fastnav::bridge_codec fastnav::hal fastnav::pioneer_protocol Threads::Threads)

fastnav_add_tests(bridge_tests PREFIX "bridge: " TIMEOUT 120
  SOURCES
    tests/test_isotp.cpp
    tests/test_can_byte_stream.cpp
    tests/test_endpoint.cpp
    tests/test_relay.cpp
    tests/test_telemetry.cpp
  DEPENDS fastnav::bridge)
include(cmake/fuzz_isotp.cmake)  # tests/fuzz/fuzz_isotp.cpp
