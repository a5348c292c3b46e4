# DESIGN.md's include rule, checked on the source text of every non-test source
# (check_layering.py: which folder may include which), with fixtures proving that the checker
# catches each kind of planted violation and passes a clean tree.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_checker ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py)
set(_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

add_test(NAME "layering: every folder includes only what its layer may"
  COMMAND ${Python3_EXECUTABLE} ${_checker} ${PROJECT_SOURCE_DIR})

add_test(NAME "layering: checker catches a planted violation"
  COMMAND ${Python3_EXECUTABLE} ${_checker} ${_fixtures}/bad)
set_tests_properties("layering: checker catches a planted violation" PROPERTIES WILL_FAIL TRUE)

# Every planted violation, by file and line (the checker reports files in path order): the core
# including the HAL, the controller a host tool, the app the simulator, the codec the client,
# the bridge the client, the MCU backend the codec, one backend another, the model the HAL
# (through <...>), an include of no file, a folder no layer owns.
add_test(NAME "layering: checker reports every planted violation by file and line"
  COMMAND ${Python3_EXECUTABLE} ${_checker} ${_fixtures}/bad)
set_tests_properties("layering: checker reports every planted violation by file and line" PROPERTIES
  PASS_REGULAR_EXPRESSION
  "app/navigator/src/navigator.cpp:3: [^\n]*controller may include only.*app/scenarios/src/scenario.cpp:3: [^\n]*sim backend.*app/scenarios/src/scenario.cpp:4: [^\n]*names no file.*core/include/fastnav/core/grid.hpp:3: [^\n]*core may include only core.*hal/bridge/src/relay.cpp:3: [^\n]*pioneer client.*hal/mcu/src/uart.cpp:2: [^\n]*mcu backend may include only.*hal/pioneer/src/packet.cpp:2: [^\n]*pioneer codec may include only.*hal/posix/src/serial.cpp:2: [^\n]*posix backend may include only.*host_sim/model/src/world.cpp:2: [^\n]*sim model may include only.*tools/helper.cpp:1: no layer owns.*10 broken rule")

add_test(NAME "layering: checker passes includes in comments and strings, tests, targets and allowed layers"
  COMMAND ${Python3_EXECUTABLE} ${_checker} ${_fixtures}/good)
