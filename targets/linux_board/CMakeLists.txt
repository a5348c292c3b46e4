# targets/linux_board: the Linux board, one for the platform family (linux_pc's fastnav,
# linux_arm's fastnav-arm): the clock, the robot links (serial, TCP, CAN through ISO-TP) to a
# Pioneer with the parameters the user chose, the telemetry sinks, and the host bridge's
# tools, as the tool's cli::Platform (board.hpp). Built once, from the hal backends.
# Its headers (board.hpp, links.hpp) are in this folder; board.hpp includes app/cli's
# cli::Platform header only, not the fastnav::cli_robot library, hence the extra folder.
fastnav_add_module(linux_board
  SOURCES
    board.cpp
    pioneer_robot.cpp
    can_link.cpp
    telemetry_sink.cpp
    bridge.cpp
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS fastnav::hal fastnav::core
  PRIVATE_DEPENDS fastnav::pioneer fastnav::posix fastnav::bridge)
target_include_directories(fastnav_linux_board PUBLIC ${PROJECT_SOURCE_DIR}/app/cli/include)
