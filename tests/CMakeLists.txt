# Every test suite of the core, and the integration and conformance tests. (The app's unit
# tests live beside their modules; the core's live here, so that core/ holds only code that
# obeys the core's rules.)
add_subdirectory(core)
if(NOT CMAKE_CROSSCOMPILING)  # checks of the source text: the host build's, once
  add_subdirectory(core_rules)
  add_subdirectory(layering)
endif()
if(FASTNAV_BUILD_HOST)
  add_subdirectory(cli)
  add_subdirectory(integration)
endif()
