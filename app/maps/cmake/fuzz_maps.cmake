# The maps' fuzz targets (tests/fuzz/): cmake/FastnavFuzz.cmake says how they are built and run.
# The ROS YAML, image and ARIA readers are fuzzed over the readers' sources (without the
# writers); fuzz_movingai keeps its smoke run (corpus + 20,000 inputs).
include(FastnavFuzz)
set(_maps_fuzz_includes ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/core/include
  ${PROJECT_SOURCE_DIR}/hal/include)
fastnav_add_fuzzer(fuzz_movingai SMOKE
  HARNESS ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_movingai.cpp
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/movingai.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/file_bytes.cpp
  INCLUDES ${_maps_fuzz_includes}
  SYSTEM_INCLUDES_FROM Eigen3::Eigen
  STANDALONE_LINK fastnav::maps
  CORPUS ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/movingai
  LABEL "movingai")
# name, label, -max_len: a map header or YAML needs little; images a few kB.
foreach(_target IN ITEMS "ros_yaml;ros yaml;4096" "aria_map;aria map;4096" "map_image;map image;16384")
  list(GET _target 0 _name)
  list(GET _target 1 _label)
  list(GET _target 2 _max_len)
  fastnav_add_fuzzer(fuzz_${_name}
    HARNESS ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_${_name}.cpp
    SOURCES ${FASTNAV_MAPS_READER_SOURCES}
    INCLUDES ${_maps_fuzz_includes}
    SYSTEM_INCLUDES_FROM Eigen3::Eigen fastnav_netpbm
    LIBRARIES yaml-cpp ${PNG_LIBRARIES} ${FASTNAV_NETPBM_LIBRARY}
    STANDALONE_LINK fastnav::maps
    CORPUS ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${_name}
    LABEL "${_label}" SECONDS 10 MAX_LEN ${_max_len})
endforeach()
