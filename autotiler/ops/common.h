// Small helpers the op files share.
#pragma once

#include <cstdint>
#include <string>

#include "front/size_checks.h"

namespace at {

inline std::string num(int64_t v) {
  return std::to_string(v);
}

// Sets *why and returns false, for OpDef::check_kernel.
inline bool fail(std::string* why, const std::string& msg) {
  *why = msg;
  return false;
}

}  // namespace at
