# Integration and conformance tests; the unit tests live beside their modules.
add_subdirectory(core_rules)
if(FASTNAV_BUILD_HOST)
  add_subdirectory(cli)
endif()
