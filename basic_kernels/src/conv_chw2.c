/*
 * per_input_channel-mode convolution, SIMD over kernel columns.
 *
 * The mode rounds and saturates after every input channel, so sums may not cross channels:
 * the SIMD pairs run along a window row instead. The tile is re-laid out (team, barrier)
 * into scratch as X[cin][hp][wpe]: padded, rows of even length wpe >= wp + 1 so that every
 * row starts on a word. A pixel whose window starts at an even column reads ceil(k/2) words
 * from there against the weight row as pairs (w0,w1)(w2,w3)..(w_{k-1},0); one that starts at
 * an odd column reads ceil((k+1)/2) words from the column before against (0,w0)(w1,w2)...
 * W[cout][cin][k][nr] holds both forms per weight row (the odd form only for odd strides).
 *
 * 3x3 with stride 1 or 2 also gets the V view V[cin][hp/2][wpe] of words (hp rounded up to
 * even; row 2r in the low half, row 2r+1 in the high half), built from X rows: two window
 * rows are then one word per column against (w[a][kx], w[a+1][kx]), 3 dot products with no
 * lane wasted, and only the third row goes through X with the pair forms: 5 dot products
 * for 9 MAC instead of 6. Weights: [par][cout][cin][3 V words, 2 even-form words, 2
 * odd-form words (stride 1)], par = which window rows form the V pair (the output row's
 * parity, stride 1); at stride 2 without pooling the channel pairs are interleaved for the
 * two-channel kernels (wpos). The GAP8 run kernels are generated (tools/gen_chw2.py).
 *
 * Per channel the state update is 2 instructions: the running value is kept as
 * T = (state << N) + 2^(N-1); after the channel's dot products, clip T to 16+N bits (p.clipr:
 * that is sat16 of T >> N, still shifted), then set its low N bits to the rounding pattern
 * 10..0 again (p.insertr; the host build clears and sets them). The last channel ends with
 * T >> N. This needs 1 <= N <= 15 (else the direct path runs).
 */
#include <stddef.h>

#include "bk/xpulp.h"
#include "conv_internal.h"
#ifdef __riscv
#include "conv_chw2_gap8.h"
#endif

typedef struct {
  uint32_t hp, wpe;
  uint32_t ne, no, nr; /* words per weight row: even form, odd form, stored */
  uint32_t x_elems, w_elems;
  /* 3x3, stride 1 or 2: the V view too (see below), and its weights */
  int v;
  uint32_t hv;      /* pair rows of V: ceil(hp / 2) */
  uint32_t nwv;     /* weight words per (output, input channel): 3 V + 2 even (+ 2 odd) */
  uint32_t npar;    /* weight sets: which window rows form the V pair (2 for stride 1) */
  uint32_t v_elems; /* int16 elements of V */
  int ilv;          /* weights of channel pairs interleaved (see wpos) */
} geom_t;

static void geom(const bk_conv_args_t* a, geom_t* g) {
  const uint32_t wp = (uint32_t)a->pad_left + a->in_w + a->pad_right;
  g->hp = (uint32_t)a->pad_top + a->in_h + a->pad_bottom;
  g->wpe = (wp + 2u) & ~1u;
  g->ne = (a->k + 1u) / 2u;
  g->no = (a->k + 2u) / 2u;
  g->nr = g->ne + ((a->stride & 1u) ? g->no : 0u);
  g->x_elems = (uint32_t)a->cin * g->hp * g->wpe;
  g->w_elems = (uint32_t)a->cout * a->cin * a->k * g->nr * 2u;
  g->v = a->k == 3 && (a->stride == 1 || a->stride == 2);
  g->hv = g->nwv = g->npar = g->v_elems = 0;
  g->ilv = g->v && a->stride == 2 && !a->pool_k;
  if (g->v) {
    g->hp = (g->hp + 1u) & ~1u; /* X rows in pairs for V (an odd count gets a zero row) */
    g->x_elems = (uint32_t)a->cin * g->hp * g->wpe;
    g->hv = g->hp / 2u;
    g->nwv = a->stride == 1 ? 7u : 5u;
    g->npar = a->stride == 1 ? 2u : 1u;
    g->v_elems = (uint32_t)a->cin * g->hv * g->wpe * 2u;
    g->w_elems = g->npar * a->cout * a->cin * g->nwv * 2u;
  }
}

uint32_t bk__chw2_scratch(const bk_conv_args_t* a) {
  geom_t g;
  geom(a, &g);
  uint32_t bytes = (g.x_elems + g.v_elems + (a->w_packed ? 0u : g.w_elems)) * 2u;
  if (a->pool_k) bytes += bk__conv_team(a) * a->pool_k * a->out_w * 2u;
  return bytes;
}

/* n int16 from s to d (any alignment). */
static void copy_row(int16_t* d, const int16_t* s, uint32_t n) {
#ifdef __riscv
  uint32_t pairs = n / 2u;
  if (pairs) {
    __asm__ volatile(
        ".balign 4\n.option push\n.option norvc\n"
        ".insn i 0x7b, 4, x0, %[n], 8\n" /* 4 instructions */
        ".insn i 0x0b, 1, t0, %[s], 2\n" /* p.lh t0, 2(s!) */
        ".insn i 0x0b, 1, t1, %[s], 2\n"
        ".insn s 0x2b, 1, t0, 2(%[d])\n" /* p.sh t0, 2(d!) */
        ".insn s 0x2b, 1, t1, 2(%[d])\n"
        ".option pop\n"
        : [s] "+r"(s), [d] "+r"(d)
        : [n] "r"(pairs)
        : "t0", "t1", "memory");
  }
  n -= 2u * pairs;
#endif
  for (uint32_t i = 0; i < n; ++i) d[i] = s[i];
}

