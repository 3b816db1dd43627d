/*
 * Layout of a plain RV32IM program (rt_plain): one image in L2 that runs both under
 * qemu-riscv32 (Linux user mode) and gap8-emu, so the two emulators can be compared.
 * Segments are page aligned for the Linux loader; the stack is in .bss.
 */
OUTPUT_ARCH(riscv)
ENTRY(_start)
EXTERN(_start)

SECTIONS
{
  . = 0x1C000000;
  .text : {
    *(.text.start)
    *(.text .text.*)
  }
  .rodata : ALIGN(8) {
    *(.rodata .rodata.*)
    *(.srodata .srodata.*)
  }
  . = ALIGN(4096);
  .data : ALIGN(8) {
    *(.data .data.*)
    . = ALIGN(8);
    PROVIDE(__global_pointer$ = . + 0x800);
    *(.sdata .sdata.*)
  }
  .tdata : ALIGN(8) {
    __tls_base = .;
    *(.tdata .tdata.*)
    LONG(0) /* keeps the section PROGBITS, so that .tbss takes address space here */
    *(.tbss .tbss.*)
  }
  .bss (NOLOAD) : ALIGN(16) {
    __bss_start = .;
    *(.sbss .sbss.*)
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(16);
    __bss_end = .;
  }
  ASSERT(. <= 0x1C080000, "plain program does not fit in L2")
  /DISCARD/ : { *(.eh_frame .eh_frame_hdr .comment .note.*) }
}
