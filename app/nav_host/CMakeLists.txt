# The host's side of the controller (heap and text allowed): named profiles and parameter
# parsing, the sentences for reasons and trace lines, and the recorder that builds a run's long
# report (trajectory, paths, per-cycle times) from what the controller exposes.
fastnav_add_module(nav_host
  SOURCES
    src/profiles.cpp
    src/texts.cpp
    src/run_recorder.cpp
  DEPENDS fastnav::navigator)

fastnav_add_tests(nav_host_tests PREFIX "nav_host: "
  SOURCES
    tests/test_profiles.cpp
    tests/test_texts.cpp
    tests/test_run_recorder.cpp
  DEPENDS fastnav::nav_host)
