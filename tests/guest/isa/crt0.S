/* Start-up code of the ISA/timing test programs (independent of the runtime library).
 * One entry for every core: the FC (cluster id != 0) sets its stack, clears BSS, calls
 * main and exits with its result through the exit register; a cluster core takes a 1 KB
 * stack in L1 and calls cluster_main(core), then sleeps. Vector table of 32 slots, 256-byte
 * aligned, _start at +0x80 (GAP8's boot rule). */
  .section .vectors, "ax"
  .option push
  .option norvc
  .globl _vectors
_vectors:
  .rept 32
  j _start
  .endr
  .option pop

  .section .text.start, "ax"
  .globl _start
_start:
  csrr t0, mhartid
  srli t1, t0, 5
  bnez t1, 1f
  /* cluster core */
  andi a0, t0, 31
  la sp, __l1_stack_top
  slli t2, a0, 10
  sub sp, sp, t2
  call cluster_main
2:
  wfi
  j 2b
1:
  /* FC */
  la sp, __fc_stack_top
  la t0, __bss_start
  la t1, __bss_end
3:
  bgeu t0, t1, 4f
  sw zero, 0(t0)
  addi t0, t0, 4
  j 3b
4:
  call main
  li t0, 0x1A1040A0
  li t1, 0x80000000
  or a0, a0, t1
  sw a0, 0(t0)
5:
  j 5b

  .weak cluster_main
cluster_main:
  ret
