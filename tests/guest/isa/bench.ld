/* Plain RV32IM program linked in L2 (runs under qemu-riscv32 and gap8-emu). */
OUTPUT_ARCH(riscv)
ENTRY(_start)
SECTIONS {
  . = 0x1C000000;
  .text : { KEEP(*(.text.start)) *(.text .text.*) }
  .rodata : { *(.rodata .rodata.* .srodata .srodata.*) }
  .data : { *(.data .data.* .sdata .sdata.*) }
  .bss : { *(.bss .bss.* .sbss .sbss.* COMMON) }
  __global_pointer$ = 0;
}
