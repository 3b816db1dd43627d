/*
 * GAP8 start-up: the vector table and the single entry point of every core.
 *
 * The FC starts at _start (the ELF entry). Cluster cores start at {boot[31:8], 0x80},
 * i.e. also at _start, because the FC writes the table's address as their boot address.
 * mhartid tells them apart: the cluster has id 0, the FC 32 (31 on pulp-open).
 */
#include "gap8_map.h"
#define RT_EXIT_REG RT_MAP_SOC_CTRL_EXIT
/* gap8-emu's debug device: the writing core's stack limit (lowest valid sp), for its stack
   overflow guard. Emulator-only, like the region markers. */
#define RT_DEBUG_STACK_LIMIT RT_MAP_DEBUG_STACK_LIMIT

  .section .vectors, "ax"
  .option push
  .option norvc
  .global __rt_vectors
__rt_vectors:
  /* 32 interrupt slots; nothing enables interrupts, so reaching one is a runtime bug. */
  .rept 32
  j __rt_unexpected_trap
  .endr
  .global _start
_start:                  /* +0x80: reset */
  j __rt_start
  j __rt_unexpected_trap /* +0x84: illegal instruction */
  j __rt_unexpected_trap /* +0x88: ecall (the emulator serves Linux system calls itself) */
  .option pop

  .section .text.start, "ax"
__rt_start:
  .option push
  .option norelax
  la gp, __global_pointer$
  .option pop
  la tp, __tls_base
  csrr t0, mhartid
  srli t1, t0, 5
  andi t1, t1, 0x3f
  bnez t1, .Lfc

  /* Cluster core: sp = top of its own stack in L1 (core 0's is first and larger). */
  andi a0, t0, 0x1f
  la sp, __rt_cl_stacks_start
  la t2, __rt_cl_stack0_size
  add sp, sp, t2
  la t4, __rt_cl_stacks_start /* core 0's limit */
  la t2, __rt_cl_stack_size
  mul t3, a0, t2
  add sp, sp, t3
  beqz a0, 3f
  sub t4, sp, t2              /* core k's limit: its top minus 1 KB */
3:
  li t5, RT_DEBUG_STACK_LIMIT
  sw t4, 0(t5)
  call __rt_cluster_entry
  j .

.Lfc:
  la sp, __rt_fc_stack_end
  la t4, __rt_fc_stack_start
  li t5, RT_DEBUG_STACK_LIMIT
  sw t4, 0(t5)
  la t0, __bss_start
  la t1, __bss_end
1:
  bgeu t0, t1, 2f
  sw zero, 0(t0)
  addi t0, t0, 4
  j 1b
2:
  csrr a0, mhartid
  call __rt_fc_init
  li a0, 0
  li a1, 0
  call main
  call rt_exit
  j .

  .global __rt_unexpected_trap
__rt_unexpected_trap:
  li t0, RT_EXIT_REG
  li t1, 0x80000086 /* status 134, as an abort */
  sw t1, 0(t0)
  j .
