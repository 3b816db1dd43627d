/* Plain RV32IM cross-check: quicksort, insertion sort and heap sort of pseudo-random data
 * must agree; prints checksums of each stage. */
#include "rt/rt.h"

#define N 2000

static int32_t a[N], b[N], c[N];

static uint32_t lcg(uint32_t* s) {
  *s = *s * 1664525u + 1013904223u;
  return *s;
}

static void quick(int32_t* v, int lo, int hi) {
  while (lo < hi) {
    int32_t p = v[lo + (hi - lo) / 2];
    int i = lo, j = hi;
    while (i <= j) {
      while (v[i] < p) i++;
      while (v[j] > p) j--;
      if (i <= j) {
        int32_t t = v[i];
        v[i++] = v[j];
        v[j--] = t;
      }
    }
    if (j - lo < hi - i) {
      quick(v, lo, j);
      lo = i;
    } else {
      quick(v, i, hi);
      hi = j;
    }
  }
}

static void insertion(int32_t* v, int n) {
  for (int i = 1; i < n; i++) {
    int32_t x = v[i];
    int j = i - 1;
    while (j >= 0 && v[j] > x) {
      v[j + 1] = v[j];
      j--;
    }
    v[j + 1] = x;
  }
}

static void sift(int32_t* v, int root, int n) {
  for (;;) {
    int child = 2 * root + 1;
    if (child >= n) return;
    if (child + 1 < n && v[child + 1] > v[child]) child++;
    if (v[root] >= v[child]) return;
    int32_t t = v[root];
    v[root] = v[child];
    v[child] = t;
    root = child;
  }
}

static void heap(int32_t* v, int n) {
  for (int i = n / 2 - 1; i >= 0; i--) sift(v, i, n);
  for (int i = n - 1; i > 0; i--) {
    int32_t t = v[0];
    v[0] = v[i];
    v[i] = t;
    sift(v, 0, i);
  }
}

static uint32_t checksum(const int32_t* v, int n) {
  uint32_t h = 2166136261u;
  for (int i = 0; i < n; i++) h = (h ^ (uint32_t)v[i]) * 16777619u;
  return h;
}

int main(void) {
  uint32_t s = 12345;
  for (int i = 0; i < N; i++) {
    a[i] = (int32_t)(lcg(&s) >> 8) - (1 << 23);
    b[i] = a[i];
    c[i] = a[i];
  }
  rt_printf("input  %08x\n", checksum(a, N));
  quick(a, 0, N - 1);
  insertion(b, N);
  heap(c, N);
  rt_printf("quick  %08x min %d max %d median %d\n", checksum(a, N), a[0], a[N - 1], a[N / 2]);
  rt_printf("insert %08x\n", checksum(b, N));
  rt_printf("heap   %08x\n", checksum(c, N));
  for (int i = 0; i < N; i++) {
    if (a[i] != b[i] || a[i] != c[i]) {
      rt_printf("mismatch at %d\n", i);
      return 1;
    }
  }
  return 0;
}
