# Tests of the Pioneer protocol library, run by the default suite with the prefix "pioneer: ".
add_executable(pioneer_protocol_tests
  hexlog.cpp
  test_codec.cpp
  test_reader.cpp
  test_reader_property.cpp
  test_robot_packets.cpp
  test_recorded_session.cpp
  test_p2dx.cpp)
target_link_libraries(pioneer_protocol_tests PRIVATE fastnav_test_main fastnav::pioneer_protocol fastnav_warnings)
target_compile_definitions(pioneer_protocol_tests PRIVATE FASTNAV_SHARED_DIR="${FASTNAV_SHARED_DIR}")
catch_discover_tests(pioneer_protocol_tests TEST_PREFIX "pioneer: ")
