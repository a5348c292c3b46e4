# hal/bridge: the host bridge. The ISO-TP segmentation codec and the telemetry codec are pure
# code (no I/O, no heap, no exceptions: fastnav_bridge_codec, fuzzed and unit-tested alone);
# fastnav_bridge adds the byte stream over a CAN bus, the in-process loopback bus, the CAN
# bus over a byte stream, the relay engine and the telemetry publisher (host code: threads,
# heap at set-up). Both depend on hal interfaces only, and fastnav_bridge on the Pioneer codec
# (it carries the Pioneer link; its SipWatcher reads the SIPs in it for telemetry), never on the
# Pioneer client; targets/ opens the posix devices.
set(FASTNAV_BRIDGE_CODEC_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/isotp.cpp)
add_library(fastnav_bridge_codec STATIC ${FASTNAV_BRIDGE_CODEC_SOURCES})
add_library(fastnav::bridge_codec ALIAS fastnav_bridge_codec)
target_include_directories(fastnav_bridge_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fastnav_bridge_codec PUBLIC fastnav::hal PRIVATE fastnav_warnings)
target_compile_options(fastnav_bridge_codec PRIVATE -fno-exceptions -fno-rtti)

find_package(Threads REQUIRED)
add_library(fastnav_bridge STATIC
  src/can_byte_stream.cpp
  src/endpoint.cpp
  src/loopback_can.cpp
  src/relay.cpp
  src/stream_can_bus.cpp
  src/telemetry.cpp
  src/telemetry_publisher.cpp)
add_library(fastnav::bridge ALIAS fastnav_bridge)
target_include_directories(fastnav_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fastnav_bridge PUBLIC fastnav::bridge_codec fastnav::hal fastnav::pioneer_protocol Threads::Threads
  PRIVATE fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_executable(bridge_tests
    tests/test_isotp.cpp
    tests/test_can_byte_stream.cpp
    tests/test_endpoint.cpp
    tests/test_relay.cpp
    tests/test_telemetry.cpp)
  target_link_libraries(bridge_tests PRIVATE fastnav_test_main fastnav::bridge fastnav_warnings)
  catch_discover_tests(bridge_tests TEST_PREFIX "bridge: " PROPERTIES TIMEOUT 120)
endif()
include(cmake/fuzz_isotp.cmake)  # tests/fuzz/fuzz_isotp.cpp
