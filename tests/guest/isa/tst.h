/* Minimal helpers for the guest test programs: console output through the Linux write
 * system call (gap8-emu and qemu-riscv32 both accept it), checks, region markers. */
#ifndef TST_H
#define TST_H
#include <stdint.h>

static inline long tst_write(const void* buf, unsigned long len) {
  register long a0 __asm__("a0") = 1;
  register const void* a1 __asm__("a1") = buf;
  register unsigned long a2 __asm__("a2") = len;
  register long a7 __asm__("a7") = 64;
  __asm__ volatile("ecall" : "+r"(a0) : "r"(a1), "r"(a2), "r"(a7) : "memory");
  return a0;
}
static inline void tst_puts(const char* s) {
  unsigned long n = 0;
  while (s[n]) n++;
  tst_write(s, n);
}
static inline void tst_hex(uint32_t v) {
  char b[11];
  b[0] = '0', b[1] = 'x';
  for (int i = 0; i < 8; i++) b[2 + i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 15];
  b[10] = 0;
  tst_puts(b);
}
static inline void tst_dec(uint32_t v) {
  char b[12];
  int i = 11;
  b[i] = 0;
  do { b[--i] = (char)('0' + v % 10); v /= 10; } while (v);
  tst_puts(b + i);
}

static int tst_fails, tst_count;
static inline void tst_check(const char* name, uint32_t got, uint32_t want) {
  tst_count++;
  if (got != want) {
    tst_fails++;
    tst_puts("FAIL ");
    tst_puts(name);
    tst_puts(" got ");
    tst_hex(got);
    tst_puts(" want ");
    tst_hex(want);
    tst_puts("\n");
  }
}
static inline int tst_done(void) {
  tst_puts(tst_fails ? "FAILED " : "PASSED ");
  tst_dec((uint32_t)(tst_count - tst_fails));
  tst_puts("/");
  tst_dec((uint32_t)tst_count);
  tst_puts("\n");
  return tst_fails;
}

/* Region markers (emulator debug device, docs/emulator.md). */
#define TST_DEBUG ((volatile uint32_t*)0x1A1F0000)
static inline void tst_region_begin(uint32_t id, const char* name) {
  TST_DEBUG[2] = (uint32_t)(uintptr_t)name;
  TST_DEBUG[0] = id;
}
static inline void tst_region_end(uint32_t id) { TST_DEBUG[1] = id; }

#endif
