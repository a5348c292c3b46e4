# The HAL: interfaces (header-only, include/fastnav/hal) and one folder per backend.
# Backends are separate libraries; a composition root in targets/ links the ones it uses.
add_library(fastnav_hal INTERFACE)
add_library(fastnav::hal ALIAS fastnav_hal)
target_include_directories(fastnav_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fastnav_hal INTERFACE fastnav::core)

add_subdirectory(pioneer)  # the Pioneer protocol (codec, SIP) and the client backend
add_subdirectory(posix)    # serial (termios), TCP, pty, monotonic clock
add_subdirectory(bridge)   # the host bridge: ISO-TP over CAN, the relay, telemetry
