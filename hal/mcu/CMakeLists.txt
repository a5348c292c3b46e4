# hal/mcu: the microcontroller's backends, no heap, no exceptions, no OS.
#   cortex_m/  what every Armv7-M core has: the SysTick clock, interrupt masking, fault records
#   cmsdk/     Arm's CMSDK APB peripherals (as on QEMU's mps2-an386): UART byte stream, watchdog,
#              a periodic timer (the wake-up tick of sleeping waits)
# The byte ring is pure code, built and tested everywhere; the drivers only in a Cortex-M build.
# Addresses, IRQ numbers and clocks are the board's: targets/cortex_m/board.
fastnav_add_module(mcu_ring)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND FASTNAV_CPU MATCHES "^cortex-m")
  fastnav_add_module(mcu STATIC_RULES
    SOURCES
      src/cortex_m/fault.cpp
      src/cortex_m/systick_clock.cpp
      src/cmsdk/timer.cpp
      src/cmsdk/uart_port.cpp
      src/cmsdk/watchdog.cpp
    DEPENDS fastnav::hal fastnav::mcu_ring)
  target_compile_options(fastnav_mcu PRIVATE -fno-threadsafe-statics -ffunction-sections -fdata-sections)
endif()

fastnav_add_tests(mcu_tests PREFIX "mcu: "
  SOURCES tests/test_byte_ring.cpp
  DEPENDS fastnav::mcu_ring)
