/*
 * Memory layout of a GAP8 program (FC + cluster), used by gap8_add_executable().
 *
 * L2 (512 KB at 0x1C000000): vector table (+0x80 = _start), code, read-only data, data,
 * TLS, BSS, the FC stack, then the L2 heap (rt_l2_alloc) up to the end of L2.
 * L1 (64 KB at 0x10000000): the cluster cores' stacks (core 0 first and larger, its
 * overflow runs off the bottom of L1), the runtime's L1 variables, then the L1 heap
 * (rt_l1_alloc, RT_L1_HEAP_SIZE = 56256 bytes) up to the end of L1.
 * Stack sizes are defined here only; crt0.S and the emulator's stack guard read the
 * symbols.
 */
OUTPUT_ARCH(riscv)
ENTRY(_start)
EXTERN(_start)

MEMORY
{
  L2 (rwx) : ORIGIN = 0x1C000000, LENGTH = 512K
  L1 (rw)  : ORIGIN = 0x10000000, LENGTH = 64K
}

__rt_fc_stack_size = 8192;
__rt_cl_stack0_size = 2048;
__rt_cl_stack_size = 1024;

SECTIONS
{
  .vectors ORIGIN(L2) : { KEEP(*(.vectors)) } > L2

  /* The cluster's code is fetched through its 4 KB instruction cache (64 sets of 16-byte
     lines), so where it lies decides which lines evict each other. The code every program
     runs on the cluster comes first, at addresses that do not depend on the program's own
     code: the basic kernels, the runtime's cluster side (fork, barrier, DMA, L1 allocator,
     cycle counter), memset and memcpy (generated code copies tables to L1 with it: where
     its loop lies decides whether each taken branch pays the misaligned-target cycle);
     then generated code's node functions (node<id>_<name>, one section each with
     -ffunction-sections) in name order. Two
     programs of one network (the runtime-API and the PMSIS build, whose FC code and API
     wrappers differ) then run the same kernels at the same addresses. */
  .text : {
    *(.text.start)
    *libbk_gap8.a:*(.text .text.*)
    __rt_text_cluster = .;
    *librt_gap8.a:cluster.c.obj(.text .text.*)
    *librt_gap8.a:dma.c.obj(.text .text.*)
    *librt_gap8.a:alloc.c.obj(.text .text.*)
    *librt_gap8.a:console.c.obj(.text.rt_cycles)
    __rt_text_cluster_end = .;
    *libc.a:memset*(.text .text.*)
    *libc.a:memcpy*(.text .text.*)
    *(SORT_BY_NAME(.text.node*))
    *(.text .text.* .gnu.linkonce.t.*)
  } > L2
  /* crt0 enters __rt_cluster_entry (cluster.c): the runtime's patterns above match. */
  ASSERT(__rt_text_cluster_end > __rt_text_cluster, "GAP8: runtime cluster code not placed first")

  .rodata : ALIGN(8) {
    *(.rodata .rodata.* .gnu.linkonce.r.*)
    *(.srodata .srodata.*)
  } > L2

  .data : ALIGN(8) {
    *(.data .data.* .gnu.linkonce.d.*)
    . = ALIGN(8);
    PROVIDE(__global_pointer$ = . + 0x800);
    *(.sdata .sdata.*)
  } > L2

  /* One TLS block shared by all cores (only picolibc's errno lives there); .tbss is kept
     inside it as zeros so that tp can point at the block directly, without a copy. */
  .tdata : ALIGN(8) {
    __tls_base = .;
    *(.tdata .tdata.*)
    LONG(0) /* keeps the section PROGBITS, so that .tbss takes address space here */
    *(.tbss .tbss.*)
    __tls_end = .;
  } > L2

  .bss (NOLOAD) : ALIGN(8) {
    __bss_start = .;
    *(.sbss .sbss.*)
    *(.bss .bss.* .gnu.linkonce.b.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > L2

  .fc_stack (NOLOAD) : ALIGN(16) {
    __rt_fc_stack_start = .;
    . += __rt_fc_stack_size;
    __rt_fc_stack_end = .;
  } > L2

  __rt_l2_heap_start = ALIGN(__rt_fc_stack_end, 16);
  __rt_l2_heap_end = ORIGIN(L2) + LENGTH(L2);

  .l1_stacks ORIGIN(L1) (NOLOAD) : {
    __rt_cl_stacks_start = .;
    . += __rt_cl_stack0_size + 7 * __rt_cl_stack_size;
    __rt_cl_stacks_end = .;
  } > L1

  .l1.bss (NOLOAD) : ALIGN(8) {
    __rt_l1_bss_start = .;
    *(.l1.bss .l1.bss.*)
    . = ALIGN(8);
    __rt_l1_bss_end = .;
  } > L1

  /* A fixed reserve for the runtime's L1 variables keeps the heap size a constant
     (RT_L1_HEAP_SIZE in rt/rt.h). */
  __rt_l1_heap_start = __rt_cl_stacks_end + 64;
  __rt_l1_heap_end = ORIGIN(L1) + LENGTH(L1);
  ASSERT(__rt_l1_bss_end <= __rt_l1_heap_start, "GAP8: runtime L1 variables exceed their 64 bytes")
  ASSERT(__rt_l1_heap_end - __rt_l1_heap_start == 65536 - 2048 - 7 * 1024 - 64,
         "GAP8: L1 heap size differs from RT_L1_HEAP_SIZE in rt/rt.h")

  ASSERT(__rt_l2_heap_start < __rt_l2_heap_end, "GAP8: code and data do not fit in L2")

  /DISCARD/ : { *(.eh_frame .eh_frame_hdr .comment .note.*) }
}
