/*
 * The console part of rt.h for plain RV32IM programs, on Linux system calls (write = 64,
 * exit = 93) that both qemu-riscv32 and gap8-emu serve. Output is buffered per line.
 */

#include "rt/rt.h"

static char line[128];
static uint32_t line_len;

static long sys3(long n, long a0, long a1, long a2) {
  register long r_a0 __asm__("a0") = a0;
  register long r_a1 __asm__("a1") = a1;
  register long r_a2 __asm__("a2") = a2;
  register long r_a7 __asm__("a7") = n;
  __asm__ volatile("ecall" : "+r"(r_a0) : "r"(r_a1), "r"(r_a2), "r"(r_a7) : "memory");
  return r_a0;
}

static void flush(void) {
  uint32_t off = 0;
  while (off < line_len) {
    long n = sys3(64, 1, (long)(uintptr_t)(line + off), (long)(line_len - off));
    if (n <= 0) break;
    off += (uint32_t)n;
  }
  line_len = 0;
}

void rt_putc(char c) {
  line[line_len++] = c;
  if (c == '\n' || line_len == sizeof line) flush();
}

void rt_exit(int status) {
  flush();
  for (;;) sys3(93, status, 0, 0);
}
