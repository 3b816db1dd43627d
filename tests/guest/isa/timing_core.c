/* Pipeline timing micro-benchmarks on cluster core 0 (code in L2, data in L1), the cluster
 * DMA's timing and the start of the performance counters. Each body sits between region
 * markers written in assembly, so its cycle count is exact; the host test compares with the
 * RI5CY timing table (tests/emu/emu_timing_test.cc). The bench runs twice: the first pass
 * brings the code into the instruction cache and writes its markers to an L1 scratch word
 * instead of the debug device, so the regions hold the second, warm, pass only. */
#include "cl.h"
#include "tst.h"

static volatile uint32_t l1buf[16] __attribute__((section(".l1"), aligned(64)));
static volatile uint32_t l1scratch[4] __attribute__((section(".l1"), aligned(16)));
static volatile uint32_t l2buf[16] __attribute__((aligned(64)));
static uint8_t l1dma[16384] __attribute__((section(".l1"), aligned(64)));
static uint8_t l2dma[16384] __attribute__((aligned(64)));
static volatile uint32_t perf_out[2];

/* BEGIN/END: region id in t6, marker base in t5 (from a2: the debug device on the measured
 * pass); bodies leave a2, t5 and t6 alone. */
#define BEGIN(id, name)                                      \
  "mv t5, a2\n la t6, " name "\n sw t6, 8(t5)\n li t6, " #id \
  "\n"                                                       \
  ".balign 4\n sw t6, 0(t5)\n"
#define END "sw t6, 4(t5)\n"

// clang-format off
#define NAMES(X) \
  X(n_ld_indep, "ld_indep") \
  X(n_ld_dep, "ld_dep") \
  X(n_br_taken, "br_taken") \
  X(n_br_not, "br_not_taken") \
  X(n_jal, "jal") \
  X(n_hwloop, "hwloop") \
  X(n_mulh, "mulh") \
  X(n_div1, "div_1") \
  X(n_div16, "div_65536") \
  X(n_csr, "csr") \
  X(n_l2, "l2_load") \
  X(n_jalr_dep, "jalr_dep") \
  X(n_misal, "misaligned_l1") \
  X(n_mac, "mac_dot") \
  X(n_br_c0, "br_to_c_0mod4") \
  X(n_br_c2, "br_to_c_2mod4") \
  X(n_br_w0, "br_to_32_0mod4") \
  X(n_br_w2, "br_to_32_2mod4") \
  X(n_jal_c2, "jal_to_c_2mod4") \
  X(n_jal_w2, "jal_to_32_2mod4") \
  X(n_jalr_w2, "jalr_to_32_2mod4") \
  X(n_dma256, "dma_256") \
  X(n_dma16k, "dma_16k")
// clang-format on
#define DEF(sym, str) const char sym[] = str;
NAMES(DEF)

/* One 1D L2->L1 transfer on the core's DMA channel (a4), waited for by polling STATUS:
 * a5 command word, a6 L1 address, a7 L2 address. */
#define DMA_BODY                                                           \
  "lw t0, 0(a4)\n sw a5, 0(a4)\n sw a6, 0(a4)\n sw a7, 0(a4)\n li t1, 1\n" \
  "sll t1, t1, t0\n 2: lw t2, 4(a4)\n and t2, t2, t1\n bnez t2, 2b\n sw t1, 4(a4)\n"

