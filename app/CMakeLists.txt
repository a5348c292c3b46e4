# The controller side: libraries beside the core that may use the heap and the OS.
#   maps/   map and scenario loaders (Moving AI now; ROS, images and ARIA maps later)
#   peers/  the planners fastnav is measured against (textbook A*, Boost.Graph A*)
#   cli/    the `fastnav` command-line tool's commands
add_subdirectory(maps)
add_subdirectory(peers)
add_subdirectory(cli)
