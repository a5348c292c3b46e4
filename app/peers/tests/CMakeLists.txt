# Peers against fastnav's FastAStar: random grids, a hand-drawn map, and Moving AI's arena.
find_package(Catch2 2 REQUIRED)
add_executable(peers_tests
  main.cpp
  test_reference.cpp
  test_random.cpp
  test_movingai.cpp)
target_link_libraries(peers_tests PRIVATE fastnav::peers fastnav::core Catch2::Catch2 fastnav_warnings)
# GCC 12 with -fsanitize reports a false -Wmaybe-uninitialized inside <functional> for Catch's
# main (std::regex); only that translation unit, which holds no fastnav code, is exempted.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
target_compile_definitions(peers_tests PRIVATE FASTNAV_PEERS_SHARED_DIR="${FASTNAV_SHARED_DIR}")
include(Catch)
catch_discover_tests(peers_tests TEST_PREFIX "peers: ")
