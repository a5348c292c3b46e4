# The Cortex-M image's scenario: portable code over the core only (header-only here), built
# into the image by targets/cortex_m and, on Linux (the host, or Arm Linux under qemu-user),
# into its tests: the same scenario with the core's original FastAStar and Costmap and with
# the compact ones the image uses, both against the expected figures the image checks.
add_library(fastnav_cortex_m_scenario INTERFACE)
# The robot's sonar ring comes from the Pioneer robot table (static data, no heap).
target_sources(fastnav_cortex_m_scenario INTERFACE ${PROJECT_SOURCE_DIR}/hal/pioneer/src/robot_table.cpp)
target_include_directories(fastnav_cortex_m_scenario INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/hal/pioneer/include)
target_link_libraries(fastnav_cortex_m_scenario INTERFACE fastnav::core)
target_compile_definitions(fastnav_cortex_m_scenario INTERFACE EIGEN_NO_MALLOC)

if(FASTNAV_BUILD_TESTS AND NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_executable(cortex_m_scenario_tests test_scenario.cpp)
  target_link_libraries(cortex_m_scenario_tests PRIVATE fastnav_test_main fastnav_cortex_m_scenario fastnav_warnings)
  if(TARGET fastnav::scenarios)
    # On the host: the constant tables are the app's paper room, cell for cell.
    target_sources(cortex_m_scenario_tests PRIVATE test_paper_room_tables.cpp)
    target_link_libraries(cortex_m_scenario_tests PRIVATE fastnav::scenarios)
  endif()
  catch_discover_tests(cortex_m_scenario_tests TEST_PREFIX "cortex_m: " PROPERTIES TIMEOUT 300)
endif()
