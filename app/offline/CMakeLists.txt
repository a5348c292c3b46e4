# The paper's offline experiment: its test map rebuilt (the Figure of Tables 1 and 2), the
# weight-sweep protocol over the textbook and the fast A*, and a search drawn as the figure is.
fastnav_add_module(offline
  SOURCES
    src/figure_map.cpp
    src/sweep.cpp
    src/search_picture.cpp
  DEPENDS fastnav::core fastnav::maps fastnav::render
  PRIVATE_DEPENDS fastnav::peers fastnav::navigator)  # navigator: its map capacity only

fastnav_add_tests(offline_tests PREFIX "offline: "
  SOURCES
    tests/test_figure_map.cpp
    tests/test_sweep.cpp
    tests/test_search_picture.cpp
  DEPENDS fastnav::offline)
