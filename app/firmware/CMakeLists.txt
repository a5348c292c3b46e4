# app/firmware: the firmware's application parts around the controller (flashed, so under the
# core's rules): the host link's board end (map upload, runs, status, telemetry).
fastnav_add_module(firmware STATIC_RULES
  SOURCES
    src/host_link_service.cpp
    src/navigator_control.cpp
  DEPENDS fastnav::core fastnav::hal fastnav::host_link fastnav::navigator)

fastnav_add_tests(firmware_tests PREFIX "firmware: " COUNT_ALLOCATIONS
  SOURCES
    tests/test_host_link_service.cpp
    tests/test_cycle_times.cpp
    tests/test_navigator_control.cpp  # over the host simulator's robot base
  DEPENDS fastnav::firmware fastnav::host_sim)
