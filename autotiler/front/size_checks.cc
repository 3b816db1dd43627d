#include "front/size_checks.h"

#include <climits>

namespace at {

namespace {
constexpr int64_t kMaxBytes = 0xFFFFFFFFll;  // a buffer must be addressable with 32 bits
}  // namespace

int64_t sat_mul(int64_t a, int64_t b) {
  if (a != 0 && b > INT64_MAX / a) return INT64_MAX;
  return a * b;
}

int64_t sat_elems(const Shape& s) {
  return sat_mul(sat_mul(s.c, s.h), s.w);
}

bool check_bytes(Diag* d, const Loc& loc, const std::string& what, int64_t n_elems,
                 const std::string& dims) {
  const int64_t bytes = sat_mul(n_elems, 2);
  if (bytes <= kMaxBytes) return true;
  return d->error(loc,
                  dims + " int16 for " + what + ": " +
                      (bytes == INT64_MAX ? std::string("more than 2^63") : std::to_string(bytes)) +
                      " bytes, more than a 32-bit address space holds");
}

}  // namespace at
