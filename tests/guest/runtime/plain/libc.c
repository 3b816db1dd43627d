/* Plain RV32IM cross-check of the picolibc link (rv32im multilib): string and memory
 * functions, qsort, snprintf, strtol (which touches errno, i.e. TLS), printf and puts on
 * the runtime console. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rt/rt.h"

static int cmp(const void* a, const void* b) {
  int x = *(const int*)a, y = *(const int*)b;
  return (x > y) - (x < y);
}

int main(void) {
  char buf[96];
  int v[16];
  for (int i = 0; i < 16; i++) v[i] = (i * 7919) % 31 - 15;
  qsort(v, 16, sizeof v[0], cmp);
  int n = snprintf(buf, sizeof buf, "%d %d %d|%5s|%-4x|%08u", v[0], v[7], v[15], "ab", 255, 42u);
  rt_printf("snprintf %d: %s\n", n, buf);
  char copy[96];
  memset(copy, 'x', sizeof copy);
  memcpy(copy, buf, strlen(buf) + 1);
  memmove(copy + 2, copy, 10);
  rt_printf("strlen %u strcmp %d memmove %s\n", (unsigned)strlen(copy), strcmp(buf, copy) > 0,
            copy);
  errno = 0;
  long big = strtol("99999999999", 0, 10);
  rt_printf("strtol %ld erange %d\n", big, errno == ERANGE);
  long neg = strtol("-0x7fff", 0, 16);
  rt_printf("strtol hex %ld\n", neg);
  printf("printf through picolibc: %d %s %x\n", 42, "ok", 0xabcu);
  puts("puts too");
  return 0;
}
