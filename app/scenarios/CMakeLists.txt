# Scenarios for the controller: known map, ground truth with unknown obstacles, start and goal,
# and whether the goal is reachable in the truth. Host code: grids on the heap.
fastnav_add_module(scenarios
  SOURCES
    src/box.cpp
    src/truth.cpp
    src/layout.cpp
    src/fixed_scenarios.cpp
    src/office_1000.cpp
    src/generator.cpp
    src/random_scenario.cpp
    src/docked_scenario.cpp
    src/make_scenario.cpp
  PRIVATE_INCLUDES src
  DEPENDS fastnav::core fastnav::navigator)

fastnav_add_tests(scenarios_tests PREFIX "scenarios: "
  SOURCES
    tests/test_paper_room.cpp
    tests/test_random_scenario.cpp
    tests/test_docked_scenario.cpp
    tests/test_office_1000.cpp
    tests/test_make_scenario.cpp
  INCLUDES tests
  DEPENDS fastnav::scenarios fastnav::pioneer_protocol)
