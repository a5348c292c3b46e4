# Peers against fastnav's FastAStar: random grids, a hand-drawn map, and Moving AI's arena.
add_executable(peers_tests
  test_reference.cpp
  test_random.cpp
  test_movingai.cpp)
target_link_libraries(peers_tests PRIVATE fastnav_test_main fastnav::peers fastnav::maps fastnav::core fastnav_warnings)
target_compile_definitions(peers_tests PRIVATE FASTNAV_PEERS_SHARED_DIR="${FASTNAV_SHARED_DIR}")
catch_discover_tests(peers_tests TEST_PREFIX "peers: ")