static void bench(uint32_t markers) {
  __asm__ volatile(
      ".option push\n .balign 4\n .option norvc\n"
      "mv a2, %2\n mv a0, %0\n mv a1, %1\n li t1, 7\n li t2, 1\n"
      BEGIN(1, "n_ld_indep") ".rept 32\n lw t0, 0(a0)\n lw t3, 4(a0)\n .endr\n" END
      BEGIN(2, "n_ld_dep") ".rept 32\n lw t0, 0(a0)\n addi t0, t0, 1\n .endr\n" END
      BEGIN(3, "n_br_taken") ".rept 32\n beq x0, x0, 1f\n 1:\n .endr\n" END
      BEGIN(4, "n_br_not") ".rept 32\n bne x0, x0, 1f\n 1:\n .endr\n" END
      ".option rvc\n"
      /* the branch rule: 16 taken branches (8 jumps) each to a compressed or a 32-bit
       * target at 0 or 2 mod 4; every repetition keeps the 4-byte alignment */
      BEGIN(5, "n_br_c0") ".rept 16\n beq x0, x0, 1f\n 1: c.nop\n c.nop\n .endr\n" END
      BEGIN(16, "n_br_c2") ".rept 16\n beq x0, x0, 1f\n c.nop\n 1: c.nop\n .endr\n" END
      BEGIN(17, "n_br_w0") ".rept 16\n beq x0, x0, 1f\n 1: .insn i 0x13, 0, x0, x0, 0\n .endr\n" END
      BEGIN(18, "n_br_w2") ".rept 16\n beq x0, x0, 1f\n c.nop\n 1: .insn i 0x13, 0, x0, x0, 0\n c.nop\n .endr\n" END
      BEGIN(19, "n_jal_c2") ".rept 16\n .insn j 0x6f, x0, 1f\n c.nop\n 1: c.nop\n .endr\n" END
      BEGIN(20, "n_jal_w2") ".rept 16\n .insn j 0x6f, x0, 1f\n c.nop\n 1: .insn i 0x13, 0, x0, x0, 0\n c.nop\n .endr\n" END
      BEGIN(21, "n_jalr_w2") ".rept 8\n auipc t0, 0\n .insn i 0x13, 0, x0, x0, 0\n jalr x0, 18(t0)\n"
      "c.nop\n c.nop\n c.nop\n .insn i 0x13, 0, x0, x0, 0\n c.nop\n .endr\n" END
      ".option norvc\n"
      BEGIN(6, "n_jal") ".rept 16\n jal x0, 1f\n 1:\n .endr\n" END
      BEGIN(7, "n_hwloop") ".insn i 0x7b, 5, x0, x4, 100\n addi t0, t0, 1\n addi t0, t0, 1\n" END
      BEGIN(8, "n_mulh") ".rept 16\n mulh t0, t1, t2\n .endr\n" END
      BEGIN(9, "n_div1") ".rept 8\n divu t0, t1, t2\n .endr\n"
      "li t2, 0x10000\n" END
      BEGIN(10, "n_div16") ".rept 8\n divu t0, t1, t2\n .endr\n" END
      BEGIN(11, "n_csr") ".rept 8\n csrr t0, mscratch\n .endr\n" END
      BEGIN(12, "n_l2") ".rept 8\n lw t0, 0(a1)\n .endr\n" END
      BEGIN(13, "n_jalr_dep") ".rept 8\n auipc t0, 0\n jalr x0, 12(t0)\n nop\n .endr\n" END
      BEGIN(14, "n_misal") ".rept 8\n lw t0, 1(a0)\n .endr\n" END
      BEGIN(15, "n_mac") ".rept 16\n .insn r 0x57, 0, 0x5C, t0, t1, t2\n"
      ".insn r 0x33, 0, 0x21, t3, t1, t2\n .endr\n" END
      ".option pop\n"
      :
      : "r"(l1buf), "r"(l2buf), "r"(markers)
      : "a0", "a1", "a2", "t0", "t1", "t2", "t3", "t5", "t6", "memory");
}

/* mchan v6 command words: length, L2 -> L1, incrementing. */
#define V6_IN_INC ((1u << 16) | (1u << 17))

static void dmas(uint32_t markers) {
  __asm__ volatile(
      ".option push\n .balign 4\n .option norvc\n"
      "mv a2, %0\n li a4, 0x10204400\n mv a6, %1\n mv a7, %2\n li a5, %3\n" BEGIN(22, "n_dma256")
          DMA_BODY END "li a5, %4\n" BEGIN(23, "n_dma16k") DMA_BODY END ".option pop\n"
      :
      : "r"(markers), "r"(l1dma), "r"(l2dma), "i"(256u | V6_IN_INC), "i"(16384u | V6_IN_INC)
      : "a2", "a4", "a5", "a6", "a7", "t0", "t1", "t2", "t5", "t6", "memory");
}

/* The counters count from the instruction after the write that enables them: 8 addi, then
 * the first read sees 8 cycles; the second read also sees that read (9 instructions). */
static void counters(void) {
  uint32_t cyc, ins;
  __asm__ volatile(
      ".option push\n .option norvc\n"
      "li t0, 3\n csrw 0x7A0, t0\n csrw 0x79F, x0\n csrwi 0x7A1, 1\n"
      ".rept 8\n addi x0, x0, 0\n .endr\n csrr %0, 0x780\n csrr %1, 0x781\n csrwi 0x7A1, 0\n"
      ".option pop\n"
      : "=&r"(cyc), "=&r"(ins)
      :
      : "t0");
  perf_out[0] = cyc, perf_out[1] = ins;
}

void cluster_main(uint32_t core) {
  if (core == 0) {
    for (uint32_t pass = 0; pass < 2; pass++) {
      const uint32_t markers = pass ? 0x1A1F0000u : (uint32_t)(uintptr_t)l1scratch;
      bench(markers);
      dmas(markers);
      counters();
    }
  }
  cl_finish(core);
}

int main(void) {
  cl_run(1);
  tst_puts("counters: cycles ");
  tst_dec(perf_out[0]);
  tst_puts(" instructions ");
  tst_dec(perf_out[1]);
  tst_puts("\ntiming_core done\n");
  return 0;
}
