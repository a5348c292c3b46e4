# 64-bit Arm Linux (the onboard computer: Raspberry Pi 4/5, Jetson, any ARMv8-A board running
# Debian arm64), with Debian's cross compiler g++-aarch64-linux-gnu.
#   cmake -S . -B build-aarch64 -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/aarch64-linux-gnu.cmake
# The triple, its compilers, its sysroot search rules and how to run its programs here; CPU
# flags live in cmake/cpu/ (-DFASTNAV_CPU=...), not in this file.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(FASTNAV_TRIPLE aarch64-linux-gnu)
set(CMAKE_C_COMPILER ${FASTNAV_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${FASTNAV_TRIPLE}-g++)

# The target's libraries and headers come from Debian's cross sysroot only; programs from the
# host. Package configs may come from the host too: the only ones a cross build asks for are
# architecture-independent header-only packages (Eigen, Catch2, CLI11, nlohmann-json). Debian's
# cross compilers search /usr/include last, after the sysroot's own headers, so those headers
# are found while the host's C library headers stay shadowed by the target's.
set(CMAKE_FIND_ROOT_PATH /usr/${FASTNAV_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# Target programs (tests, test discovery) run here under qemu-user, with the sysroot's loader.
find_program(FASTNAV_QEMU_AARCH64 qemu-aarch64)
if(FASTNAV_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${FASTNAV_QEMU_AARCH64} -L /usr/${FASTNAV_TRIPLE})
endif()