static void relayout_x(const bk_conv_args_t* a, const geom_t* g, int16_t* x, int id, int nc) {
  uint32_t lo, hi;
  bk_split((uint32_t)a->cin * g->hp, id, nc, &lo, &hi);
  uint32_t ci = lo / g->hp, y = lo - ci * g->hp;
  for (uint32_t r = lo; r < hi; ++r) {
    int16_t* row = x + (size_t)r * g->wpe;
    const int iy = (int)y - a->pad_top;
    uint32_t i = 0;
    if (iy >= 0 && iy < a->in_h) {
      for (; i < a->pad_left; ++i) row[i] = 0;
      copy_row(row + i, a->in + ((size_t)ci * a->in_h + iy) * a->in_w, a->in_w);
      i += a->in_w;
    }
    for (; i < g->wpe; ++i) row[i] = 0;
    if (++y == g->hp) y = 0, ++ci;
  }
}

/* n words of w from d (word-aligned). Hardware loop bodies have at least 3 instructions
 * (RI5CY). */
static void fill_words(int16_t* d, uint32_t n, uint32_t w) {
#ifdef __riscv
  if (n >= 4u)
    __asm__ volatile(
        ".balign 4\n.option push\n.option norvc\n"
        ".insn i 0x7b, 4, x0, %[n], 8\n"   /* 4 instructions */
        ".insn s 0x2b, 2, %[w], 4(%[d])\n" /* p.sw w, 4(d!) */
        ".insn s 0x2b, 2, %[w], 4(%[d])\n"
        ".insn s 0x2b, 2, %[w], 4(%[d])\n"
        ".insn s 0x2b, 2, %[w], 4(%[d])\n"
        ".option pop\n"
        : [d] "+r"(d)
        : [n] "r"(n / 4u), [w] "r"(w)
        : "memory");
  n &= 3u;
#endif
  for (uint32_t i = 0; i < n; ++i) bk_st2(d + 2 * i, w);
}

static void zero_words(int16_t* d, uint32_t n) {
  fill_words(d, n, 0);
}

#ifdef __riscv
/* One row copy of copy_rows: [a head element to reach a word] words in pairs (hardware loop
 * 0) [a last word] [a last element], then the jump to the next row; the rows are hardware
 * loop 1 (LEN: its body in instructions). Loads may be misaligned (two cycles). */
#define COPY_ROWS(LEN, HEAD, WORD, TAIL)                    \
  __asm__ volatile(                                         \
      ".balign 4\n.option push\n.option norvc\n"            \
      ".insn i 0x7b, 4, x1, %[r], " #LEN "\n" HEAD          \
      ".insn i 0x7b, 4, x0, %[n], 8\n"                      \
      ".insn i 0x0b, 2, t0, %[s], 4\n" /* p.lw t0, 4(s!) */ \
      ".insn i 0x0b, 2, t1, %[s], 4\n"                      \
      ".insn s 0x2b, 2, t0, 4(%[d])\n" /* p.sw t0, 4(d!) */ \
      ".insn s 0x2b, 2, t1, 4(%[d])\n" WORD TAIL            \
      "add %[d], %[d], %[k]\n"                              \
      ".option pop\n"                                       \
      : [s] "+r"(s), [d] "+r"(d)                            \
      : [n] "r"(quads), [r] "r"(rows), [k] "r"(skip)        \
      : "t0", "t1", "memory")
#define CR_HALF ".insn i 0x0b, 1, t0, %[s], 2\n.insn s 0x2b, 1, t0, 2(%[d])\n" /* p.lh, p.sh */
#define CR_WORD ".insn i 0x0b, 2, t0, %[s], 4\n.insn s 0x2b, 2, t0, 4(%[d])\n" /* p.lw, p.sw */
#endif

/* rows rows of n int16 from s (contiguous) to d, the destination rows dstride apart
 * (dstride even): word stores, the loads aligned or not. */
static void copy_rows(int16_t* d, const int16_t* s, uint32_t rows, uint32_t n, uint32_t dstride) {
#ifdef __riscv
  const uint32_t head = ((uintptr_t)d & 2u) ? 1u : 0u, words = (n - head) / 2u;
  const uint32_t quads = words / 2u, word = words & 1u, tail = (n - head) & 1u;
  const int32_t skip = (int32_t)(dstride - n) * 2;
  if (rows && n > head && quads) {
    /* Branches, not a switch: its jump table would be read from L2. */
    if (!head && !word && !tail)
      COPY_ROWS(12, "", "", "");
    else if (!head && !word)
      COPY_ROWS(16, "", "", CR_HALF);
    else if (!head && !tail)
      COPY_ROWS(16, "", CR_WORD, "");
    else if (!head)
      COPY_ROWS(20, "", CR_WORD, CR_HALF);
    else if (!word && !tail)
      COPY_ROWS(16, CR_HALF, "", "");
    else if (!word)
      COPY_ROWS(20, CR_HALF, "", CR_HALF);
    else if (!tail)
      COPY_ROWS(20, CR_HALF, CR_WORD, "");
    else
      COPY_ROWS(24, CR_HALF, CR_WORD, CR_HALF);
    return;
  }
#endif
  for (uint32_t r = 0; r < rows; ++r, s += n, d += dstride)
    for (uint32_t i = 0; i < n; ++i) d[i] = s[i];
}

/* rows V rows of wpe words from X rows 2r, 2r + 1 (x: row 2r of the first, word-aligned, wpe
 * even): word x = (X[2r][x] low, X[2r + 1][x] high). */
