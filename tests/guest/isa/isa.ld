/* Layout of the ISA/timing test programs: code and data in L2, cluster stacks in L1. */
OUTPUT_ARCH(riscv)
ENTRY(_start)
MEMORY {
  L2 (rwx) : ORIGIN = 0x1C000000, LENGTH = 512K
  L1 (rw) : ORIGIN = 0x10000000, LENGTH = 64K
}
SECTIONS {
  .vectors 0x1C000000 : { KEEP(*(.vectors)) } > L2
  .text 0x1C000080 : { KEEP(*(.text.start)) *(.text .text.*) } > L2
  .rodata : { *(.rodata .rodata.* .srodata .srodata.*) } > L2
  .data : { *(.data .data.* .sdata .sdata.*) } > L2
  .bss (NOLOAD) : { __bss_start = .; *(.bss .bss.* .sbss .sbss.* COMMON) . = ALIGN(4); __bss_end = .; } > L2
  .l1 (NOLOAD) : { *(.l1 .l1.*) } > L1
  __l1_stack_top = ORIGIN(L1) + LENGTH(L1);
  __fc_stack_top = ORIGIN(L2) + LENGTH(L2);
  __global_pointer$ = 0;
}
