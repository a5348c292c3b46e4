# The Pioneer client without a thread, a heap or an OS: PioneerSession (the protocol state
# machine) and TickedPioneerBase (the robot base a main loop ticks). Under the core's rules;
# tests/core_rules checks this folder's sources.
fastnav_add_module(pioneer_threadless STATIC_RULES
  SOURCES
    src/session.cpp
    src/ticked_base.cpp
  PRIVATE_INCLUDES src
  DEPENDS fastnav::pioneer_protocol fastnav::hal)

# Scripted streams for the handshake's and the link's edges, in simulated time; the heap-use
# counter watches a whole session.
fastnav_add_tests(pioneer_threadless_tests PREFIX "pioneer: " COUNT_ALLOCATIONS
  SOURCES
    tests/test_ticked_base.cpp
    tests/test_fixed_text.cpp
  INCLUDES tests src
  DEPENDS fastnav::pioneer_threadless fastnav::host_sim)
