# targets/linux_board: what the Linux composition roots (linux_pc's fastnav, linux_arm's
# fastnav-arm) share: the Pioneer robot link as the tool's OpenedRobot, with the robot's
# parameters chosen as the user says (--robot-model, --robot-params).
if(TARGET fastnav_linux_board)
  return()
endif()
add_library(fastnav_linux_board STATIC pioneer_robot.cpp)
target_include_directories(fastnav_linux_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/app/cli/include)
target_link_libraries(fastnav_linux_board PUBLIC fastnav::pioneer fastnav::hal PRIVATE fastnav_warnings)
