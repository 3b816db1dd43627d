/*
 * Start-up of a plain RV32IM program (no cluster, no devices): clears .bss, sets sp to a
 * stack in .bss, calls main and exits with its status through the Linux exit system call,
 * so that the same static ELF runs under qemu-riscv32 and gap8-emu.
 */
  .section .text.start, "ax"
  .global _start
_start:
  .option push
  .option norelax
  la gp, __global_pointer$
  .option pop
  la tp, __tls_base
  la t0, __bss_start
  la t1, __bss_end
1:
  bgeu t0, t1, 2f
  sw zero, 0(t0)
  addi t0, t0, 4
  j 1b
2:
  la sp, __plain_stack_end
  li a0, 0
  li a1, 0
  call main
  call rt_exit
  j .

  .bss
  .balign 16
__plain_stack:
  .space 16384
__plain_stack_end:
