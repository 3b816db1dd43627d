/* Plain RV32IM cross-check: CRC-32 (IEEE) bitwise and table-driven over generated data, and
 * the standard check value of "123456789". Exits with the low 7 bits of the last CRC so that
 * the exit status is compared too. */
#include "rt/rt.h"

static uint32_t table[256];
static uint8_t data[8192];

static uint32_t crc_bitwise(const uint8_t* p, uint32_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (uint32_t i = 0; i < n; i++) {
    c ^= p[i];
    for (int k = 0; k < 8; k++) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

static uint32_t crc_table(const uint8_t* p, uint32_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (uint32_t i = 0; i < n; i++) c = table[(c ^ p[i]) & 0xFF] ^ (c >> 8);
  return ~c;
}

int main(void) {
  for (uint32_t i = 0; i < 256; i++) {
    uint32_t c = i;
    for (int k = 0; k < 8; k++) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    table[i] = c;
  }
  const char* check = "123456789";
  rt_printf("check %08x\n", crc_table((const uint8_t*)check, 9));
  uint32_t s = 1;
  for (uint32_t i = 0; i < sizeof data; i++) {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    data[i] = (uint8_t)s;
  }
  uint32_t last = 0;
  for (uint32_t n = 1; n <= sizeof data; n *= 2) {
    uint32_t a = crc_bitwise(data, n), b = crc_table(data, n);
    rt_printf("n=%5u bitwise %08x table %08x%s\n", n, a, b, a == b ? "" : " MISMATCH");
    if (a != b) return 1;
    last = a;
  }
  return (int)(last & 0x7F);
}
