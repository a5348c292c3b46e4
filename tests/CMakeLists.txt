# Every test suite of the core, and the integration and conformance tests. (The app's unit
# tests live beside their modules; the core's live here, so that core/ holds only code that
# obeys the core's rules.)
add_subdirectory(core)
add_subdirectory(core_rules)
if(FASTNAV_BUILD_HOST)
  add_subdirectory(cli)
  add_subdirectory(integration)
endif()
