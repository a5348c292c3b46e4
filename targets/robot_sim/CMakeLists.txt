# fastnav-robot-sim: the host simulator behind a real link (TCP or a pty), so the unchanged
# fastnav tool, or ARIA, connects to it as to a Pioneer 2DX.
find_package(CLI11 REQUIRED)
add_executable(fastnav-robot-sim
  main.cpp
  options.cpp
  serve.cpp
  world_file.cpp)
target_link_libraries(fastnav-robot-sim PRIVATE
  fastnav::host_sim fastnav::pioneer fastnav::maps fastnav::scenarios fastnav::posix CLI11::CLI11 fastnav_warnings)
