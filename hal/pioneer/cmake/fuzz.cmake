# The Pioneer protocol's fuzz targets (tests/fuzz/): the packet codec and the `.p` file reader,
# over the protocol library's sources (cmake/FastnavFuzz.cmake says how they are built and run).
include(FastnavFuzz)
set(_pioneer_fuzz_code
  SOURCES ${FASTNAV_PIONEER_PROTOCOL_SOURCES}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/core/include ${PROJECT_SOURCE_DIR}/hal/include
  SYSTEM_INCLUDES_FROM Eigen3::Eigen
  STANDALONE_LINK fastnav::pioneer_protocol)
fastnav_add_fuzzer(fuzz_pioneer_packet ${_pioneer_fuzz_code}
  HARNESS ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_pioneer_packet.cpp
  CORPUS ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/pioneer_packet
  LABEL "pioneer packet" SECONDS 20 MAX_LEN 4096)
fastnav_add_fuzzer(fuzz_param_file ${_pioneer_fuzz_code}
  HARNESS ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_param_file.cpp
  CORPUS ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/param_file
  LABEL "param file" SECONDS 10 MAX_LEN 4096)
