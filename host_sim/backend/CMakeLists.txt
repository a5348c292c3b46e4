# The simulator's HAL backend: SimulatedBase (hal::RobotBase on the model in simulated time),
# RobotEmulator (the robot side of the Pioneer protocol over any hal::ByteStream) and the SIP
# encoding they share. Host code: it may use the heap, not in its per-step work.
fastnav_add_module(host_sim
  SOURCES
    src/simulated_base.cpp
    src/sip_from_model.cpp
    src/robot_emulator.cpp
  PRIVATE_INCLUDES src
  DEPENDS fastnav::sim_model fastnav::core fastnav::hal fastnav::pioneer_protocol)

fastnav_add_tests(host_sim_tests PREFIX "host_sim: "
  SOURCES
    tests/test_simulated_base.cpp
    tests/test_emulator_handshake.cpp
    tests/test_emulator_commands.cpp
    tests/test_emulator_link.cpp
  INCLUDES tests
  DEPENDS fastnav_test_hexlog fastnav::host_sim)

# The per-step work allocates nothing: its own executable, since it replaces operator new and
# wraps the C allocator (COUNT_ALLOCATIONS: the counter is the core tests' one).
fastnav_add_tests(host_sim_alloc_tests PREFIX "host_sim: " COUNT_ALLOCATIONS
  SOURCES tests/test_no_alloc.cpp
  INCLUDES tests
  DEPENDS fastnav::host_sim)
