/* Start-up of the plain RV32IM benchmark: no CSRs, no devices, so that the same static
 * binary runs under qemu-riscv32 (which sets sp) and gap8-emu (sp = end of L2). */
  .section .text.start, "ax"
  .globl _start
_start:
  call main
  li a7, 93
  ecall
1:
  j 1b
