# The navigation controller: sense, plan, follow, replan, recover, on hal::RobotBase only.
add_library(fastnav_navigator STATIC
  src/profile.cpp
  src/control.cpp
  src/escape.cpp
  src/sensed_map.cpp
  src/route.cpp
  src/closer_look.cpp
  src/collision_monitor.cpp
  src/backup_room.cpp
  src/recovery.cpp
  src/navigator.cpp)
add_library(fastnav::navigator ALIAS fastnav_navigator)
target_include_directories(fastnav_navigator PUBLIC include PRIVATE src)
target_link_libraries(fastnav_navigator PUBLIC fastnav::core fastnav::hal PRIVATE fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_executable(navigator_tests
    tests/test_profile.cpp
    tests/test_parts.cpp
    tests/test_navigator.cpp)
  target_link_libraries(navigator_tests PRIVATE fastnav_test_main fastnav::navigator fastnav::host_sim fastnav_warnings)
  target_include_directories(navigator_tests PRIVATE src)  # the parts, tested alone
  catch_discover_tests(navigator_tests TEST_PREFIX "navigator: " PROPERTIES TIMEOUT 300)
endif()
