# The navigation controller: sense, plan, follow, replan, recover, on hal::RobotBase only.
fastnav_add_module(navigator
  SOURCES
    src/profile.cpp
    src/control.cpp
    src/escape.cpp
    src/sensed_map.cpp
    src/route.cpp
    src/closer_look.cpp
    src/collision_monitor.cpp
    src/backup_room.cpp
    src/recovery.cpp
    src/navigator.cpp
  PRIVATE_INCLUDES src
  DEPENDS fastnav::core fastnav::hal)

fastnav_add_tests(navigator_tests PREFIX "navigator: " TIMEOUT 300
  SOURCES
    tests/test_profile.cpp
    tests/test_parts.cpp   # the parts alone (src/), on core grids
    tests/test_navigator.cpp
  INCLUDES src
  DEPENDS fastnav::navigator fastnav::host_sim)
