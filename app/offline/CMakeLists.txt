# The paper's offline experiment: its test map rebuilt (the Figure of Tables 1 and 2), the
# weight-sweep protocol over the textbook and the fast A*, and a search drawn as the figure is.
add_library(fastnav_offline STATIC
  src/figure_map.cpp
  src/sweep.cpp
  src/search_picture.cpp)
add_library(fastnav::offline ALIAS fastnav_offline)
target_include_directories(fastnav_offline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fastnav_offline
  PUBLIC fastnav::core fastnav::maps fastnav::render
  PRIVATE fastnav::peers fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_executable(offline_tests
    tests/test_figure_map.cpp
    tests/test_sweep.cpp
    tests/test_search_picture.cpp)
  target_link_libraries(offline_tests PRIVATE fastnav_test_main fastnav::offline fastnav_warnings)
  catch_discover_tests(offline_tests TEST_PREFIX "offline: ")
endif()
