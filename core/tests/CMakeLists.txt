# Unit tests beside the module they test (PX4 style).
find_package(Catch2 2 REQUIRED)
add_executable(core_tests
  main.cpp
  test_grid.cpp
  test_planner_reference.cpp)
target_link_libraries(core_tests PRIVATE fastnav::core Catch2::Catch2 fastnav_warnings)
include(Catch)
catch_discover_tests(core_tests TEST_PREFIX "core: ")
