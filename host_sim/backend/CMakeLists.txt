# The simulator's HAL backend: SimulatedBase (hal::RobotBase on the model in simulated time),
# RobotEmulator (the robot side of the Pioneer protocol over any hal::ByteStream) and the SIP
# encoding they share. Host code: it may use the heap, not in its per-step work.
add_library(fastnav_host_sim STATIC
  src/simulated_base.cpp
  src/sip_from_model.cpp
  src/robot_emulator.cpp)
add_library(fastnav::host_sim ALIAS fastnav_host_sim)
target_include_directories(fastnav_host_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(fastnav_host_sim
  PUBLIC fastnav::sim_model fastnav::core fastnav::hal fastnav::pioneer_protocol
  PRIVATE fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_executable(host_sim_tests
    tests/test_simulated_base.cpp
    tests/test_emulator_handshake.cpp
    tests/test_emulator_commands.cpp
    tests/test_emulator_link.cpp)
  target_link_libraries(host_sim_tests PRIVATE fastnav_test_main fastnav_test_hexlog fastnav::host_sim fastnav_warnings)
  target_include_directories(host_sim_tests PRIVATE tests)
  catch_discover_tests(host_sim_tests TEST_PREFIX "host_sim: ")
endif()

if(FASTNAV_BUILD_TESTS)
  # The per-step work allocates nothing: its own executable, since it replaces operator new and
  # wraps the C allocator (the counter is the core tests' one).
  add_executable(host_sim_alloc_tests
    tests/test_no_alloc.cpp
    ${PROJECT_SOURCE_DIR}/tests/core/alloc_counter.cpp)
  target_include_directories(host_sim_alloc_tests PRIVATE tests ${PROJECT_SOURCE_DIR}/tests/core)
  target_link_libraries(host_sim_alloc_tests PRIVATE fastnav_test_main fastnav::host_sim fastnav_warnings)
  target_link_options(host_sim_alloc_tests PRIVATE
    "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free,--wrap=aligned_alloc,--wrap=posix_memalign")
  catch_discover_tests(host_sim_alloc_tests TEST_PREFIX "host_sim: ")
endif()
