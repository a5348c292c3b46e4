# Integration: the Pioneer client against the robot emulator on a simulated wire, over real
# TCP loopback and a real pty, through a damaging proxy; and the tools end to end.
add_executable(integration_tests
  test_session_sim.cpp
  test_link_real.cpp
  support/fault_proxy.cpp
  support/emulator_server.cpp)
target_include_directories(integration_tests PRIVATE support)
target_link_libraries(integration_tests PRIVATE
  fastnav_test_main fastnav::pioneer fastnav::host_sim fastnav::posix fastnav_warnings)
catch_discover_tests(integration_tests TEST_PREFIX "integration: " PROPERTIES TIMEOUT 300)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check_probe ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_probe.py
    $<TARGET_FILE:fastnav> $<TARGET_FILE:fastnav-robot-sim>)
add_test(NAME "probe: --drive against fastnav-robot-sim over TCP" COMMAND ${check_probe} tcp)
add_test(NAME "probe: --drive against fastnav-robot-sim over a pty" COMMAND ${check_probe} pty)
add_test(NAME "probe: a refused connection exits 1 with the reason" COMMAND ${check_probe} refused)
add_test(NAME "probe: malformed robot addresses exit 2" COMMAND ${check_probe} bad-address)
add_test(NAME "probe: a missing serial device exits 1 with the reason" COMMAND ${check_probe} missing-device)
add_test(NAME "robot-sim: bad options, a missing world, a start in an obstacle exit 2" COMMAND ${check_probe} robot-sim-options)
if(EXISTS ${FASTNAV_SHARED_DIR}/movingai/arena.map)
  add_test(NAME "robot-sim: a Moving AI world at twice real time" COMMAND ${check_probe} world-realtime ${FASTNAV_SHARED_DIR}/movingai/arena.map)
endif()
add_test(NAME "run: fastnav run drives fastnav-robot-sim round an unknown box over TCP" COMMAND ${check_probe} run-tcp)
add_test(NAME "run: fastnav run drives fastnav-robot-sim round an unknown box over a pty" COMMAND ${check_probe} run-pty)
add_test(NAME "run: a bad --config is refused with the reason, before connecting" COMMAND ${check_probe} run-bad-config)
