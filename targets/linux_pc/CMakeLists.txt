# Composition root for a Linux PC: fastnav, the host tool (every command), on the Linux board.
if(NOT TARGET fastnav_linux_board)  # one board, whichever Linux root comes first
  add_subdirectory(${PROJECT_SOURCE_DIR}/targets/linux_board ${CMAKE_BINARY_DIR}/targets/linux_board)
endif()
add_executable(fastnav main.cpp)
target_link_libraries(fastnav PRIVATE fastnav::cli fastnav_linux_board fastnav::host_sim fastnav_warnings)
