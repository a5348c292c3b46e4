# host_sim: filled in by the simulator work
