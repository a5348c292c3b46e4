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

/* The last 64 bytes of the budget: hal/mcu's fault record, which a reset must leave alone for
 * the next boot to read (src/cortex_m/fault.cpp, kPersistentBytes). A symbol in no section,
 * so in no loadable segment: QEMU's loader zero-fills a segment's memory on every reset, and
 * the startup clears only .bss. */
fastnav_persistent_record = ORIGIN(RAM) + LENGTH(RAM);

STACK_SIZE = 4K;  /* targets/cortex_m/scenario/image_sizes.hpp: kImageStackBytes */

ENTRY(fastnav_reset)

SECTIONS
{
  .vectors :
  {
    KEEP(*(.vectors))
  } > FLASH

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_bottom = .;
    . += STACK_SIZE;
    __stack_top = .;
  } > RAM
}
