/* Instruction-cache timing on the cluster (tests/emu/emu_timing_test.cc derives the expected
 * cycles): a cold and a warm pass over a hardware loop that fits the cache, a 5 KB loop that
 * thrashes it, 8 cores running the same code and 8 cores each running its own. Each region
 * holds a call of one body (measure()), whose lines are 16-byte aligned; the code around
 * the call is warm (a first call of an empty body brings it in). */
#include "cl.h"
#include "tst.h"

/* The bodies, 32-bit instructions only, each starting a line. */
__asm__(
    ".section .text.bodies, \"ax\"\n .option push\n .option norvc\n"
    /* 8 lines: li, lp.setup over 29 addi (10 times), ret */
    ".balign 16\n .globl body_fit\n body_fit:\n li a3, 10\n .insn i 0x7b, 4, x0, a3, 58\n"
    ".rept 29\n addi t0, t0, 1\n .endr\n ret\n"
    /* 320 lines (5 KB): li, twice over 1275 addi + the loop's addi, beqz and j (a branch
     * does not reach back 5 KB), ret */
    ".balign 16\n .globl body_5k\n body_5k:\n li a3, 2\n 1:\n .rept 1275\n addi t0, t0, 1\n"
    ".endr\n addi a3, a3, -1\n beqz a3, 2f\n j 1b\n 2: ret\n"
    /* 4 lines each: 15 addi, ret; body_same for all cores, body_own + 64 * core for one */
    ".balign 16\n .globl body_same\n body_same:\n .rept 15\n addi t0, t0, 1\n .endr\n ret\n"
    ".balign 16\n .globl body_own\n body_own:\n .rept 8\n .rept 15\n addi t0, t0, 1\n .endr\n"
    "ret\n .endr\n"
    ".balign 16\n .globl body_empty\n body_empty:\n ret\n"
    ".option pop\n .text\n");

extern void body_fit(void), body_5k(void), body_same(void), body_own(void), body_empty(void);

const char n_fit_cold[] = "fit_cold";
const char n_fit_warm[] = "fit_warm";
const char n_thrash[] = "thrash_5k";
const char n_same8[] = "same_code_8";
const char n_own8[] = "own_code_8";
const char n_warmup[] = "warmup";

/* One region around a call of fn. sync: all cores leave barrier 0 in the same cycle first
 * and then run only ALU instructions and device stores, so they stay in step. */
__attribute__((noinline)) static void measure(uint32_t id, const char* name, void (*fn)(void),
                                              uint32_t sync) {
  __asm__ volatile(
      ".option push\n .option norvc\n .balign 4\n"
      "li t5, 0x1A1F0000\n sw %1, 8(t5)\n mv t6, %0\n mv a0, %2\n li a5, 0x10204000\n"
      "beqz %3, 1f\n lw x0, 0x21C(a5)\n 1:\n"
      "sw t6, 0(t5)\n jalr ra, 0(a0)\n sw t6, 4(t5)\n"
      ".option pop\n"
      :
      : "r"(id), "r"(name), "r"(fn), "r"(sync)
      : "a0", "a3", "a5", "t0", "t5", "t6", "ra", "memory");
}

void cluster_main(uint32_t core) {
  cl_barrier_setup(core, 0xff);
  cl_barrier();
  measure(99, n_warmup, body_empty, 1);
  if (core == 0) {
    measure(1, n_fit_cold, body_fit, 0);
    measure(2, n_fit_warm, body_fit, 0);
  }
  cl_barrier(); /* the others wait: the debug device's name register is shared */
  measure(3, n_same8, body_same, 1);
  measure(4, n_own8, (void (*)(void))((uintptr_t)body_own + 64 * core), 1);
  if (core == 0) measure(5, n_thrash, body_5k, 0);
  cl_finish(core);
}

int main(void) {
  cl_run(0xff);
  tst_puts("timing_icache done\n");
  return 0;
}
