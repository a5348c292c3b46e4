# fastnav::cli_robot: cli::Tool and the robot commands (probe, run) with what they need, the
# library every Linux tool links (targets/linux_pc's fastnav, targets/linux_arm's fastnav-arm;
# fastnav::cli adds the host commands). `run --map` reads what MAP_READER reads, chosen by the
# build: src/known_map.cpp (every format, with fastnav::maps) or src/known_map_text.cpp (Moving
# AI and ARIA, without an image or YAML library); MAPS is the library it needs.
include_guard(GLOBAL)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

function(fastnav_add_cli_robot)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "MAP_READER" "MAPS")
  # Called from app/cli or from targets/linux_arm: the paths are app/cli's own.
  set(_dir ${PROJECT_SOURCE_DIR}/app/cli)
  fastnav_add_module(cli_robot
    SOURCES
      ${_dir}/src/tool.cpp
      ${_dir}/src/robot_commands.cpp
      ${_dir}/src/cmd_probe.cpp
      ${_dir}/src/cmd_run.cpp
      ${_dir}/src/option_checks.cpp
      ${_dir}/src/robot_options.cpp
      ${_dir}/src/profile_overrides.cpp
      ${_dir}/src/stats.cpp
      ${_dir}/src/text_numbers.cpp
      ${_dir}/src/${arg_MAP_READER}
    INCLUDE_DIR ${_dir}/include
    PRIVATE_INCLUDES ${_dir}/src
    DEPENDS fastnav::core fastnav::hal CLI11::CLI11
    PRIVATE_DEPENDS ${arg_MAPS} fastnav::navigator fastnav::nav_host nlohmann_json::nlohmann_json)
endfunction()
