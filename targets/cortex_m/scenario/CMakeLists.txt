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

if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(_sources test_scenario.cpp)
  set(_depends fastnav_cortex_m_scenario)
  if(TARGET fastnav::scenarios)
    # On the host: the constant tables are the app's paper room, cell for cell.
    list(APPEND _sources test_paper_room_tables.cpp)
    list(APPEND _depends fastnav::scenarios)
  endif()
  fastnav_add_tests(cortex_m_scenario_tests PREFIX "cortex_m: " TIMEOUT 300
    SOURCES ${_sources}
    DEPENDS ${_depends})
endif()
