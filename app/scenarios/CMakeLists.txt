# Scenarios for the controller: known map, ground truth with unknown obstacles, start and goal,
# and whether the goal is reachable in the truth. Host code: grids on the heap.
add_library(fastnav_scenarios STATIC
  src/box.cpp
  src/truth.cpp
  src/layout.cpp
  src/fixed_scenarios.cpp
  src/office_1000.cpp
  src/generator.cpp
  src/random_scenario.cpp
  src/docked_scenario.cpp
  src/make_scenario.cpp)
add_library(fastnav::scenarios ALIAS fastnav_scenarios)
target_include_directories(fastnav_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(fastnav_scenarios PUBLIC fastnav::core fastnav::navigator PRIVATE fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_executable(scenarios_tests
    tests/test_paper_room.cpp
    tests/test_random_scenario.cpp
    tests/test_docked_scenario.cpp
    tests/test_office_1000.cpp
    tests/test_make_scenario.cpp)
  target_include_directories(scenarios_tests PRIVATE tests)
  target_link_libraries(scenarios_tests PRIVATE fastnav_test_main fastnav::scenarios fastnav_warnings)
  catch_discover_tests(scenarios_tests TEST_PREFIX "scenarios: ")
endif()
