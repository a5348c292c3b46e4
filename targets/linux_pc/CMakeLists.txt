# Composition root for a Linux PC: the fastnav tool with the host backends.
add_executable(fastnav main.cpp)
target_link_libraries(fastnav PRIVATE fastnav::cli fastnav::pioneer fastnav::posix fastnav::bridge fastnav::host_sim fastnav_warnings)
