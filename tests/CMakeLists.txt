# Integration and conformance tests; the unit tests live beside their modules.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core_rules/CMakeLists.txt)
  add_subdirectory(core_rules)
endif()
if(TARGET fastnav)
  add_subdirectory(cli)
endif()