static void v_from_x(int16_t* v, const int16_t* x, uint32_t rows, uint32_t wpe) {
#ifdef __riscv
  const int16_t* x1 = x + wpe;
  const int32_t k = (int32_t)wpe * 2, mask = 0x00010003; /* shuffle2: (a.hi, b.hi) */
  const uint32_t quads = wpe / 4u;                       /* 2 column pairs per iteration */
  if (rows && quads) {
#define VX_PAIR(A, B, C)                                                \
  ".insn r 0x57, 0, 0x68, " C ", " B ", " A                             \
  "\n"                                          /* pv.pack.h: word x */ \
  ".insn r 0x57, 0, 0x64, " B ", " A ", %[m]\n" /* pv.shuffle2.h: x + 1 */
#define VX_LOAD(A, B)                                             \
  ".insn i 0x0b, 2, " A                                           \
  ", %[a], 4\n"                       /* p.lw A, 4(a!): row 2r */ \
  ".insn i 0x0b, 2, " B ", %[b], 4\n" /* row 2r + 1 */
#define VX_STORE(C, B) ".insn s 0x2b, 2, " C ", 4(%[v])\n.insn s 0x2b, 2, " B ", 4(%[v])\n"
/* The rows (hardware loop 1, LEN: its body in instructions), two column pairs per iteration
 * of hardware loop 0, then TAIL. */
#define VX_ROWS(LEN, TAIL)                                                                        \
  __asm__ volatile(                                                                               \
      ".balign 4\n.option push\n.option norvc\n"                                                  \
      ".insn i 0x7b, 4, x1, %[r], " #LEN                                                          \
      "\n"                                                                                        \
      ".insn i 0x7b, 4, x0, %[n], 24\n" /* 12 instructions */                                     \
      VX_LOAD("t0", "t1") VX_LOAD("t3", "t4") VX_PAIR("t0", "t1", "t2") VX_PAIR("t3", "t4", "t5") \
          VX_STORE("t2", "t1") VX_STORE("t5", "t4") TAIL                                          \
      "add %[a], %[a], %[k]\n"                                                                    \
      "add %[b], %[b], %[k]\n"                                                                    \
      ".option pop\n"                                                                             \
      : [a] "+r"(x), [b] "+r"(x1), [v] "+r"(v)                                                    \
      : [n] "r"(quads), [r] "r"(rows), [k] "r"(k), [m] "r"(mask)                                  \
      : "t0", "t1", "t2", "t3", "t4", "t5", "memory")
    if (wpe & 2u) /* an odd column-pair count: one more pair per row after the loop */
      VX_ROWS(42, VX_LOAD("t0", "t1") VX_PAIR("t0", "t1", "t2") VX_STORE("t2", "t1"));
    else
      VX_ROWS(30, "");
#undef VX_ROWS
#undef VX_PAIR
#undef VX_LOAD
#undef VX_STORE
    return;
  }
#endif
  for (uint32_t r = 0; r < rows; ++r, x += 2u * wpe, v += 2u * wpe)
    for (uint32_t i = 0; i < wpe; ++i)
      bk_st2(v + 2 * i, bk_pack2((uint16_t)x[wpe + i], (uint16_t)x[i]));
}

/* 3x3 with the V view: X and V together, in units of (channel, pair row r): a core writes
 * X rows 2r, 2r + 1 (hp is even here) and then V row r from them, so no barrier between. */
static void relayout_xv(const bk_conv_args_t* a, const geom_t* g, int16_t* x, int16_t* v, int id,
                        int nc) {
  uint32_t lo, hi;
  bk_split((uint32_t)a->cin * g->hv, id, nc, &lo, &hi);
  const uint32_t wpe = g->wpe, iw = a->in_w, pt = a->pad_top;
  for (uint32_t ci = lo / g->hv, r0 = lo - ci * g->hv; lo < hi; ++ci, r0 = 0) {
    const uint32_t r1 = hi - ci * g->hv < g->hv ? hi - ci * g->hv : g->hv;
    int16_t* xr = x + ((size_t)ci * g->hp + 2u * r0) * wpe;
    /* input rows landing in padded rows [2 r0, 2 r1) */
    const int y0 = (int)(2u * r0) - (int)pt, y1 = (int)(2u * r1) - (int)pt;
    const int iy0 = y0 > 0 ? y0 : 0, iy1 = y1 < a->in_h ? y1 : a->in_h;
    int16_t* xd = x + ((size_t)ci * g->hp + (uint32_t)iy0 + pt) * wpe; /* first data row */
    if (iy1 <= iy0 || wpe < 24u) {
      zero_words(xr, (r1 - r0) * wpe); /* 2 rows of wpe int16 per pair row */
    } else {
      /* Wide rows: zero the padding rows above and below and the padding columns only. */
      const uint32_t nd = (uint32_t)(iy1 - iy0), pl = a->pad_left, pr = wpe - pl - iw;
      zero_words(xr, (uint32_t)(xd - xr) / 2u);
      int16_t* end = xr + (size_t)(r1 - r0) * 2u * wpe;
      zero_words(xd + nd * wpe, (uint32_t)(end - (xd + nd * wpe)) / 2u);
      /* The gap between two data rows: a right padding, the next left padding. */
      const uint32_t gap = pl + pr;
      int16_t* q = xd + pl + iw;
      for (uint32_t i = 0; i < pl; ++i) xd[i] = 0;
      if (gap == 2)
        for (uint32_t r = 1; r < nd; ++r, q += wpe) q[0] = 0, q[1] = 0;
      else
        for (uint32_t r = 1; r < nd; ++r, q += wpe)
          for (uint32_t i = 0; i < gap; ++i) q[i] = 0;
      for (uint32_t i = 0; i < pr; ++i) q[i] = 0;
    }
    if (iy1 > iy0)
      copy_rows(xd + a->pad_left, a->in + ((size_t)ci * a->in_h + (uint32_t)iy0) * iw,
                (uint32_t)(iy1 - iy0), iw, wpe);
    v_from_x(v + ((size_t)ci * g->hv + r0) * wpe * 2u, xr, r1 - r0, wpe);
    lo += r1 - r0;
  }
}

/* Where the weights of (co, input channel 0, set par) are in the packed weights: element
 * offsets of its V words kx = 0..2 and of its H words (even form; the odd form 4 further),
 * and the elements from one input channel to the next. Stride 2 without pooling: the
 * channel pairs (2q, 2q + 1) are interleaved per input channel in the order the
 * two-channel kernels read them: V words kx = 0, 2 of A then B, kx = 1 of A and B, the H
 * words of A then B (a lone last channel as below). Else [par][cout][cin][nwv words]: 3 V
 * words, 2 even-form words, for stride 1 2 odd-form words. */
typedef struct {
  uint32_t base, v[3], h, step;
} wpos_t;

