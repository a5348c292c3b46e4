# A navigation run drawn as a PNG (libpng): maps, unknown obstacles, sensed cells, paths, trajectory.
# The PNG encoding itself is app/png's (fastnav::png), shared with the map writers.
find_package(PNG REQUIRED)
add_library(fastnav_render STATIC
  src/image.cpp
  src/draw.cpp
  src/rasterize.cpp
  src/png_file.cpp)
add_library(fastnav::render ALIAS fastnav_render)
target_include_directories(fastnav_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(fastnav_render PUBLIC fastnav::core fastnav::scenarios PRIVATE fastnav::png PNG::PNG fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_executable(render_tests tests/test_write_png.cpp)
  target_link_libraries(render_tests PRIVATE fastnav_test_main fastnav::render PNG::PNG fastnav_warnings)
  catch_discover_tests(render_tests TEST_PREFIX "render: ")
endif()
