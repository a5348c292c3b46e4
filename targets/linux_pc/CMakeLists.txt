# Composition root for a Linux PC: the fastnav tool with the host backends.
add_subdirectory(${PROJECT_SOURCE_DIR}/targets/linux_board ${CMAKE_BINARY_DIR}/targets/linux_board)
add_executable(fastnav main.cpp)
target_link_libraries(fastnav PRIVATE fastnav::cli fastnav_linux_board fastnav::pioneer fastnav::posix fastnav::bridge fastnav::host_sim fastnav_warnings)