static wpos_t wpos(const bk_conv_args_t* a, const geom_t* g, uint32_t co, uint32_t par) {
  const uint32_t nw = g->nwv * 2u;
  wpos_t p;
  if (g->ilv && (co | 1u) < a->cout) {
    const uint32_t b = co & 1u;
    p.base = (co & ~1u) * a->cin * nw;
    p.v[0] = 4u * b, p.v[2] = 4u * b + 2u, p.v[1] = 8u + 2u * b;
    p.h = 12u + 4u * b;
    p.step = 2u * nw;
  } else {
    p.base = (par * a->cout + co) * a->cin * nw;
    p.v[0] = 0u, p.v[1] = 2u, p.v[2] = 4u, p.h = 6u;
    p.step = nw;
  }
  return p;
}

#ifdef __riscv
/* The weight re-layout's loops (relayout_wv): per input channel its 9 weights (p.lhu, so
 * that a lone weight is a word with a zero high half), then pv.pack.h pairs stored at fixed
 * offsets. */
#define WV_LOADS                                                                      \
  ".insn i 0x0b, 5, t0, %[k], 2\n.insn i 0x0b, 5, t1, %[k], 2\n" /* p.lhu w00, w01 */ \
  ".insn i 0x0b, 5, t2, %[k], 2\n.insn i 0x0b, 5, t3, %[k], 2\n" /* w02, w10 */       \
  ".insn i 0x0b, 5, t4, %[k], 2\n.insn i 0x0b, 5, t5, %[k], 2\n" /* w11, w12 */       \
  ".insn i 0x0b, 5, t6, %[k], 2\n.insn i 0x0b, 5, a6, %[k], 2\n" /* w20, w21 */       \
  ".insn i 0x0b, 5, a7, %[k], 2\n"                               /* w22 */
#define WV_PACK(HI, LO, OFF, D) \
  ".insn r 0x57, 0, 0x68, %[u], " HI ", " LO "\nsw %[u], " OFF "(%[" D "])\n"

/* Stride 1: both weight sets, par 0 at d0 and par 1 at d1, 7 words each per input channel. */
static void wv_s1(int16_t* d0, int16_t* d1, const int16_t* k, uint32_t n) {
  uint32_t u;
  __asm__ volatile(".balign 4\n.option push\n.option norvc\n"
                   ".insn i 0x7b, 4, x0, %[n], 74\n" /* lp.setup L0, n: 37 instructions */
                   WV_LOADS WV_PACK("t3", "t0", "0", "a") WV_PACK("t4", "t1", "4", "a")
                       WV_PACK("t5", "t2", "8", "a") WV_PACK("a6", "t6", "12", "a")
                   "sw a7, 16(%[a])\n"
                   "slli %[u], t6, 16\nsw %[u], 20(%[a])\n" WV_PACK("a7", "a6", "24", "a")
                       WV_PACK("t6", "t3", "0", "b") WV_PACK("a6", "t4", "4", "b")
                           WV_PACK("a7", "t5", "8", "b") WV_PACK("t1", "t0", "12", "b")
                   "sw t2, 16(%[b])\n"
                   "slli %[u], t0, 16\nsw %[u], 20(%[b])\n" WV_PACK("t2", "t1", "24", "b")
                   "addi %[a], %[a], 28\naddi %[b], %[b], 28\n"
                   ".option pop\n"
                   : [a] "+r"(d0), [b] "+r"(d1), [k] "+r"(k), [u] "=&r"(u)
                   : [n] "r"(n)
                   : "t0", "t1", "t2", "t3", "t4", "t5", "t6", "a6", "a7", "memory");
}

/* Stride 2: one set, 5 words per input channel at byte offsets K0 K1 K2 (V words kx) and H
 * (2 H words), STEP bytes from one input channel to the next. */
#define WV_S2(K0, K1, K2, H, H4, STEP)                                                      \
  __asm__ volatile(                                                                         \
      ".balign 4\n.option push\n.option norvc\n"                                            \
      ".insn i 0x7b, 4, x0, %[n], 38\n" /* lp.setup L0, n: 19 instructions */               \
      WV_LOADS WV_PACK("t3", "t0", K0, "a") WV_PACK("t4", "t1", K1, "a")                    \
          WV_PACK("t5", "t2", K2, "a") WV_PACK("a6", "t6", H, "a") "sw a7, " H4             \
                                                                   "(%[a])\n"               \
                                                                   "addi %[a], %[a], " STEP \
                                                                   "\n"                     \
                                                                   ".option pop\n"          \
      : [a] "+r"(d), [k] "+r"(k), [u] "=&r"(u)                                              \
      : [n] "r"(n)                                                                          \
      : "t0", "t1", "t2", "t3", "t4", "t5", "t6", "a6", "a7", "memory")

/* ilv: 0 plain, 1 channel A of an interleaved pair, 2 channel B (see wpos). */
static void wv_s2(int16_t* d, const int16_t* k, uint32_t n, int ilv) {
  uint32_t u;
  if (ilv == 0)
    WV_S2("0", "4", "8", "12", "16", "20");
  else if (ilv == 1)
    WV_S2("0", "16", "4", "24", "28", "40");
  else
    WV_S2("8", "20", "12", "32", "36", "40");
}
#undef WV_S2
#undef WV_PACK
#undef WV_LOADS
#endif

/* V weights: set par pairs window rows (par, par + 1) in V (kx = 0..2) and takes row
 * 2 - 2 * par from H, even form (w0,w1)(w2,0) then, for stride 1, odd form (0,w0)(w1,w2).
 * Generated code hands over unpacked weights, so this runs once per call. */
