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
add_library(fastnav_pioneer_protocol STATIC ${FASTNAV_PIONEER_PROTOCOL_SOURCES})
add_library(fastnav::pioneer_protocol ALIAS fastnav_pioneer_protocol)
target_include_directories(fastnav_pioneer_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(fastnav_pioneer_protocol PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(fastnav_pioneer_protocol PUBLIC fastnav::core fastnav::hal PRIVATE fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FASTNAV_BUILD_TESTS)
  include(tests/param_file_tests.cmake)   # hal/pioneer/tests/test_param_file.cpp
endif()
include(cmake/fuzz.cmake)  # tests/fuzz/fuzz_pioneer_packet.cpp, fuzz_param_file.cpp

# ---------------------------------------------------------------------------------------
# The client backend: library `fastnav_pioneer` (src/client.cpp), added here later.
# ---------------------------------------------------------------------------------------
# The client backend: the session state machine (handshake, commands, keep-alive, watchdogs),
# the SIP interpreter (odometry unwrap) and PioneerBase (hal::RobotBase with a service thread
# and reconnects). Host code: it may use threads and the heap.
find_package(Threads REQUIRED)
add_library(fastnav_pioneer STATIC
  src/session.cpp
  src/param_choice.cpp
  src/pioneer_base.cpp)
add_library(fastnav::pioneer ALIAS fastnav_pioneer)
target_include_directories(fastnav_pioneer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fastnav_pioneer PUBLIC fastnav::pioneer_protocol fastnav::hal Threads::Threads PRIVATE fastnav_warnings)
