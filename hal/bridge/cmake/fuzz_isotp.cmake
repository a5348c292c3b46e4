# The fuzz target of the ISO-TP decoder (tests/fuzz/fuzz_isotp.cpp): cmake/FastnavFuzz.cmake.
include(FastnavFuzz)
fastnav_add_fuzzer(fuzz_isotp
  HARNESS ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_isotp.cpp
  SOURCES ${FASTNAV_BRIDGE_CODEC_SOURCES}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/hal/include ${PROJECT_SOURCE_DIR}/core/include
  SYSTEM_INCLUDES_FROM Eigen3::Eigen
  STANDALONE_LINK fastnav::bridge_codec
  CORPUS ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/isotp
  LABEL "isotp segmentation decoder" SECONDS 15 MAX_LEN 2048)
