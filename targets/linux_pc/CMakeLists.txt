# Composition root for a Linux PC: fastnav, the host tool (every command), on the Linux board.
add_subdirectory(${PROJECT_SOURCE_DIR}/targets/linux_board ${CMAKE_BINARY_DIR}/targets/linux_board)
add_executable(fastnav main.cpp)
target_link_libraries(fastnav PRIVATE fastnav::cli fastnav_linux_board fastnav::host_sim fastnav_warnings)
