#include "memory/l3_image.h"

namespace at::mem {

std::vector<uint8_t> l3_image(const Graph& g, const MemoryPlan& mp,
                              const std::vector<std::vector<int16_t>>& weights,
                              const std::vector<std::vector<int16_t>>& biases,
                              const std::vector<int16_t>& input) {
  std::vector<uint8_t> img(size_t(mp.l3_size), 0);
  auto put = [&](int64_t off, const std::vector<int16_t>& v) {
    if (off < 0) return;
    for (size_t i = 0; i < v.size() && size_t(off) + 2 * i + 1 < img.size(); ++i) {
      const uint16_t u = uint16_t(v[i]);
      img[size_t(off) + 2 * i] = uint8_t(u & 0xff);
      img[size_t(off) + 2 * i + 1] = uint8_t(u >> 8);
    }
  };
  for (size_t n = 0; n < g.nodes.size() && n < mp.l3.size(); ++n) {
    if (n < weights.size()) put(mp.l3[n].weights_offset, weights[n]);
    if (n < biases.size()) put(mp.l3[n].bias_offset, biases[n]);
  }
  put(mp.l3_input_offset, input);
  return img;
}

std::vector<uint8_t> l3_image_bytes(const Graph& g, const MemoryPlan& mp,
                                    const std::vector<std::vector<uint8_t>>& weights,
                                    const std::vector<std::vector<uint8_t>>& biases,
                                    const std::vector<uint8_t>& input) {
  std::vector<uint8_t> img(size_t(mp.l3_size), 0);
  auto put = [&](int64_t off, const std::vector<uint8_t>& v) {
    if (off < 0) return;
    for (size_t i = 0; i < v.size() && size_t(off) + i < img.size(); ++i)
      img[size_t(off) + i] = v[i];
  };
  for (size_t n = 0; n < g.nodes.size() && n < mp.l3.size(); ++n) {
    if (n < weights.size()) put(mp.l3[n].weights_offset, weights[n]);
    if (n < biases.size()) put(mp.l3[n].bias_offset, biases[n]);
  }
  put(mp.l3_input_offset, input);
  return img;
}

}  // namespace at::mem
