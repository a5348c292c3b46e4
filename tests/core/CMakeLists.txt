# Unit tests beside the module they test (PX4 style).
add_executable(core_tests
  test_grid.cpp
  test_planner_reference.cpp
  test_planner_property.cpp
  test_planner_expanded.cpp
  test_sonar.cpp
  test_occupancy.cpp
  test_costmap.cpp
  test_follower.cpp
  test_limiter.cpp
  test_dstar_lite.cpp
  test_compact_planner.cpp   # the microcontroller variants against the originals
  test_planner_fingerprint.cpp  # the answers before the one search, query by query
  test_compact_costmap.cpp
  test_swept_disc.cpp)
# The tests' sonar ring is the 2DX's from the Pioneer robot table (static data over the core).
set(_robot_table ${PROJECT_SOURCE_DIR}/hal/pioneer/src/robot_table.cpp)
target_sources(core_tests PRIVATE ${_robot_table})
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/hal/pioneer/include)
target_link_libraries(core_tests PRIVATE fastnav_test_main fastnav::core Catch2::Catch2 fastnav_warnings)
catch_discover_tests(core_tests TEST_PREFIX "core: ")

# The no-allocation proof: its own executable, because it replaces the global operator new and
# delete and wraps the C allocator. The wrap is a link option of this executable only, never of
# the core library (whose objects are linked in here, so their allocator calls are wrapped too).
add_executable(core_alloc_tests
  test_no_alloc.cpp
  test_compact_no_alloc.cpp
  alloc_counter.cpp)
target_sources(core_alloc_tests PRIVATE ${_robot_table})
target_include_directories(core_alloc_tests PRIVATE ${PROJECT_SOURCE_DIR}/hal/pioneer/include)
target_link_libraries(core_alloc_tests PRIVATE fastnav_test_main fastnav::core Catch2::Catch2 fastnav_warnings)
target_link_options(core_alloc_tests PRIVATE
  "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free,--wrap=aligned_alloc,--wrap=posix_memalign")
catch_discover_tests(core_alloc_tests TEST_PREFIX "core: ")

# The core's compile flags. At configure time: fastnav_core must carry -fno-exceptions and
# -fno-rtti. At test time: with exactly those options, a throw, a typeid and a dynamic_cast
# fail to compile (WILL_FAIL), while a control file using the core's headers compiles.
get_target_property(_core_options fastnav_core COMPILE_OPTIONS)
foreach(_flag IN ITEMS -fno-exceptions -fno-rtti)
  if(NOT "${_core_options}" MATCHES "(^|;|:)${_flag}($|;|>)")
    message(FATAL_ERROR "fastnav_core must be compiled with ${_flag} (its COMPILE_OPTIONS are: ${_core_options})")
  endif()
endforeach()
set(_core_compile
  ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
  "$<TARGET_PROPERTY:fastnav_core,COMPILE_OPTIONS>"
  "-I$<JOIN:$<TARGET_PROPERTY:fastnav_core,INCLUDE_DIRECTORIES>,$<SEMICOLON>-I>")
foreach(_check IN ITEMS throw typeid dynamic_cast)
  add_test(NAME "core: compile flags: ${_check} does not compile with the core's flags"
    COMMAND ${_core_compile} ${CMAKE_CURRENT_SOURCE_DIR}/compile_checks/uses_${_check}.cpp
    COMMAND_EXPAND_LISTS)
  set_tests_properties("core: compile flags: ${_check} does not compile with the core's flags" PROPERTIES WILL_FAIL TRUE)
endforeach()
add_test(NAME "core: compile flags: the core's headers compile with the core's flags (control)"
  COMMAND ${_core_compile} ${CMAKE_CURRENT_SOURCE_DIR}/compile_checks/clean.cpp
  COMMAND_EXPAND_LISTS)