static void relayout_wv(const bk_conv_args_t* a, const geom_t* g, const int16_t* wsrc, int16_t* w,
                        int id, int nc) {
  uint32_t lo, hi;
  const uint32_t cin = a->cin;
  bk_split((uint32_t)a->cout * cin, id, nc, &lo, &hi);
  uint32_t co = lo / cin, ci = lo - co * cin;
  const int16_t* k = wsrc + (size_t)lo * 9u;
  while (lo < hi) {
    const uint32_t n = hi - lo < cin - ci ? hi - lo : cin - ci; /* this channel's part */
#ifdef __riscv
    const wpos_t p0 = wpos(a, g, co, 0);
    if (g->npar == 2) {
      const wpos_t p1 = wpos(a, g, co, 1);
      wv_s1(w + p0.base + (size_t)ci * p0.step, w + p1.base + (size_t)ci * p1.step, k, n);
    } else {
      const int ilv = g->ilv && (co | 1u) < a->cout ? 1 + (int)(co & 1u) : 0;
      wv_s2(w + p0.base + (size_t)ci * p0.step, k, n, ilv);
    }
#else
    for (uint32_t par = 0; par < g->npar; ++par) {
      const wpos_t p = wpos(a, g, co, par);
      int16_t* d = w + p.base + (size_t)ci * p.step;
      const int16_t* kr = k;
      const uint32_t r0 = par * 3u, r1 = r0 + 3u, rh = par ? 0u : 6u; /* V rows, H row */
      for (uint32_t i = 0; i < n; ++i, kr += 9, d += p.step) {
        for (uint32_t kx = 0; kx < 3; ++kx)
          bk_st2(d + p.v[kx], bk_pack2((uint16_t)kr[r1 + kx], (uint16_t)kr[r0 + kx]));
        const bk_v2_t h0 = (uint16_t)kr[rh], h1 = (uint16_t)kr[rh + 1], h2 = (uint16_t)kr[rh + 2];
        bk_st2(d + p.h, bk_pack2(h1, h0));
        bk_st2(d + p.h + 2, h2);
        if (g->nwv == 7) {
          bk_st2(d + p.h + 4, h0 << 16);
          bk_st2(d + p.h + 6, bk_pack2(h2, h1));
        }
      }
    }
#endif
    lo += n, k += 9u * n, ci = 0, ++co;
  }
}

static void relayout_w(const bk_conv_args_t* a, const geom_t* g, const int16_t* wsrc, int16_t* w,
                       int id, int nc) {
  if (g->v) {
    relayout_wv(a, g, wsrc, w, id, nc);
    return;
  }
  uint32_t lo, hi;
  bk_split((uint32_t)a->cout * a->cin * a->k, id, nc, &lo, &hi);
  const uint32_t k = a->k;
  for (uint32_t r = lo; r < hi; ++r) {
    const int16_t* src = wsrc + (size_t)r * k; /* [cout][cin][k] rows of k */
    int16_t* dst = w + (size_t)r * g->nr * 2u;
    for (uint32_t j = 0; j < 2u * g->ne; ++j) dst[j] = j < k ? src[j] : 0;
    if (a->stride & 1u) {
      dst += 2u * g->ne;
      for (uint32_t j = 0; j < 2u * g->no; ++j) dst[j] = (j >= 1 && j - 1 < k) ? src[j - 1] : 0;
    }
  }
}

typedef struct {
  const bk_conv_args_t* a;
  const geom_t* g;
  const int16_t* x;
  const int16_t* w;
  const int16_t* xv;        /* the V view (3x3, stride 1 or 2) */
  int32_t mask, rnd, bound; /* 2^N - 1, 2^(N-1), 2^(15+N) - 1 */
  int32_t ins;              /* p.insertr control: rnd's low N bits into T's (N >= 1) */
#ifdef __riscv
  /* Kernels by run length 1..8, copied out of the table once per call: the table is in L2,
   * where every load costs a cluster core about 16 cycles. */
  const struct chw2_kernel* kern[9];
  struct chw2_kernel kcopy[9];
#endif
} ctx_t;

#ifdef __riscv
/* The run kernels' jumps from the last V / H word of a run of p pixels in one input channel
 * to the first of the next (the words read as the generator's v_body and gen_run2). */
static int32_t vjump(const ctx_t* c, uint32_t p) {
  const int32_t words = (int32_t)((p - 1u) * c->a->stride + 3u);
  return (int32_t)(c->g->hv * c->g->wpe * 4u) - 4 * (words - 1);
}
static int32_t vjump2(const ctx_t* c, uint32_t p) { /* two channels: the last word is odd */
  return (int32_t)(c->g->hv * c->g->wpe * 4u) - 4 * (2 * (int32_t)p - 1);
}
static int32_t hjump(const ctx_t* c, uint32_t p) {
  const int32_t words = (int32_t)(c->a->stride == 2 ? p + 1u : (p - 1u) / 2u + 2u);
  return (int32_t)(c->g->hp * c->g->wpe * 2u) - 4 * (words - 1);
}
#endif

/* One output value through all of this call's input channels, from T = init. */
static int32_t pixel(const ctx_t* c, const int16_t* wco, uint32_t oy, uint32_t ox, int32_t t) {
  const bk_conv_args_t* a = c->a;
  const geom_t* g = c->g;
  const uint32_t k = a->k, sx = ox * a->stride, odd = sx & 1u;
  const uint32_t nw = odd ? g->no : g->ne, wofs = odd ? 2u * g->ne : 0u;
  const int16_t* xp = c->x + (size_t)oy * a->stride * g->wpe + (sx & ~1u);
  const uint32_t plane = g->hp * g->wpe, wrow = g->nr * 2u;
  for (uint32_t ci = 0; ci < a->cin; ++ci, xp += plane) {
    const int16_t* wp = wco + (size_t)ci * k * wrow + wofs;
    const int16_t* xr = xp;
    for (uint32_t ky = 0; ky < k; ++ky, xr += g->wpe, wp += wrow)
      for (uint32_t i = 0; i < nw; ++i) t = bk_sdotsp2(t, bk_ld2(xr + 2 * i), bk_ld2(wp + 2 * i));
    t = (bk_clipr(t, c->bound) & ~c->mask) | c->rnd;
  }
  return t;
}

