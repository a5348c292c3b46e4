# hal/host_link: the host link's codec (framing with CRC, the versioned messages): how a Linux
# host (`fastnav mcu`) and the firmware talk over the board's second UART. Pure code for both
# sides and the bare-metal image: no I/O, no heap, no exceptions.
set(FASTNAV_HOST_LINK_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/frame.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/messages.cpp)
fastnav_add_module(host_link STATIC_RULES SOURCES ${FASTNAV_HOST_LINK_SOURCES})

fastnav_add_tests(host_link_tests PREFIX "host link: " COUNT_ALLOCATIONS
  SOURCES tests/test_frame.cpp tests/test_messages.cpp
  DEPENDS fastnav::host_link)

include(FastnavFuzz)
fastnav_add_fuzzer(fuzz_host_link
  HARNESS ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_host_link.cpp
  SOURCES ${FASTNAV_HOST_LINK_SOURCES}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/include
  STANDALONE_LINK fastnav::host_link
  CORPUS ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/host_link
  LABEL "host link frames and messages" SECONDS 10 MAX_LEN 4096)
