# fastnav::maps_text: the map readers that need no library (Moving AI and ARIA/MobileSim, through
# maps::load_text_map) and maps::to_core_grid. fastnav::maps builds every other format on it;
# targets/linux_arm (fastnav-arm, without libpng, yaml-cpp or netpbm for the target) links it
# alone. Included from either folder, so its paths are this file's own.
include_guard(GLOBAL)
set(_maps_dir ${CMAKE_CURRENT_LIST_DIR})
fastnav_add_module(maps_text
  SOURCES
    ${_maps_dir}/src/movingai.cpp
    ${_maps_dir}/src/aria_map.cpp
    ${_maps_dir}/src/load_text.cpp
    ${_maps_dir}/src/loaded_map.cpp
    ${_maps_dir}/src/core_grid.cpp
    ${_maps_dir}/src/file_bytes.cpp
  INCLUDE_DIR ${_maps_dir}/include
  PRIVATE_INCLUDES ${_maps_dir}/src
  DEPENDS fastnav::core fastnav::hal)
