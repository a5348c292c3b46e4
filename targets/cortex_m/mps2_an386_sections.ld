/* The sections of every image on mps2-an386 (targets/cortex_m): each image's own script gives
 * MEMORY (its RAM budget) and STACK_SIZE, then INCLUDEs this file. */

/* The last 64 bytes of the budget: hal/mcu's fault record, which a reset must leave alone for
 * the next boot to read (src/cortex_m/fault.cpp, kPersistentBytes). A symbol in no section,
 * so in no loadable segment: QEMU's loader zero-fills a segment's memory on every reset, and
 * the startup clears only .bss. */
fastnav_persistent_record = ORIGIN(RAM) + LENGTH(RAM);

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
