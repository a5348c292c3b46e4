# targets/robot_sim: fastnav-robot-sim