#ifdef __riscv
/* The generated kernel for (k, stride, pixels), or NULL. */
static const chw2_kernel_t* find_kernel(uint32_t k, uint32_t s, uint32_t p) {
  for (uint32_t i = 0; i < sizeof chw2_kernels / sizeof chw2_kernels[0]; ++i)
    if (chw2_kernels[i].k == k && chw2_kernels[i].stride == s && chw2_kernels[i].pixels == p)
      return &chw2_kernels[i];
  return NULL;
}
#endif

/* Output channel co, pixels [p_lo, p_hi) row-major, into dst[p - p_lo]. On GAP8, runs of up
 * to 8 pixels of one row go to the generated kernels; the host runs the same arithmetic one
 * pixel at a time. */
static void compute(const ctx_t* c, uint32_t co, uint32_t p_lo, uint32_t p_hi, int16_t* dst) {
  const bk_conv_args_t* a = c->a;
  const uint32_t ow = a->out_w, n = a->shift;
  const int16_t* wco = c->w + (size_t)co * a->cin * a->k * c->g->nr * 2u;
  const int32_t b = a->bias ? a->bias[co] : 0;
  uint32_t oy = p_lo / ow, ox = p_lo - oy * ow;
  for (uint32_t p = p_lo; p < p_hi;) {
#ifdef __riscv
    uint32_t run = ow - ox < p_hi - p ? ow - ox : p_hi - p;
    if (run > 8) run = 8;
    const chw2_kernel_t* kf = (a->stride == 2 || (ox & 1u) == 0) ? c->kern[run] : NULL;
    if (kf) {
      int32_t t[8];
      for (uint32_t j = 0; j < run; ++j)
        t[j] = bk_wshl(a->first ? b : dst[p - p_lo + j], (int)n) | c->rnd;
      const geom_t* g = c->g;
      kf = &c->kcopy[run];
      const int32_t last = 4 * ((int32_t)kf->words - 1);
      chw2_k_t kc = {a->cin,
                     (int32_t)g->wpe * 2 - last,
                     (int32_t)(g->hp * g->wpe * 2u) - (int32_t)((a->k - 1u) * g->wpe * 2u) - last,
                     c->bound,
                     c->ins,
                     c->rnd};
      const int16_t* x = c->x + (size_t)oy * a->stride * g->wpe + ox * a->stride;
      kf->fn(t, x, wco + 2u * kf->wfirst, &kc);
      for (uint32_t j = 0; j < run; ++j) {
        int32_t v = t[j] >> n;
        if (a->last && a->relu && v < 0) v = 0;
        dst[p - p_lo + j] = (int16_t)v;
      }
      p += run;
      ox += run;
      if (ox == ow) ox = 0, ++oy;
      continue;
    }
#endif
    const int32_t st = a->first ? b : dst[p - p_lo];
    int32_t t = pixel(c, wco, oy, ox, bk_wshl(st, (int)n) | c->rnd);
    int32_t v = t >> n;
    if (a->last && a->relu && v < 0) v = 0;
    dst[p - p_lo] = (int16_t)v;
    if (++ox == ow) ox = 0, ++oy;
    ++p;
  }
}

#ifdef __riscv
/* n int16 of v from d (any alignment). */
static void fill16(int16_t* d, uint32_t n, int16_t v) {
  if (n && ((uintptr_t)d & 2u)) *d++ = v, --n;
  fill_words(d, n / 2u, ((uint32_t)(uint16_t)v << 16) | (uint16_t)v);
  if (n & 1u) d[n - 1u] = v;
}
#endif

/* ---- 3x3 with the V view ---------------------------------------------------------- */
/* Where output pixel (oy, ox) of input channel 0 reads: its V word of column sx, its H row
 * (word-aligned start, the odd form begins one column before sx), its weight set. */
typedef struct {
  const int16_t* v;
  const int16_t* h;
  uint32_t par;
} vpos_t;

static vpos_t vpos(const ctx_t* c, uint32_t oy, uint32_t ox) {
  const geom_t* g = c->g;
  const uint32_t ty = oy * c->a->stride, sx = ox * c->a->stride, par = ty & 1u;
  vpos_t p;
  p.v = c->xv + ((size_t)((ty + par) / 2u) * g->wpe + sx) * 2u;
  p.h = c->x + (size_t)(par ? ty : ty + 2u) * g->wpe + (sx & ~1u);
  p.par = par;
  return p;
}

#ifndef __riscv
/* One output value through this call's input channels, from T = t (any column parity). */
static int32_t pixel_v(const ctx_t* c, uint32_t co, uint32_t oy, uint32_t ox, int32_t t) {
  const bk_conv_args_t* a = c->a;
  const geom_t* g = c->g;
  const vpos_t p = vpos(c, oy, ox);
  const uint32_t odd = (ox * a->stride) & 1u;
  const wpos_t wp = wpos(a, g, co, p.par);
  const int16_t* w = c->w + wp.base;
  const uint32_t vplane = g->hv * g->wpe * 2u, hplane = g->hp * g->wpe;
  for (uint32_t ci = 0; ci < a->cin; ++ci, w += wp.step) {
    const int16_t* v = p.v + (size_t)ci * vplane;
    const int16_t* h = p.h + (size_t)ci * hplane;
    for (uint32_t kx = 0; kx < 3; ++kx) t = bk_sdotsp2(t, bk_ld2(v + 2 * kx), bk_ld2(w + wp.v[kx]));
    const int16_t* hw = w + wp.h + (odd ? 4 : 0);
    t = bk_sdotsp2(t, bk_ld2(h), bk_ld2(hw));
    t = bk_sdotsp2(t, bk_ld2(h + 2), bk_ld2(hw + 2));
    t = (bk_clipr(t, c->bound) & ~c->mask) | c->rnd;
  }
  return t;
}
#endif

/* Output channels [co, co + nch), rows [r0, r1), into dst (the channels plane int16 apart).
 * On GAP8 the generated run kernels, blocks of columns (up to 14 at stride 1, 8 at stride 2;
 * all but the last of even length: the V kernels start on an even column), each down the
 * rows of one weight set (output row parity, stride 1) in one call; the arguments are set
 * up once per parity. The host: one pixel at a time. */
