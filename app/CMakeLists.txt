# The controller side: libraries beside the core that may use the heap and the OS.
#   maps/   map and scenario loaders (Moving AI now; ROS, images and ARIA maps later)
#   peers/  the planners fastnav is measured against (textbook A*, Boost.Graph A*)
#   cli/    the `fastnav` command-line tool's commands
foreach(part maps peers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)  # TEMP while the parts land
    add_subdirectory(${part})
  endif()
endforeach()
if(TARGET fastnav_maps AND TARGET fastnav_peers)
  add_subdirectory(cli)
endif()
