# The planners fastnav is benchmarked against: the paper's textbook A* (Listing 1, linear
# open/closed lists) and Boost.Graph's astar_search, both on fastnav's integer step costs.
find_package(Boost 1.74 REQUIRED)

# Boost stays out of the public headers (BoostAStar is a pimpl), so it is a private dependency;
# Boost::headers is an imported target, so its include directory is a SYSTEM one.
fastnav_add_module(peers
  SOURCES
    src/textbook_astar.cpp
    src/boost_astar.cpp
  DEPENDS fastnav::core
  PRIVATE_DEPENDS Boost::headers)

# Peers against fastnav's FastAStar: random grids, a hand-drawn map, and Moving AI's arena.
fastnav_add_tests(peers_tests PREFIX "peers: "
  SOURCES
    tests/test_reference.cpp
    tests/test_random.cpp
    tests/test_movingai.cpp
  DEFINITIONS FASTNAV_PEERS_SHARED_DIR="${FASTNAV_SHARED_DIR}"
  DEPENDS fastnav::peers fastnav::maps fastnav::core)