static void compute_v(const ctx_t* c, uint32_t co, uint32_t nch, uint32_t r0, uint32_t r1,
                      int16_t* dst, uint32_t plane) {
  const bk_conv_args_t* a = c->a;
  const uint32_t ow = a->out_w, n = a->shift;
#ifdef __riscv
  /* The run kernels keep the state in the output: the bias first. */
  if (a->first)
    for (uint32_t j = 0; j < nch; ++j)
      fill16(dst + j * plane, (r1 - r0) * ow, (int16_t)(a->bias ? a->bias[co + j] : 0));
  const uint32_t s = a->stride, step = s == 1 ? 2u : 1u;
  const uint32_t pmax = s == 1 ? CHW2V_RUN_MAX : 8u, nb = ow <= pmax ? ow : pmax & ~1u;
  const uint32_t nl = ow % nb ? ow % nb : nb; /* the last block */
  const chw2v_run_fn_t fb = chw2v_runs[s - 1u][nb], fl = chw2v_runs[s - 1u][nl];
  const int32_t vch = (int32_t)(c->g->hv * c->g->wpe * 4u);
  const int32_t hch = (int32_t)(c->g->hp * c->g->wpe * 2u), ci = (int32_t)a->cin;
  for (uint32_t oyf = r0; oyf < r0 + step && oyf < r1; ++oyf) {
    const vpos_t q = vpos(c, oyf, 0), q2 = vpos(c, oyf + step, 0);
    chw2v_run_t r = {q.v,
                     q.h,
                     NULL,
                     NULL,
                     (r1 - oyf + step - 1u) >> (step - 1u), /* step 1 or 2 */
                     a->cin,
                     0,
                     0,
                     c->bound,
                     c->ins,
                     c->rnd,
                     (int32_t)n,
                     (int32_t)((const char*)q2.v - (const char*)q.v) - ci * vch,
                     (int32_t)((const char*)q2.h - (const char*)q.h) - ci * hch,
                     -ci * (int32_t)(c->g->nwv * 4u),
                     0};
    const int32_t vjb = vjump(c, nb), hjb = hjump(c, nb), vjl = vjump(c, nl), hjl = hjump(c, nl);
    for (uint32_t j = 0; j < nch; ++j) {
      /* Single-channel kernels read a channel's weights as one run per input channel: not
       * an interleaved pair (compute_rows takes those two at a time). */
      r.xv = q.v, r.xh = q.h, r.w = c->w + wpos(a, c->g, co + j, q.par).base;
      r.dst = dst + j * plane + (oyf - r0) * ow;
      r.vj = vjb, r.hj = hjb, r.ddst = (int32_t)((step * ow - nb) * 2u);
      for (uint32_t x0 = 0; x0 + nb < ow; x0 += nb) {
        fb(&r);
        r.xv += 2u * s * nb, r.xh += s * nb, r.dst += nb;
      }
      r.vj = vjl, r.hj = hjl, r.ddst = (int32_t)((step * ow - nl) * 2u);
      fl(&r);
    }
  }
  if (a->last && a->relu)
    for (uint32_t j = 0; j < nch; ++j)
      bk__relu_span(dst + j * plane, dst + j * plane, (r1 - r0) * ow);
#else
  for (uint32_t j = 0; j < nch; ++j, dst += plane)
    for (uint32_t oy = r0, p = 0; oy < r1; ++oy)
      for (uint32_t ox = 0; ox < ow; ++ox, ++p) {
        const int32_t st = a->first ? (a->bias ? a->bias[co + j] : 0) : dst[p];
        int32_t v = pixel_v(c, co + j, oy, ox, bk_wshl(st, (int)n) | c->rnd) >> n;
        if (a->last && a->relu && v < 0) v = 0;
        dst[p] = (int16_t)v;
      }
#endif
}

/* Output channels [co, co + n), whole rows [r0, r1). Stride 2 with interleaved weights on
 * GAP8: two channels per run kernel call (each input word serves both), blocks of up to 7
 * columns down the rows. */
static void compute_rows(const ctx_t* c, uint32_t co, uint32_t n, uint32_t r0, uint32_t r1) {
  const bk_conv_args_t* a = c->a;
  const uint32_t ow = a->out_w, hw = (uint32_t)a->out_h * ow;
  int16_t* dst = a->out + (size_t)co * hw + r0 * ow;
  if (!c->g->v) {
    for (uint32_t j = 0; j < n; ++j) compute(c, co + j, r0 * ow, r1 * ow, dst + (size_t)j * hw);
    return;
  }
#ifdef __riscv
  if (c->g->ilv && n >= 2u && r1 > r0) {
    const geom_t* g = c->g;
    const uint32_t ci = a->cin, pairs = n / 2u;
    if (a->first)
      for (uint32_t j = 0; j < 2u * pairs; ++j)
        fill16(dst + j * hw, (r1 - r0) * ow, (int16_t)(a->bias ? a->bias[co + j] : 0));
    const int32_t vch = (int32_t)(g->hv * g->wpe * 4u), hch = (int32_t)(g->hp * g->wpe * 2u);
    const uint32_t nb = ow < CHW2V_RUN2_MAX ? ow : CHW2V_RUN2_MAX;
    const uint32_t nl = ow % nb ? ow % nb : nb; /* the last block */
    const chw2v_run2_fn_t fb = chw2v_runs2[nb], fl = chw2v_runs2[nl];
    const int32_t vjb = vjump2(c, nb), hjb = hjump(c, nb), vjl = vjump2(c, nl), hjl = hjump(c, nl);
    const vpos_t q = vpos(c, r0, 0), q2 = vpos(c, r0 + 1u, 0);
    chw2v_run2_t r = {q.v,
                      q.h,
                      NULL,
                      NULL,
                      r1 - r0,
                      ci,
                      0,
                      0,
                      c->bound,
                      c->ins,
                      c->rnd,
                      (int32_t)a->shift,
                      (int32_t)((const char*)q2.v - (const char*)q.v) - (int32_t)ci * vch,
                      (int32_t)((const char*)q2.h - (const char*)q.h) - (int32_t)ci * hch,
                      -(int32_t)(ci * g->nwv * 8u), /* both channels' weights */
                      0,
                      (int32_t)(hw * 2u)};
    for (uint32_t pq = 0; pq < pairs; ++pq) {
      r.xv = q.v, r.xh = q.h, r.w = c->w + wpos(a, g, co + 2u * pq, 0).base;
      r.dst = dst + 2u * pq * hw;
      r.vj = vjb, r.hj = hjb, r.ddst = (int32_t)((ow - nb) * 2u);
      for (uint32_t x0 = 0; x0 + nb < ow; x0 += nb) {
        fb(&r);
        r.xv += 4u * nb, r.xh += 2u * nb, r.dst += nb;
      }
      r.vj = vjl, r.hj = hjl, r.ddst = (int32_t)((ow - nl) * 2u);
      fl(&r);
    }
    if (a->last && a->relu)
      for (uint32_t j = 0; j < 2u * pairs; ++j)
        bk__relu_span(dst + j * hw, dst + j * hw, (r1 - r0) * ow);
    if (n & 1u) compute_v(c, co + n - 1u, 1, r0, r1, dst + (n - 1u) * hw, hw);
    return;
  }
#endif
  compute_v(c, co, n, r0, r1, dst, hw);
}

