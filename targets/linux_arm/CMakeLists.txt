# targets/linux_arm: fastnav-arm, the navigation controller for the robot's onboard computer
# (aarch64 or armhf Linux): the robot commands `run` and `probe` (app/cli's fastnav::cli_robot,
# the host tool's own) on the Linux board (targets/linux_board: serial, TCP and CAN links to a
# Pioneer, telemetry sinks), with the controller (app/navigator) and the map readers that need no
# library (app/maps: Moving AI and ARIA/MobileSim, through maps::load_text_map, and
# maps::to_core_grid). Without the host tool's offline commands, other map formats and simulator,
# so it needs no Boost, libpng, yaml-cpp or netpbm built for the target: CLI11 and nlohmann-json
# are header-only. Configure with a toolchains/ file and -DFASTNAV_BUILD_HOST=OFF
# -DFASTNAV_BUILD_LINUX_ARM=ON (scripts/cross-test does). In a host build (an Arm machine) it
# links the host's libraries instead, and its `run` reads every map format.

# The libraries the controller needs, when the host build did not bring them; only what
# fastnav-arm links is built, and their own test suites stay with the host build.
if(NOT TARGET fastnav::navigator)
  block(SCOPE_FOR VARIABLES)
    set(FASTNAV_BUILD_TESTS OFF)
    add_subdirectory(${PROJECT_SOURCE_DIR}/hal ${CMAKE_BINARY_DIR}/hal EXCLUDE_FROM_ALL)
    add_subdirectory(${PROJECT_SOURCE_DIR}/app/navigator ${CMAKE_BINARY_DIR}/app/navigator EXCLUDE_FROM_ALL)
    add_subdirectory(${PROJECT_SOURCE_DIR}/app/nav_host ${CMAKE_BINARY_DIR}/app/nav_host EXCLUDE_FROM_ALL)
  endblock()
endif()
if(NOT TARGET fastnav::cli_robot)
  # app/maps' readers that need no library (its CMakeLists finds libpng, yaml-cpp and netpbm).
  include(${PROJECT_SOURCE_DIR}/app/maps/maps_text.cmake)
  include(${PROJECT_SOURCE_DIR}/app/cli/cli_robot.cmake)
  fastnav_add_cli_robot(MAP_READER known_map_text.cpp MAPS fastnav_maps_text)
endif()

if(NOT TARGET fastnav_linux_board)  # one board, whichever Linux root comes first
  add_subdirectory(${PROJECT_SOURCE_DIR}/targets/linux_board ${CMAKE_BINARY_DIR}/targets/linux_board)
endif()
add_executable(fastnav-arm main.cpp)
target_link_libraries(fastnav-arm PRIVATE fastnav::cli_robot fastnav_linux_board fastnav_warnings)

# Under qemu-user (a cross build) or natively (an Arm machine): fastnav-arm against the host
# simulator over TCP and a pty, with the host tool's own end-to-end checks. The simulator is a
# host program: -DFASTNAV_ROBOT_SIM=<host build>/bin/fastnav-robot-sim.
set(FASTNAV_ROBOT_SIM "" CACHE FILEPATH "fastnav-robot-sim built for this machine, for fastnav-arm's end-to-end tests")
set(FASTNAV_HOST_TOOL "" CACHE FILEPATH "fastnav built for this machine (its bridge), for fastnav-arm's test over udpcan:")
if(FASTNAV_BUILD_TESTS AND FASTNAV_ROBOT_SIM)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  # check_probe.py runs one executable: a wrapper that starts fastnav-arm through the emulator.
  set(_wrapper ${CMAKE_CURRENT_BINARY_DIR}/fastnav-arm-run)
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "\" \"" _emulator)
    set(_emulator "\"${_emulator}\" ")
  else()
    set(_emulator "")
  endif()
  file(GENERATE OUTPUT ${_wrapper} CONTENT "#!/bin/sh\nexec ${_emulator}\"$<TARGET_FILE:fastnav-arm>\" \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(_check ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/integration/check_probe.py ${_wrapper} ${FASTNAV_ROBOT_SIM})
  set(_arch ${CMAKE_SYSTEM_PROCESSOR})
  add_test(NAME "linux_arm (${_arch}): probe --drive against fastnav-robot-sim over TCP" COMMAND ${_check} tcp)
  add_test(NAME "linux_arm (${_arch}): probe --drive against fastnav-robot-sim over a pty" COMMAND ${_check} pty)
  add_test(NAME "linux_arm (${_arch}): a refused connection exits 1 with the reason" COMMAND ${_check} refused)
  add_test(NAME "linux_arm (${_arch}): malformed robot addresses exit 2" COMMAND ${_check} bad-address)
  add_test(NAME "linux_arm (${_arch}): run drives fastnav-robot-sim round an unknown box over TCP" COMMAND ${_check} run-tcp)
  add_test(NAME "linux_arm (${_arch}): run drives fastnav-robot-sim round an unknown box over a pty" COMMAND ${_check} run-pty)
  add_test(NAME "linux_arm (${_arch}): malformed --start and --goal exit 2, before connecting" COMMAND ${_check} run-bad-places)
  add_test(NAME "linux_arm (${_arch}): can: and udpcan: robot addresses: malformed exit 2, a missing interface exits 1" COMMAND ${_check} can-address)
  if(FASTNAV_HOST_TOOL)
    add_test(NAME "linux_arm (${_arch}): probe --drive over --robot udpcan: through the host's bridge" COMMAND ${_check} can-tunnel ${FASTNAV_HOST_TOOL})
    set_tests_properties("linux_arm (${_arch}): probe --drive over --robot udpcan: through the host's bridge" PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)
  endif()
  set_tests_properties(
    "linux_arm (${_arch}): probe --drive against fastnav-robot-sim over TCP"
    "linux_arm (${_arch}): probe --drive against fastnav-robot-sim over a pty"
    "linux_arm (${_arch}): run drives fastnav-robot-sim round an unknown box over TCP"
    "linux_arm (${_arch}): run drives fastnav-robot-sim round an unknown box over a pty"
    PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)
endif()
