// The message the DroNet application sends to the drone's MCU over SPI after each frame:
// 12 bytes, little-endian: 'D' 'N' (a sync mark), the frame's sequence number (uint16),
// steering (int16) and collision logit (int16), raw fixed point as the network gives them,
// and the frame's inference time (uint32, the FC timer from "frame in L2" to the outputs:
// FC cycles on GAP8, nanoseconds on the host) as telemetry. The loop prints nothing per
// frame, so the rate measured on the emulator is the application's own.
// The generated main loop (app_main_emit.h) writes it; the emulator's SPI device records it
// and this decoder reads that record back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace at::app {

constexpr size_t kSpiMessageBytes = 12;

struct SpiMessage {
  uint16_t seq = 0;
  int16_t steering = 0, collision = 0;
  uint32_t infer = 0;  // FC timer ticks of the inference
};

void encode_spi_message(const SpiMessage& m, uint8_t out[kSpiMessageBytes]);
// Splits a byte stream into messages; false at a bad sync mark or a trailing partial message.
bool decode_spi_messages(const std::vector<uint8_t>& bytes, std::vector<SpiMessage>* out);

}  // namespace at::app
