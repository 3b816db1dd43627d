/*
 * picolibc's standard streams on the runtime console, so that printf/puts/putchar work in
 * guest code too (rt_printf is smaller and is what the project's code uses). Pulled in only
 * by programs that use stdio.
 */
#include <stdio.h>

#include "rt/rt.h"

static int console_put(char c, FILE* f) {
  (void)f;
  rt_putc(c);
  return (unsigned char)c;
}

static FILE console = FDEV_SETUP_STREAM(console_put, NULL, NULL, _FDEV_SETUP_WRITE);

FILE* const stdin = &console;
FILE* const stdout = &console;
FILE* const stderr = &console;
