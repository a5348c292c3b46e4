/* The Cortex-M image on Arm's MPS2 board with the AN386 (Cortex-M4) FPGA image, as QEMU's
 * mps2-an386 machine emulates it: code in ZBT SSRAM1 from 0x00000000 (the reset vector table
 * first), data in ZBT SSRAM2/3 from 0x20000000.
 *
 * RAM is given as the budget, not as the board's 4 MiB: data + bss + stack must fit 64 KiB
 * (less the 64 bytes of the fault record below) or the link fails ("region `RAM' overflowed"), so the budget is checked on every build.
 * No heap: there is no heap section and no _sbrk, and the image links no C library, so a
 * call to malloc or operator new anywhere fails the link (targets/cortex_m/CMakeLists.txt
 * tests both). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 64K - 64
}

STACK_SIZE = 4K;  /* targets/cortex_m/scenario/image_sizes.hpp: kImageStackBytes */

INCLUDE mps2_an386_sections.ld
