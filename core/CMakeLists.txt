# The static core: no heap, no exceptions, no RTTI, no OS. Builds for Linux and arm-none-eabi.
add_library(fastnav_core STATIC
  src/planner.cpp)
add_library(fastnav::core ALIAS fastnav_core)
target_include_directories(fastnav_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(fastnav_core PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(fastnav_core PRIVATE fastnav_warnings)

if(FASTNAV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
