/* Pipeline timing micro-benchmarks on cluster core 0 (code in L2, data in L1). Each body
 * sits between region markers written in assembly, so its cycle count is exact; the host
 * test compares with the RI5CY timing table (tests/emu/emu_timing_test.cc). */
#include "cl.h"
#include "tst.h"

static volatile uint32_t l1buf[16] __attribute__((section(".l1"), aligned(64)));
static volatile uint32_t l2buf[16] __attribute__((aligned(64)));

/* BEGIN/END: region id in t6, debug device base in t5; bodies leave t5/t6 alone. */
#define BEGIN(id, name)                                                    \
  "li t5, 0x1A1F0000\n la t6, " name "\n sw t6, 8(t5)\n li t6, " #id "\n" \
  ".balign 4\n sw t6, 0(t5)\n"
#define END "sw t6, 4(t5)\n"

#define NAMES(X)                                                         \
  X(n_ld_indep, "ld_indep") X(n_ld_dep, "ld_dep") X(n_br_taken, "br_taken") \
  X(n_br_not, "br_not_taken") X(n_br_unal, "br_taken_unaligned") X(n_jal, "jal") \
  X(n_hwloop, "hwloop") X(n_mulh, "mulh") X(n_div1, "div_1") X(n_div16, "div_65536") \
  X(n_csr, "csr") X(n_l2, "l2_load") X(n_jalr_dep, "jalr_dep") X(n_misal, "misaligned_l1") \
  X(n_mac, "mac_dot")
#define DEF(sym, str) const char sym[] = str;
NAMES(DEF)

static void bench(void) {
  __asm__ volatile(
      ".option push\n .balign 4\n .option norvc\n"
      "mv a0, %0\n mv a1, %1\n li t1, 7\n li t2, 1\n"
      BEGIN(1, "n_ld_indep") ".rept 32\n lw t0, 0(a0)\n lw t3, 4(a0)\n .endr\n" END
      BEGIN(2, "n_ld_dep") ".rept 32\n lw t0, 0(a0)\n addi t0, t0, 1\n .endr\n" END
      BEGIN(3, "n_br_taken") ".rept 32\n beq x0, x0, 1f\n 1:\n .endr\n" END
      BEGIN(4, "n_br_not") ".rept 32\n bne x0, x0, 1f\n 1:\n .endr\n" END
      ".option rvc\n"
      BEGIN(5, "n_br_unal") ".rept 16\n beq x0, x0, 1f\n c.nop\n 1: c.nop\n .endr\n" END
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
      : "r"(l1buf), "r"(l2buf)
      : "a0", "a1", "t0", "t1", "t2", "t3", "t5", "t6", "memory");
}

void cluster_main(uint32_t core) {
  if (core == 0) bench();
  cl_finish(core);
}

int main(void) {
  cl_run(1);
  tst_puts("timing_core done\n");
  return 0;
}
