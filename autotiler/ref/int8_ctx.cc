#include "ref/int8_ctx.h"

namespace at::ref::int8 {

bool is_unsigned(const Tensor& t) {
  return t.dtype == DType::kUint8;
}

double in_scale(const Op& op, const Int8Ctx& c, size_t k) {
  if (op.stage == Stage::kEpilogue) return out_scale(c);
  const Tensor* t = c.tensor(k);
  return t ? double(t->scale) : 0.0;
}

double out_scale(const Int8Ctx& c) {
  return double(c.out->scale);
}

Clamp out_clamp(const Int8Ctx& c) {
  return type_clamp(is_unsigned(*c.out));
}

std::vector<quant::Multiplier> channel_multipliers(const Int8Ctx& c, double s_in) {
  const std::vector<float>& sw = c.n.weights->scale;
  std::vector<quant::Multiplier> m(size_t(c.cout));
  for (int co = 0; co < c.cout; ++co) {
    const double w = double(sw.size() == 1 ? sw[0] : sw[size_t(co)]);
    m[size_t(co)] = quant::multiplier_shift((s_in * w) / out_scale(c));
  }
  return m;
}

}  // namespace at::ref::int8
