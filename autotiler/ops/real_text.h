// A float attribute in the words and comments of an op ("0.01", "inf").
#pragma once

#include <cmath>
#include <string>

#include "codegen/c_writer.h"

namespace at {

inline std::string real_text(float v) {
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  return strf("%g", double(v));
}

}  // namespace at
