#include "format.h"

#include <stdint.h>

#include "rt/rt.h"

typedef struct {
  rt_put_fn put;
  void* ctx;
  int count;
} rt_out_t;

static void out_char(rt_out_t* o, char c) {
  o->put(c, o->ctx);
  o->count++;
}

static void out_padded(rt_out_t* o, const char* s, int len, int width, int left, char pad) {
  int n = width > len ? width - len : 0;
  if (!left && pad == '0' && len > 0 && s[0] == '-') {
    /* Zero padding goes between the sign and the digits. */
    out_char(o, '-');
    s++;
    len--;
  }
  if (!left) {
    while (n-- > 0) out_char(o, pad);
  }
  for (int i = 0; i < len; i++) out_char(o, s[i]);
  if (left) {
    while (n-- > 0) out_char(o, ' ');
  }
}

/* Writes v in base (10 or 16) backwards into the end of buf; returns the first digit. */
static char* to_digits(uint64_t v, unsigned base, int upper, char* end) {
  const char* digits = upper ? "0123456789ABCDEF" : "0123456789abcdef";
  char* p = end;
  do {
    *--p = digits[v % base];
    v /= base;
  } while (v != 0);
  return p;
}

int rt_vformat(rt_put_fn put, void* ctx, const char* fmt, va_list ap) {
  rt_out_t o = {put, ctx, 0};
  for (const char* f = fmt; *f; f++) {
    if (*f != '%') {
      out_char(&o, *f);
      continue;
    }
    f++;
    int left = 0;
    char pad = ' ';
    for (;; f++) {
      if (*f == '-') {
        left = 1;
      } else if (*f == '0') {
        pad = '0';
      } else {
        break;
      }
    }
    int width = 0;
    while (*f >= '0' && *f <= '9') width = width * 10 + (*f++ - '0');
    int longs = 0;
    while (*f == 'l') {
      longs++;
      f++;
    }
    char buf[24];
    char* end = buf + sizeof buf;
    switch (*f) {
      case 'd':
      case 'i': {
        int64_t v = longs >= 2 ? va_arg(ap, long long) : longs ? va_arg(ap, long) : va_arg(ap, int);
        uint64_t mag = v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
        char* p = to_digits(mag, 10, 0, end);
        if (v < 0) *--p = '-';
        out_padded(&o, p, (int)(end - p), width, left, pad);
        break;
      }
      case 'u':
      case 'x':
      case 'X': {
        uint64_t v = longs >= 2 ? va_arg(ap, unsigned long long)
                     : longs    ? va_arg(ap, unsigned long)
                                : va_arg(ap, unsigned);
        char* p = to_digits(v, *f == 'u' ? 10 : 16, *f == 'X', end);
        out_padded(&o, p, (int)(end - p), width, left, pad);
        break;
      }
      case 'c':
        buf[0] = (char)va_arg(ap, int);
        out_padded(&o, buf, 1, width, left, ' ');
        break;
      case 's': {
        const char* s = va_arg(ap, const char*);
        if (!s) s = "(null)";
        int len = 0;
        while (s[len]) len++;
        out_padded(&o, s, len, width, left, ' ');
        break;
      }
      case '%':
        out_char(&o, '%');
        break;
      case '\0':
        return o.count;
      default:
        /* Unknown conversions are printed as written, visibly. */
        out_char(&o, '%');
        out_char(&o, *f);
        break;
    }
  }
  return o.count;
}

/* The console functions on top of each backend's rt_putc. */
void rt_puts(const char* s) {
  while (*s) rt_putc(*s++);
}

static void put_console(char c, void* ctx) {
  (void)ctx;
  rt_putc(c);
}

int rt_printf(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = rt_vformat(put_console, 0, fmt, ap);
  va_end(ap);
  return n;
}
