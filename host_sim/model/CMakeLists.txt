# The simulation model: the ground truth, the Pioneer-family robot's kinematics, stall and
# bumpers, and its sonar ring cast in the world. Core only (no HAL, no protocol): simulated
# time is its own (sim_time.hpp). Host code: the world's grid is on the heap, the per-step
# work allocates nothing.
add_library(fastnav_sim_model STATIC
  src/world.cpp
  src/sonar_ring.cpp
  src/pioneer_model.cpp)
add_library(fastnav::sim_model ALIAS fastnav_sim_model)
target_include_directories(fastnav_sim_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fastnav_sim_model PUBLIC fastnav::core PRIVATE fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  # The tests take their robots from the Pioneer robot table (tests may compose anything).
  add_executable(host_sim_model_tests
    tests/test_world.cpp
    tests/test_model_motion.cpp
    tests/test_model_contact.cpp
    tests/test_model_sonar.cpp)
  target_link_libraries(host_sim_model_tests PRIVATE fastnav_test_main fastnav::sim_model fastnav::pioneer_protocol
    fastnav_warnings)
  target_include_directories(host_sim_model_tests PRIVATE tests)
  catch_discover_tests(host_sim_model_tests TEST_PREFIX "host_sim: ")
endif()