void bk__chw2_run(const bk_conv_args_t* a, int id, int nc) {
  geom_t g;
  geom(a, &g);
  int16_t* x = (int16_t*)a->scratch;
  int16_t* xv = x + g.x_elems;
  int16_t* wbuf = xv + g.v_elems;
  const int16_t* w = a->w_packed ? a->w : wbuf;
  if (id < nc) {
    if (g.v)
      relayout_xv(a, &g, x, xv, id, nc);
    else
      relayout_x(a, &g, x, id, nc);
    if (!a->w_packed) relayout_w(a, &g, a->w, wbuf, id, nc);
  }
  rt_team_barrier();
  if (id >= nc) return;
  const int32_t mask = (int32_t)((1u << a->shift) - 1u);
  ctx_t c = {.a = a,
             .g = &g,
             .x = x,
             .w = w,
             .xv = xv,
             .mask = mask,
             .rnd = a->shift ? (int32_t)1 << (a->shift - 1) : 0,
             .bound = (int32_t)((1u << (15u + a->shift)) - 1u),
             .ins = (int32_t)((a->shift - 1u) << 5)};
#ifdef __riscv
  if (!g.v) /* the generic kernels by run length (the V path calls its own) */
    for (uint32_t p = 0; p <= 8; ++p) {
      c.kern[p] = p ? find_kernel(a->k, a->stride, p) : NULL;
      if (c.kern[p]) c.kcopy[p] = *c.kern[p];
    }
#endif
  if (!a->pool_k) {
    const uint32_t oh = a->out_h;
    if (a->scheme == BK_SCHEME_FEATURE) {
      uint32_t c_lo, c_hi;
      if (g.ilv) { /* whole pairs: their weights are interleaved */
        bk_split((a->cout + 1u) / 2u, id, nc, &c_lo, &c_hi);
        c_lo *= 2u, c_hi = 2u * c_hi < a->cout ? 2u * c_hi : a->cout;
      } else {
        bk_split(a->cout, id, nc, &c_lo, &c_hi);
      }
      if (c_hi > c_lo) compute_rows(&c, c_lo, c_hi - c_lo, 0, oh);
      return;
    }
    /* Spatial: the output rows of all channel pairs (pairs x out_h rows) over the cores, so
     * that every core gets whole rows (the fast path) and the same count to within one even
     * when the tile has fewer rows than cores. */
    const uint32_t pairs = (a->cout + 1u) / 2u;
    uint32_t u_lo, u_hi;
    bk_split(pairs * oh, id, nc, &u_lo, &u_hi);
    while (u_lo < u_hi) {
      const uint32_t q = u_lo / oh, r0 = u_lo - q * oh;
      if (r0 == 0 && u_hi - u_lo >= 2u * oh) { /* whole pairs: one call */
        const uint32_t m = (u_hi - u_lo) / oh, co = 2u * q;
        compute_rows(&c, co, 2u * m < a->cout - co ? 2u * m : a->cout - co, 0, oh);
        u_lo += m * oh;
        continue;
      }
      const uint32_t r1 = u_hi - q * oh < oh ? u_hi - q * oh : oh;
      compute_rows(&c, 2u * q, a->cout - 2u * q >= 2u ? 2u : 1u, r0, r1);
      u_lo += r1 - r0;
    }
    return;
  }
  const uint32_t pk = a->pool_k, ps = a->pool_stride, ow = a->out_w;
  const uint32_t ph = bk__pooled(a->out_h, pk, ps), pw = bk__pooled(ow, pk, ps);
  int16_t* buf = wbuf + (a->w_packed ? 0u : g.w_elems) + (size_t)id * pk * ow;
  uint32_t c_lo = 0, c_hi = a->cout, r_lo = 0, r_hi = ph;
  if (a->scheme == BK_SCHEME_FEATURE)
    bk_split(a->cout, id, nc, &c_lo, &c_hi);
  else
    bk_split(ph, id, nc, &r_lo, &r_hi);
  for (uint32_t co = c_lo; co < c_hi; ++co)
    for (uint32_t r = r_lo; r < r_hi; ++r) {
      if (g.v)
        compute_v(&c, co, 1, r * ps, r * ps + pk, buf, 0);
      else
        compute(&c, co, r * ps * ow, (r * ps + pk) * ow, buf);
      bk__pool_rows(buf, ow, pk, ps, pw, a->out + ((size_t)co * ph + r) * pw);
    }
}

uint32_t bk__chw2_wsize(const bk_conv_args_t* a) {
  geom_t g;
  geom(a, &g);
  return g.w_elems;
}

void bk__chw2_pack(const bk_conv_args_t* a, const int16_t* src, int16_t* dst, int id, int nc) {
  geom_t g;
  geom(a, &g);
  relayout_w(a, &g, src, dst, id, nc);
}
