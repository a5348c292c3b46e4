# Bare-metal Arm (Cortex-M), with Debian's gcc-arm-none-eabi and newlib's headers and libm.
#   cmake -S . -B build-cortex-m -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/arm-none-eabi.cmake \
#         -DFASTNAV_CPU=cortex-m4f -DFASTNAV_BUILD_HOST=OFF -DFASTNAV_BUILD_TESTS=OFF \
#         -DFASTNAV_BUILD_CORTEX_M=ON
# The triple, its compilers and its search rules only; the CPU (and so the float ABI and the
# multilib the libraries come from) is cmake/cpu/<cpu>.cmake.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(FASTNAV_TRIPLE arm-none-eabi)
set(CMAKE_C_COMPILER ${FASTNAV_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${FASTNAV_TRIPLE}-g++)
set(CMAKE_ASM_COMPILER ${FASTNAV_TRIPLE}-gcc)

# No operating system to link a test program against: the compiler checks build a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# newlib's headers and libraries live under /usr/lib/arm-none-eabi; nothing from the host.
set(CMAKE_FIND_ROOT_PATH /usr/lib/${FASTNAV_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)  # Eigen's config: header-only, architecture-independent
