# The fastnav tool end to end, on real files.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(movingai ${FASTNAV_SHARED_DIR}/movingai)
set(check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py $<TARGET_FILE:fastnav>)

# Conformance: every query of every shared Moving AI map at its published optimum.
file(GLOB shared_maps ${movingai}/*.map)
if(NOT shared_maps)
  message(WARNING "no Moving AI maps in ${movingai}: the conformance tests are not registered")
endif()
foreach(map ${shared_maps})
  get_filename_component(name ${map} NAME_WE)
  add_test(NAME "scen: ${name} octile optimal" COMMAND fastnav scen ${map} ${map}.scen)
endforeach()

if(EXISTS ${movingai}/arena.map)
  set(arena ${movingai}/arena.map)
  add_test(NAME "cli: scen --json keys and counts" COMMAND ${check} scen-json ${arena})
  add_test(NAME "cli: scen heuristics and weights keep their guarantees" COMMAND ${check} scen-sweep ${arena})
  add_test(NAME "cli: bench --json keys, peers agree" COMMAND ${check} bench-json ${arena})
endif()
add_test(NAME "cli: malformed and missing inputs exit 2 with a message"
         COMMAND ${check} bad-input ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME "cli: usage errors exit 2" COMMAND ${check} usage)
add_test(NAME "cli: occupancy-eval reaches its targets on both worlds" COMMAND ${check} occupancy-eval)

# fastnav sim: the main job on the in-process simulator.
set(check_sim ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_sim.py $<TARGET_FILE:fastnav>)
add_test(NAME "sim: the paper's Table 3, both modes, both obstacle sets arrive" COMMAND ${check_sim} table)
add_test(NAME "sim: a seed range: JSON per run and a summary, deterministic" COMMAND ${check_sim} seeds)
add_test(NAME "sim: one run, profile overrides by --set and --config" COMMAND ${check_sim} single)
add_test(NAME "sim: bad scenarios, seeds, parameters and files exit 2" COMMAND ${check_sim} bad-input)
