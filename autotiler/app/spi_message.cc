#include "app/spi_message.h"

namespace at::app {

void encode_spi_message(const SpiMessage& m, uint8_t out[kSpiMessageBytes]) {
  const uint16_t w[3] = {m.seq, uint16_t(m.steering), uint16_t(m.collision)};
  out[0] = 'D';
  out[1] = 'N';
  for (int i = 0; i < 3; ++i) {
    out[2 + 2 * i] = uint8_t(w[i] & 0xff);
    out[3 + 2 * i] = uint8_t(w[i] >> 8);
  }
  for (int i = 0; i < 4; ++i) out[8 + i] = uint8_t(m.infer >> (8 * i));
}

bool decode_spi_messages(const std::vector<uint8_t>& bytes, std::vector<SpiMessage>* out) {
  if (bytes.size() % kSpiMessageBytes) return false;
  for (size_t p = 0; p < bytes.size(); p += kSpiMessageBytes) {
    const uint8_t* b = &bytes[p];
    if (b[0] != 'D' || b[1] != 'N') return false;
    auto u16 = [&](int i) { return uint16_t(b[i] | (b[i + 1] << 8)); };
    SpiMessage m;
    m.seq = u16(2);
    m.steering = int16_t(u16(4));
    m.collision = int16_t(u16(6));
    m.infer = uint32_t(u16(8)) | uint32_t(u16(10)) << 16;
    out->push_back(m);
  }
  return true;
}

}  // namespace at::app
