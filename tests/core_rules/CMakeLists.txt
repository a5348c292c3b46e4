# The core's rules, checked on its source text: no heap and no exception or RTTI constructs
# (check_core_rules.py), with fixtures proving that the checker catches what it should and
# lets look-alikes in comments, strings and names pass.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_checker ${CMAKE_CURRENT_SOURCE_DIR}/check_core_rules.py)
set(_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

add_test(NAME "core_rules: core is heap and exception free"
  COMMAND ${Python3_EXECUTABLE} ${_checker} ${PROJECT_SOURCE_DIR}/core)

# The controller is flashed too: its folder (not its host-side tests) under the same rules.
add_test(NAME "core_rules: the controller (app/navigator) is heap and exception free"
  COMMAND ${Python3_EXECUTABLE} ${_checker} --exclude ${PROJECT_SOURCE_DIR}/app/navigator/tests
          ${PROJECT_SOURCE_DIR}/app/navigator)
# The other code that is flashed keeps the same rules.
add_test(NAME "core_rules: the host link's codec (hal/host_link) is heap and exception free"
  COMMAND ${Python3_EXECUTABLE} ${_checker} ${PROJECT_SOURCE_DIR}/hal/host_link/include ${PROJECT_SOURCE_DIR}/hal/host_link/src)
add_test(NAME "core_rules: the firmware's parts (app/firmware) are heap and exception free"
  COMMAND ${Python3_EXECUTABLE} ${_checker} ${PROJECT_SOURCE_DIR}/app/firmware/include ${PROJECT_SOURCE_DIR}/app/firmware/src)

add_test(NAME "core_rules: checker catches a planted violation"
  COMMAND ${Python3_EXECUTABLE} ${_checker} ${_fixtures}/bad)
set_tests_properties("core_rules: checker catches a planted violation" PROPERTIES WILL_FAIL TRUE)

# Every planted construct, by file and line (the checker reports files and lines in order).
add_test(NAME "core_rules: checker reports every planted violation by file and line"
  COMMAND ${Python3_EXECUTABLE} ${_checker} ${_fixtures}/bad)
set_tests_properties("core_rules: checker reports every planted violation by file and line" PROPERTIES
  PASS_REGULAR_EXPRESSION
  "after_literals.cpp:3: new .*:4: throw .*:5: delete .*:6: malloc\\(\\) .*:7: typeid .*:8: try .*:8: catch .*planted_violation.cpp:3: #include <vector> .*:7: std::vector .*:8: throw .*10 forbidden construct")

add_test(NAME "core_rules: checker passes look-alikes in comments, strings and names"
  COMMAND ${Python3_EXECUTABLE} ${_checker} ${_fixtures}/good)

# The Pioneer client without a thread (issue 13): the firmware links it, so it obeys the core's
# rules too (its tests, beside it, are host code).
add_test(NAME "core_rules: the threadless Pioneer client is heap and exception free"
  COMMAND ${Python3_EXECUTABLE} ${_checker} --exclude ${PROJECT_SOURCE_DIR}/hal/pioneer/threadless/tests
          ${PROJECT_SOURCE_DIR}/hal/pioneer/threadless)
