# The HAL: interfaces (header-only, include/fastnav/hal) and one folder per backend.
# Backends are separate libraries; a composition root in targets/ links the ones it uses.
fastnav_add_module(hal DEPENDS fastnav::core)

add_subdirectory(mcu)      # the microcontroller's: SysTick clock, CMSDK UART and watchdog, faults
add_subdirectory(host_link)  # the host link to the firmware: framing with CRC, versioned messages
# The Pioneer protocol (codec, SIP), the threadless client, and (with an OS) the host client.
add_subdirectory(pioneer)
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")  # the backends that need an operating system
  add_subdirectory(posix)    # serial (termios), TCP, pty, monotonic clock
  add_subdirectory(bridge)   # the host bridge: ISO-TP over CAN, the relay, telemetry
endif()
