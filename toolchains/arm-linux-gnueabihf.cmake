# 32-bit Arm Linux, hard float (ARMv7-A and up running Debian armhf: older Raspberry Pis,
# BeagleBone, i.MX6), with Debian's cross compiler g++-arm-linux-gnueabihf.
#   cmake -S . -B build-armhf -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/arm-linux-gnueabihf.cmake
# The triple, its compilers, its sysroot search rules and how to run its programs here; CPU
# flags live in cmake/cpu/ (-DFASTNAV_CPU=...): Debian's armhf default is ARMv7-A, Thumb-2,
# VFPv3-D16.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(FASTNAV_TRIPLE arm-linux-gnueabihf)
set(CMAKE_C_COMPILER ${FASTNAV_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${FASTNAV_TRIPLE}-g++)

# As in aarch64-linux-gnu.cmake: target libraries and headers from the sysroot only, programs
# from the host, package configs from either (header-only, architecture-independent ones).
set(CMAKE_FIND_ROOT_PATH /usr/${FASTNAV_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

find_program(FASTNAV_QEMU_ARM qemu-arm)
if(FASTNAV_QEMU_ARM)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${FASTNAV_QEMU_ARM} -L /usr/${FASTNAV_TRIPLE})
endif()
