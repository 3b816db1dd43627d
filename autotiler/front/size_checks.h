// Sizes a graph may not exceed: every buffer must be addressable with 32 bits. Counts
// saturate at INT64_MAX instead of overflowing, so a huge graph gets an error, not a wrap.
#pragma once

#include <cstdint>
#include <string>

#include "front/diag.h"
#include "ir/graph.h"

namespace at {

// a * b, saturating at INT64_MAX (operands are non-negative).
int64_t sat_mul(int64_t a, int64_t b);
int64_t sat_elems(const Shape& s);

// Reports "<dims> int16 for <what>: N bytes, more than a 32-bit address space holds" when
// n_elems int16 values do not fit.
bool check_bytes(Diag* d, const Loc& loc, const std::string& what, int64_t n_elems,
                 const std::string& dims);

}  // namespace at
