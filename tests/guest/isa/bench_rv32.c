/* Single-core RV32IM workload for the speed benchmark (docs/bench-emulator.md): CRC-32,
 * insertion sort, integer matrix multiply, repeated; prints a checksum with write(2). */
#include "tst.h"

#define N 64
static uint32_t data[1024];
static int32_t ma[N * N], mb[N * N], mc[N * N];

static uint32_t crc32(const uint8_t* p, uint32_t n, uint32_t crc) {
  crc = ~crc;
  for (uint32_t i = 0; i < n; i++) {
    crc ^= p[i];
    for (int k = 0; k < 8; k++) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1)));
  }
  return ~crc;
}

static void sort(uint32_t* a, int n) {
  for (int i = 1; i < n; i++) {
    uint32_t v = a[i];
    int j = i - 1;
    while (j >= 0 && a[j] > v) a[j + 1] = a[j], j--;
    a[j + 1] = v;
  }
}

int main(void) {
  uint32_t seed = 12345, sum = 0;
  for (int rep = 0; rep < 20; rep++) {
    for (int i = 0; i < 1024; i++) data[i] = seed = seed * 1103515245u + 12345u;
    sum ^= crc32((const uint8_t*)data, sizeof data, sum);
    sort(data, 512);
    sum += data[rep];
    for (int i = 0; i < N * N; i++) ma[i] = (int32_t)(data[i & 1023] & 0xff), mb[i] = i % 7 - 3;
    for (int i = 0; i < N; i++)
      for (int j = 0; j < N; j++) {
        int32_t acc = 0;
        for (int k = 0; k < N; k++) acc += ma[i * N + k] * mb[k * N + j];
        mc[i * N + j] = acc;
      }
    sum += (uint32_t)mc[rep * 65];
  }
  tst_puts("checksum ");
  tst_hex(sum);
  tst_puts("\n");
  return 0;
}
