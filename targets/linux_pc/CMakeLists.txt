# Composition root for a Linux PC: the fastnav tool with the host backends.
if(NOT TARGET fastnav_cli)  # TEMP while the parts land
  return()
endif()
add_executable(fastnav main.cpp)
target_link_libraries(fastnav PRIVATE fastnav::cli fastnav_warnings)
