# The controller side: libraries beside the core that may use the heap and the OS.
#   png/    the PNG encoder (libpng), shared by the map writers and render
#   maps/   map and scenario loaders (Moving AI now; ROS, images and ARIA maps later)
#   peers/  the planners fastnav is measured against (textbook A*, Boost.Graph A*)
#   navigator/  the navigation controller (sense, plan, follow, replan, recover; the core's rules)
#   nav_host/   the controller's host side: named profiles, texts, the run recorder
#   firmware/   the firmware's parts around the controller (the host link's board end); flashed
#   scenarios/  built-in and generated scenarios: known map, ground truth, start and goal
#   render/     a run drawn as a PNG
#   offline/    the paper's offline experiment: its test map, the weight sweep, a search's picture
#   cli/    the `fastnav` command-line tool's commands
add_subdirectory(png)
add_subdirectory(maps)
add_subdirectory(peers)
add_subdirectory(navigator)
add_subdirectory(nav_host)
add_subdirectory(firmware)
add_subdirectory(scenarios)
add_subdirectory(render)
add_subdirectory(offline)
add_subdirectory(cli)
