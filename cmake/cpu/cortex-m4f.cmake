# Cortex-M4 with its single-precision FPU (STM32F4, nRF52, the MPS2-AN386 that QEMU emulates),
# hard-float ABI: what -DFASTNAV_CPU=cortex-m4f selects, with toolchains/arm-none-eabi.cmake.
# Compiles and links with these flags, so the linker takes newlib's and libgcc's
# thumb/v7e-m+fp/hard multilib.
set(FASTNAV_CPU_FLAGS -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
add_compile_options(${FASTNAV_CPU_FLAGS})
add_link_options(${FASTNAV_CPU_FLAGS})
