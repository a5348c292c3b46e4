# A navigation run drawn as a PNG (libpng): maps, unknown obstacles, sensed cells, paths, trajectory.
# The PNG encoding itself is app/png's (fastnav::png), shared with the map writers.
find_package(PNG REQUIRED)
fastnav_add_module(render
  SOURCES
    src/image.cpp
    src/draw.cpp
    src/rasterize.cpp
    src/png_file.cpp
  PRIVATE_INCLUDES src
  DEPENDS fastnav::core fastnav::scenarios
  PRIVATE_DEPENDS fastnav::png PNG::PNG)

fastnav_add_tests(render_tests PREFIX "render: "
  SOURCES tests/test_write_png.cpp
  DEPENDS fastnav::render fastnav::pioneer_protocol PNG::PNG)
