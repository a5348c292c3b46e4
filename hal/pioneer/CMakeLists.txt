# hal/pioneer: the Pioneer protocol (pure codec: framing, reader, SIP, SYNC2, CONFIG) and,
# below, the client backend that speaks it over a byte stream.
set(FASTNAV_PIONEER_PROTOCOL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/packet.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/packet_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sip.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/config_reply.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/robot_table.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/odometry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/param_file.cpp)

# The codec and the robot table have no I/O and no heap; they depend on the core's types only,
# so the client, the emulator in host_sim and a bare-metal image can all use them.
fastnav_add_module(pioneer_protocol STATIC_RULES
  SOURCES ${FASTNAV_PIONEER_PROTOCOL_SOURCES}
  DEPENDS fastnav::core fastnav::hal)

fastnav_add_tests(pioneer_protocol_tests PREFIX "pioneer: "
  SOURCES
    tests/test_codec.cpp
    tests/test_reader.cpp
    tests/test_reader_property.cpp
    tests/test_robot_packets.cpp
    tests/test_recorded_session.cpp
    tests/test_robot_params.cpp
  DEPENDS fastnav_test_hexlog fastnav::pioneer_protocol)
# The `.p` file reader allocates nothing: the heap-use counter watches it. The fuzz target's
# seeds are ARIA-looking files: the tests read them as the built-in entries.
fastnav_add_tests(param_file_tests PREFIX "pioneer: " COUNT_ALLOCATIONS
  SOURCES tests/test_param_file.cpp
  DEFINITIONS FASTNAV_PARAM_FILE_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/param_file"
  DEPENDS fastnav::pioneer_protocol)
include(cmake/fuzz.cmake)  # tests/fuzz/fuzz_pioneer_packet.cpp, fuzz_param_file.cpp

# The client without a thread (threadless/): the session state machine (handshake, commands,
# keep-alive, watchdogs) and TickedPioneerBase (hal::RobotBase driven by the caller's loop:
# reconnects, health). The core's rules: a bare-metal image links it.
add_subdirectory(threadless)
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  return()  # a bare-metal build: the codec and the threadless client are all it links
endif()

# The host client: PioneerBase (TickedPioneerBase run by a service thread, links opened by a
# std::function) and the command-line parameter choice. Host code: threads and the heap.
find_package(Threads REQUIRED)
fastnav_add_module(pioneer
  SOURCES
    src/param_choice.cpp
    src/pioneer_base.cpp
  DEPENDS fastnav::pioneer_threadless fastnav::pioneer_protocol fastnav::hal Threads::Threads)
