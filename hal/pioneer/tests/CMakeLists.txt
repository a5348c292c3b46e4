# Tests of the Pioneer protocol library, run by the default suite with the prefix "pioneer: ".
add_executable(pioneer_protocol_tests
  test_codec.cpp
  test_reader.cpp
  test_reader_property.cpp
  test_robot_packets.cpp
  test_recorded_session.cpp
  test_robot_params.cpp)
target_link_libraries(pioneer_protocol_tests PRIVATE fastnav_test_main fastnav_test_hexlog fastnav::pioneer_protocol fastnav_warnings)
catch_discover_tests(pioneer_protocol_tests TEST_PREFIX "pioneer: ")
