/*
 * The printf subset of rt_printf, shared by every backend (GAP8, plain, host) so that a
 * program prints byte-identical text everywhere.
 */
#ifndef RT_FORMAT_H
#define RT_FORMAT_H

#include <stdarg.h>

typedef void (*rt_put_fn)(char c, void* ctx);

/* Formats fmt (%d %i %u %x %X %s %c %%, flags '0' and '-', a width, 'l' and 'll') through
 * put and returns the number of characters written. */
int rt_vformat(rt_put_fn put, void* ctx, const char* fmt, va_list ap);

#endif /* RT_FORMAT_H */
