# The host simulator, split as ArduPilot splits SITL's physics from AP_HAL_SITL:
#   model/    the simulation model: ground-truth world, Pioneer kinematics, sonar ray casting.
#             Core only (fastnav::sim_model); stepped by whoever runs it.
#   backend/  the simulator's HAL side: the in-process hal::RobotBase (SimulatedBase), the
#             robot side of the Pioneer protocol (RobotEmulator), SIP encoding. The interfaces,
#             the Pioneer codec and the model (fastnav::host_sim).
add_subdirectory(model)
add_subdirectory(backend)
