// Power-of-two Q formats for the fixed16 scheme (docs/arithmetic.md, fixed point): the
// number of fractional bits that covers a calibrated range in int16.
#pragma once

namespace at::quant {

// The largest frac in 0..15 with round(r * 2^frac) <= 32767, so values up to r do not
// saturate; 15 for r == 0, 0 when even frac 0 saturates (r > 32767.5).
int frac_for_range(double r);

}  // namespace at::quant
