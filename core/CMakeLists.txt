# The static core: no heap, no exceptions, no RTTI, no OS. Builds for Linux and arm-none-eabi.
add_library(fastnav_core STATIC
  src/planner.cpp
  src/sonar.cpp
  src/occupancy.cpp
  src/costmap.cpp
  src/follower.cpp
  src/action_limiter.cpp
  src/dstar_lite.cpp
  src/compact_costmap.cpp   # the costmap in a microcontroller's RAM
  src/swept_disc.cpp)
add_library(fastnav::core ALIAS fastnav_core)
target_include_directories(fastnav_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(fastnav_core PRIVATE -fno-exceptions -fno-rtti)
# Fixed-size Eigen only: any heap use by Eigen inside the core asserts.
target_link_libraries(fastnav_core PUBLIC Eigen3::Eigen)
target_compile_definitions(fastnav_core PRIVATE EIGEN_NO_MALLOC)
target_link_libraries(fastnav_core PRIVATE fastnav_warnings)

# The core's tests live in tests/core/: core/ holds only code that obeys the core's rules.
