#include "tiling/node_kernel.h"

#include <algorithm>

namespace at {

RowSpan row_span(const NodeKernel& nk, int o0, int o1) {
  RowSpan r;
  // Final output rows -> conv (pre-pool) rows.
  int c0 = o0, c1 = o1;
  if (nk.pool_k > 0) {
    c0 = o0 * nk.pool_stride;
    c1 = (o1 - 1) * nk.pool_stride + nk.pool_k;
  }
  r.conv_rows = c1 - c0;
  // Conv rows -> input rows, with virtual zero rows where the window leaves the map.
  const int y0 = c0 * nk.stride - nk.pad;
  const int y1 = (c1 - 1) * nk.stride - nk.pad + nk.k;  // exclusive
  r.in_y0 = std::max(0, y0);
  const int end = std::min(nk.in.h, y1);
  r.in_rows = end - r.in_y0;
  r.pad_top = r.in_y0 - y0;
  r.pad_bottom = y1 - end;
  return r;
}

}  // namespace at
