/* QEMU mps2-an500 (Cortex-M7): ZBT SSRAM1 at 0x0 holds the image as flash would; ZBT SSRAM2/3
 * at 0x20000000 is the data RAM. There is deliberately no heap region: nothing may allocate. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* RAM_BUDGET (data + bss + stack, bytes) comes from this bsp's CMakeLists.txt via --defsym; the
 * link fails above it. */
/* The stack: at least twice the deepest use measured (the flight image and the board benchmark
 * print STACK used_bytes; the flight tests fail when it passes half of this). */
STACK_SIZE = 16K;

ENTRY(Reset_Handler)

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > FLASH

  .text :
  {
    *(.text*)
    *(.glue_7) *(.glue_7t)
    KEEP(*(.init)) KEEP(*(.fini))
  } > FLASH

  .rodata : { *(.rodata*) } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx*) __exidx_end = .; } > FLASH

  .init_array :
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array*))
    __init_array_end = .;
  } > FLASH

  .data : ALIGN(8)
  {
    __data_start = .;
    *(.data*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8)
  {
    __bss_start = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  /* Neither copied nor cleared at reset: the reason of the last reset (board.cpp). */
  .noinit (NOLOAD) : ALIGN(8)
  {
    *(.noinit*)
    . = ALIGN(8);
  } > RAM

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_limit = .;
    . += STACK_SIZE;
    __stack_top = .;
  } > RAM

  __ram_used = __stack_top - ORIGIN(RAM);
  ASSERT(__ram_used <= RAM_BUDGET, "rovernav: flight RAM use exceeds the mps2-an500 RAM budget")

  /DISCARD/ : { *(.heap*) }
}
