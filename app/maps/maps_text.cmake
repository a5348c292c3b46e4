# fastnav::maps_text: the map readers that need no library (Moving AI and ARIA/MobileSim, through
# maps::load_text_map) and maps::to_core_grid. fastnav::maps builds every other format on it;
# targets/linux_arm (fastnav-arm, without libpng, yaml-cpp or netpbm for the target) links it
# alone. Included from either folder, so its paths are this file's own.
include_guard(GLOBAL)
set(_maps_dir ${CMAKE_CURRENT_LIST_DIR})
add_library(fastnav_maps_text STATIC
  ${_maps_dir}/src/movingai.cpp
  ${_maps_dir}/src/aria_map.cpp
  ${_maps_dir}/src/load_text.cpp
  ${_maps_dir}/src/loaded_map.cpp
  ${_maps_dir}/src/core_grid.cpp
  ${_maps_dir}/src/file_bytes.cpp)
add_library(fastnav::maps_text ALIAS fastnav_maps_text)
target_include_directories(fastnav_maps_text PUBLIC ${_maps_dir}/include PRIVATE ${_maps_dir}/src)
target_link_libraries(fastnav_maps_text PUBLIC fastnav::core fastnav::hal PRIVATE fastnav_warnings)
