// What the window ops (conv, max_pool, avg_pool) share: the kernel, stride and padding
// attributes (square shorthand or pairs and quadruples), their checks, the output size
// (Op::out_h, Op::out_w) and the words the tables and comments use.
#pragma once

#include <climits>
#include <string>

#include "ops/common.h"
#include "ops/op.h"

namespace at {

// "3" for a square kernel, "3x1" otherwise.
inline std::string kernel_text(const Op& op) {
  return op.kh == op.kw ? std::to_string(op.kh) + "x" + std::to_string(op.kh)
                        : std::to_string(op.kh) + "x" + std::to_string(op.kw);
}
inline std::string stride_text(const Op& op) {
  return op.sh == op.sw ? std::to_string(op.sh)
                        : std::to_string(op.sh) + "x" + std::to_string(op.sw);
}
// "1" when every side has the same padding, else "[t, l, b, r]".
inline std::string pad_text(const Op& op) {
  if (op.pad_top == op.pad_left && op.pad_top == op.pad_bottom && op.pad_top == op.pad_right)
    return std::to_string(op.pad_top);
  return "[" + std::to_string(op.pad_top) + ", " + std::to_string(op.pad_left) + ", " +
         std::to_string(op.pad_bottom) + ", " + std::to_string(op.pad_right) + "]";
}
inline bool padded(const Op& op) {
  return op.pad_top || op.pad_left || op.pad_bottom || op.pad_right;
}

// Every side's padding is smaller than the kernel along its axis (ONNX requires it of
// pools; a conv's window would otherwise see only padding).
inline std::string check_window_pads(const Op& op, const char** key) {
  *key = "pad";
  const int p[4] = {op.pad_top, op.pad_left, op.pad_bottom, op.pad_right};
  for (int i = 0; i < 4; ++i) {
    const int k = i % 2 ? op.kw : op.kh;
    if (p[i] >= k)
      return "padding " + std::to_string(p[i]) + " must be smaller than the kernel size " +
             std::to_string(k);
  }
  return "";
}

// The output rows and columns of a window op over s, or a located error: the window does
// not fit the padded input. what: "kernel" or "pool window".
inline bool window_out(const Op& op, ShapeCtx& c, const Shape& s, const char* what, int* oh,
                       int* ow) {
  const int64_t ph = int64_t(s.h) + op.pad_top + op.pad_bottom;
  const int64_t pw = int64_t(s.w) + op.pad_left + op.pad_right;
  if (op.kh > ph || op.kw > pw) {
    std::string msg = std::string(what) + " " + num(op.kh) + "x" + num(op.kw) + " is larger than ";
    if (padded(op))
      msg += "the padded input " + num(ph) + "x" + num(pw) + " (" + to_string(s) + ", pad " +
             pad_text(op) + ")";
    else
      msg += std::string(what) == "kernel"
                 ? "the padded input " + num(ph) + "x" + num(pw) + " (" + to_string(s) + ", pad 0)"
                 : "its input " + to_string(s);
    return c.d->error(op.loc, msg);
  }
  const int64_t h = Op::window_dim(s.h, op.kh, op.sh, op.pad_top, op.pad_bottom, op.ceil_mode);
  const int64_t w = Op::window_dim(s.w, op.kw, op.sw, op.pad_left, op.pad_right, op.ceil_mode);
  if (h > INT32_MAX || w > INT32_MAX)
    return c.d->error(
        op.loc,
        std::string(what) == "kernel"
            ? "the conv output is " + num(h) + "x" + num(w) + ": larger than 32-bit sizes allow"
            : "the pool output is " + num(h) + "x" + num(w) + ": larger than 32-bit sizes allow");
  *oh = int(h);
  *ow = int(w);
  return true;
}

// The node kernel's general window (int8 conv and pool rows): rows k, stride, pad (top) and
// pad_bottom; columns kw, stride_w, pad_left, pad_right. row_span then gives each row tile
// its input rows and its own virtual padding.
inline void set_window(const Op& op, NodeKernel* nk) {
  nk->k = op.kh;
  nk->kw = op.kw;
  nk->stride = op.sh;
  nk->stride_w = op.sw;
  nk->pad = op.pad_top;
  nk->pad_bottom = op.pad_bottom;
  nk->pad_left = op.pad_left;
  nk->pad_right = op.pad_right;
}

// The node kernel's square window (k, stride, pad) is the op's only when op.square().
inline std::string window_note(const Op& op) {
  std::string s = " " + kernel_text(op) + "/" + stride_text(op);
  if (padded(op)) s += " pad " + pad_text(op);
  return s;
}

// The pooling bk_maxpool_q16 and bk_conv_q16 do: a square window, one stride, no padding,
// output sizes rounded down.
inline bool plain_pool(const Op& op) {
  return op.square() && !padded(op) && !op.ceil_mode;
}
inline std::string unsupported_pool(const Op& op) {
  return "op '" + std::string(to_string(op.kind)) + "' with window " + kernel_text(op) +
         ", stride " + stride_text(op) + ", pad " + pad_text(op) +
         (op.ceil_mode ? ", ceil_mode" : "") +
         " is not supported by the GAP8 code generator yet (it takes square windows, one "
         "stride, no padding)";
}

}  // namespace at
