/* Plain RV32IM cross-check: integer matrix multiply (naive and blocked), 64-bit products
 * through mulh, divisions and remainders of signed and unsigned values. */
#include "rt/rt.h"

#define N 48

static int32_t A[N][N], B[N][N], C[N][N], D[N][N];

int main(void) {
  uint32_t s = 7;
  for (int i = 0; i < N; i++) {
    for (int j = 0; j < N; j++) {
      s = s * 1103515245u + 12345u;
      A[i][j] = (int32_t)((s >> 16) & 0x7FF) - 1024;
      s = s * 1103515245u + 12345u;
      B[i][j] = (int32_t)((s >> 16) & 0x7FF) - 1024;
    }
  }
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) {
      int32_t acc = 0;
      for (int k = 0; k < N; k++) acc += A[i][k] * B[k][j];
      C[i][j] = acc;
    }
  for (int ii = 0; ii < N; ii += 16)
    for (int kk = 0; kk < N; kk += 16)
      for (int i = ii; i < ii + 16; i++)
        for (int k = kk; k < kk + 16; k++) {
          int32_t a = A[i][k];
          for (int j = 0; j < N; j++) D[i][j] += a * B[k][j];
        }
  int64_t trace = 0;
  uint32_t h = 0;
  for (int i = 0; i < N; i++) {
    trace += (int64_t)C[i][i] * C[N - 1 - i][i];
    for (int j = 0; j < N; j++) {
      if (C[i][j] != D[i][j]) {
        rt_printf("mismatch %d %d\n", i, j);
        return 1;
      }
      h = h * 31u + (uint32_t)C[i][j];
    }
  }
  rt_printf("hash %08x trace %lld\n", h, (long long)trace);
  int32_t q = 0;
  uint32_t r = 0;
  for (int i = 1; i < N; i++) {
    q += C[i][0] / (A[i][1] | 1);
    r += (uint32_t)C[0][i] % ((uint32_t)B[i][0] | 1u);
  }
  rt_printf("div %d rem %u c00 %d cNN %d\n", q, r, C[0][0], C[N - 1][N - 1]);
  return 0;
}
