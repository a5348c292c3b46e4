# The planners fastnav is benchmarked against: the paper's textbook A* (Listing 1, linear
# open/closed lists) and Boost.Graph's astar_search, both on fastnav's integer step costs.
find_package(Boost 1.74 REQUIRED)

add_library(fastnav_peers STATIC
  src/textbook_astar.cpp
  src/boost_astar.cpp)
add_library(fastnav::peers ALIAS fastnav_peers)
target_include_directories(fastnav_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Boost stays out of the public headers (BoostAStar is a pimpl), so it is a private dependency;
# Boost::headers is an imported target, so its include directory is a SYSTEM one.
target_link_libraries(fastnav_peers
  PUBLIC fastnav::core
  PRIVATE Boost::headers fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
