/* Cluster timing: TCDM bank conflicts (two cores on one bank, on two banks, eight on one), cluster
 * DMA (256 B and 16 KB L2->L1, 16 KB L1->L2, 2D 8 KB in 64 B lines) and an 8-core hardware
 * barrier. Figures come out as regions; tests/emu/emu_timing_test.cc checks them against
 * GAP8.md. */
#include "cl.h"
#include "tst.h"

static volatile uint32_t l1buf[64] __attribute__((section(".l1"), aligned(64)));
static uint8_t l1big[16384] __attribute__((section(".l1"), aligned(64)));
static uint8_t l2big[32768] __attribute__((aligned(64)));

#define BEGIN(id, name)                                              \
  "li t5, 0x1A1F0000\n la t6, " name "\n sw t6, 8(t5)\n li t6, " #id \
  "\n"                                                               \
  "sw t6, 0(t5)\n"
#define END "sw t6, 4(t5)\n"

const char n_same[] = "bank_same";
const char n_diff[] = "bank_diff";
const char n_same8[] = "bank_same8";
const char n_d256[] = "dma_in_256";
const char n_d16k[] = "dma_in_16k";
const char n_o16k[] = "dma_out_16k";
const char n_d2d[] = "dma_in_2d_8k_64";
const char n_bar[] = "barrier_x100";

static void loads(volatile uint32_t* p) {
  __asm__ volatile(".rept 64\n lw t0, 0(%0)\n .endr\n" : : "r"(p) : "t0");
}

static void banks(uint32_t core) {
  cl_barrier();
  if (core < 2) {
    /* core 1 reads 16 words further: the same bank (bank = (addr >> 2) & 15) */
    volatile uint32_t* p = l1buf + 16 * core;
    __asm__ volatile(BEGIN(1, "n_same") : : : "t5", "t6");
    loads(p);
    __asm__ volatile(END : : : "t5", "t6");
  }
  cl_barrier();
  if (core < 2) {
    volatile uint32_t* p = l1buf + core; /* neighbouring banks */
    __asm__ volatile(BEGIN(2, "n_diff") : : : "t5", "t6");
    loads(p);
    __asm__ volatile(END : : : "t5", "t6");
  }
  cl_barrier();
  {
    /* all 8 cores on bank 0 (words 0, 16, 32, 48): every load waits for the others */
    volatile uint32_t* p = l1buf + 16 * (core & 3);
    __asm__ volatile(BEGIN(8, "n_same8") : : : "t5", "t6");
    loads(p);
    __asm__ volatile(END : : : "t5", "t6");
  }
  cl_barrier();
}

/* 1D/2D transfer on the per-core channel, waited for by polling STATUS (mchan v6). */
static void dma(uint32_t cmd, void* l1, void* ext, int two_d, uint32_t w2d) {
  uint32_t id = REG(DMA_CMD);
  REG(DMA_CMD) = cmd;
  REG(DMA_CMD) = (uint32_t)(uintptr_t)l1;
  REG(DMA_CMD) = (uint32_t)(uintptr_t)ext;
  if (two_d) REG(DMA_CMD) = w2d;
  while (REG(DMA_STATUS) & (1u << id)) {
  }
  REG(DMA_STATUS) = 1u << id;
}

#define V6_IN (1u << 16)
#define V6_INC (1u << 17)
#define V6_2D (1u << 18)

static void dmas(void) {
  __asm__ volatile(BEGIN(3, "n_d256") : : : "t5", "t6");
  dma(256 | V6_IN | V6_INC, l1big, l2big, 0, 0);
  __asm__ volatile(END : : : "t5", "t6");
  __asm__ volatile(BEGIN(4, "n_d16k") : : : "t5", "t6");
  dma(16384 | V6_IN | V6_INC, l1big, l2big, 0, 0);
  __asm__ volatile(END : : : "t5", "t6");
  __asm__ volatile(BEGIN(5, "n_o16k") : : : "t5", "t6");
  dma(16384 | V6_INC, l1big, l2big, 0, 0);
  __asm__ volatile(END : : : "t5", "t6");
  __asm__ volatile(BEGIN(6, "n_d2d") : : : "t5", "t6");
  dma(8192 | V6_IN | V6_INC | V6_2D, l1big, l2big, 1, (128u << 16) | 64u);
  __asm__ volatile(END : : : "t5", "t6");
}

static void barriers(void) {
  __asm__ volatile(BEGIN(7, "n_bar") : : : "t5", "t6");
  for (int i = 0; i < 100; i++) cl_barrier();
  __asm__ volatile(END : : : "t5", "t6");
}

void cluster_main(uint32_t core) {
  cl_barrier_setup(core, 0xff);
  banks(core);
  if (core == 0) {
    for (int i = 0; i < 32768; i++) l2big[i] = (uint8_t)(i * 7);
    dmas();
  }
  cl_barrier();
  barriers();
  cl_finish(core);
}

int main(void) {
  cl_run(0xff);
  /* the last DMA (2D) brought 64-byte lines taken every 128 bytes */
  int bad = 0;
  for (int i = 0; i < 8192; i++) bad |= l1big[i] != (uint8_t)(((i / 64) * 128 + i % 64) * 7);
  tst_puts(bad ? "dma data wrong\n" : "dma data ok\n");
  return bad;
}
