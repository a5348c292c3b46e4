# Map and scenario loaders: Moving AI grids and scenarios, ROS map_server maps (YAML + PGM/PNG),
# plain images, ARIA/MobileSim .map files; writers for ROS maps, PNG pictures and Moving AI.
find_package(yaml-cpp REQUIRED)  # libyaml-cpp-dev
find_package(PNG REQUIRED)       # libpng-dev
# libnetpbm-dev ships no CMake package: an imported target from its header and library.
find_path(FASTNAV_NETPBM_INCLUDE_DIR netpbm/pnm.h)
find_library(FASTNAV_NETPBM_LIBRARY netpbm)
if(NOT FASTNAV_NETPBM_INCLUDE_DIR OR NOT FASTNAV_NETPBM_LIBRARY)
  message(FATAL_ERROR "libnetpbm not found: install libnetpbm-dev (scripts/deps)")
endif()
add_library(fastnav_netpbm INTERFACE)
target_include_directories(fastnav_netpbm SYSTEM INTERFACE ${FASTNAV_NETPBM_INCLUDE_DIR})
target_link_libraries(fastnav_netpbm INTERFACE ${FASTNAV_NETPBM_LIBRARY})

# The readers, without the writers (which need app/png's encoder): what the fuzz targets build.
set(FASTNAV_MAPS_READER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/file_bytes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/movingai.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/png_decode.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/netpbm_glue.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pnm_decode.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pixel_image.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/occupancy_image.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ros_yaml.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ros_map.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/aria_map.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/map_frame.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/loaded_map.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/load_text.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/load.cpp)

include(maps_text.cmake)  # fastnav::maps_text: Moving AI, ARIA and the core frame
set(_maps_other_readers ${FASTNAV_MAPS_READER_SOURCES})
get_target_property(_maps_text_sources fastnav_maps_text SOURCES)
list(REMOVE_ITEM _maps_other_readers ${_maps_text_sources})
fastnav_add_module(maps
  SOURCES
    ${_maps_other_readers}
    src/write_ros_map.cpp
    src/write_image_map.cpp
    src/write_movingai.cpp
  DEPENDS fastnav::core fastnav::hal fastnav::maps_text
  PRIVATE_DEPENDS fastnav::png yaml-cpp PNG::PNG fastnav_netpbm)

fastnav_add_tests(maps_tests PREFIX "maps: "
  SOURCES
    tests/test_movingai_parse.cpp
    tests/test_movingai_shared.cpp
    tests/test_occupancy_image.cpp
    tests/test_pixel_image.cpp
    tests/test_ros_map.cpp
    tests/test_aria_map.cpp
    tests/test_supercover.cpp
    tests/test_load_map.cpp
    tests/test_map_writers.cpp
    tests/test_round_trip.cpp
    tests/test_named_points.cpp
    tests/test_core_grid.cpp
  INCLUDES tests src
  DEFINITIONS FASTNAV_SHARED_DIR="${FASTNAV_SHARED_DIR}"
  DEPENDS fastnav::maps fastnav::core fastnav::png PNG::PNG)

include(cmake/fuzz_maps.cmake)  # tests/fuzz/fuzz_movingai.cpp, fuzz_ros_yaml.cpp, fuzz_map_image.cpp, fuzz_aria_map.cpp
