/* 8-core cluster workload for the speed benchmark: each core repeatedly runs a 16-bit dot
 * product (pv.sdotsp.h in a hardware loop) over its slice of an L1 buffer, then meets the
 * others at the hardware barrier. */
#include "cl.h"
#include "tst.h"

#define WORDS 512
static uint32_t l1data[8][WORDS] __attribute__((section(".l1"), aligned(64)));
static volatile uint32_t results[8];

void cluster_main(uint32_t core) {
  cl_barrier_setup(core, 0xff);
  for (int i = 0; i < WORDS; i++) l1data[core][i] = (uint32_t)(i * 0x00010003u + core);
  cl_barrier();
  uint32_t acc = 0;
  for (int rep = 0; rep < 2000; rep++) {
    uint32_t* p = l1data[core];
    __asm__ volatile(
        ".option push\n .option norvc\n"
        ".insn i 0x7b, 4, x0, %2, 6\n"           /* lp.setup 0, count, end = pc + 12 */
        ".insn i 0x0b, 2, t0, %1, 4\n"           /* p.lw t0, 4(p!) */
        ".insn i 0x0b, 2, t1, %1, 4\n"           /* p.lw t1, 4(p!) */
        ".insn r 0x57, 0, 0x5C, %0, t0, t1\n"    /* pv.sdotsp.h acc, t0, t1 */
        ".option pop\n"
        : "+r"(acc), "+r"(p)
        : "r"(WORDS / 2)
        : "t0", "t1", "memory");
    cl_barrier();
  }
  results[core] = acc;
  cl_finish(core);
}

int main(void) {
  cl_run(0xff);
  uint32_t s = 0;
  for (int i = 0; i < 8; i++) s += results[i];
  tst_puts("cluster checksum ");
  tst_hex(s);
  tst_puts("\n");
  return 0;
}
