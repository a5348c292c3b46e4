# targets/linux_board: the Linux board, one for the platform family (linux_pc's fastnav,
# linux_arm's fastnav-arm): the clock, the robot links (serial, TCP, CAN through ISO-TP) to a
# Pioneer with the parameters the user chose, the telemetry sinks, and the host bridge's
# tools, as the tool's cli::Platform (board.hpp). Built once, from the hal backends.
add_library(fastnav_linux_board STATIC
  board.cpp
  pioneer_robot.cpp
  can_link.cpp
  telemetry_sink.cpp
  bridge.cpp)
target_include_directories(fastnav_linux_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/app/cli/include)
target_link_libraries(fastnav_linux_board
  PUBLIC fastnav::hal fastnav::core
  PRIVATE fastnav::pioneer fastnav::posix fastnav::bridge fastnav_warnings)
