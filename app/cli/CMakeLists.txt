# The command-line tools' commands: fastnav::cli_robot (cli::Tool, probe and run: cli_robot.cmake)
# and fastnav::cli (every other command, on the host's libraries); targets/ hold the main()s.
include(cli_robot.cmake)
fastnav_add_cli_robot(MAP_READER known_map.cpp MAPS fastnav::maps)

fastnav_add_module(cli
  SOURCES
    src/cli.cpp
    src/names.cpp
    src/workspace.cpp
    src/cmd_scen.cpp
    src/cmd_bench.cpp
    src/cmd_demo.cpp
    src/cmd_occupancy_eval.cpp
    src/cmd_replan_bench.cpp
    src/cmd_sim.cpp
    src/sim_run.cpp
    src/map_input.cpp
    src/cmd_plan.cpp
    src/cmd_sweep.cpp
    src/cmd_bridge.cpp
    src/cmd_mcu.cpp
    src/mcu_client.cpp
  PRIVATE_INCLUDES src
  DEPENDS fastnav::cli_robot fastnav::core fastnav::hal
  PRIVATE_DEPENDS fastnav::host_link fastnav::maps fastnav::peers fastnav::navigator fastnav::nav_host fastnav::scenarios fastnav::render fastnav::offline
    CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(fastnav_cli PRIVATE FASTNAV_DEFAULT_DATA_DIR="${FASTNAV_SHARED_DIR}/movingai")

# fastnav mcu's client against the board's own host-link service, over a real socket pair.
fastnav_add_tests(mcu_client_tests PREFIX "mcu: " TIMEOUT 60
  SOURCES tests/test_mcu_client.cpp src/mcu_client.cpp
  INCLUDES src
  DEPENDS fastnav::host_link fastnav::firmware fastnav::posix)
