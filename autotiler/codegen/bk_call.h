// The binding of a node to its basic kernel (bk/bk.h), written once per op: a list of the
// argument struct's fields, each with the C expression the emitted node function assigns
// and the value the tiler sizes the kernel's scratch with (bk_*_buffer_size, in process).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace at {

struct BkArg {
  const char* field;
  std::string c;         // C expression in the node function (a step's values)
  int64_t value = 0;     // the largest tile's value, for the in-process sizing call
  bool pointer = false;  // a buffer: only in the emitted C
};

// One field of the argument struct S, set from an int64_t.
template <typename S>
struct BkField {
  const char* name;
  void (*set)(S* a, int64_t v);
};
#define AT_BK_FIELD(S, f)                                       \
  BkField<S> {                                                  \
#f, [](S * s_, int64_t v_) { s_->f = decltype(s_->f)(v_); } \
  }

// The struct the in-process call sees: every non-pointer argument's value.
template <typename S>
S bk_struct(const std::vector<BkArg>& args, const std::vector<BkField<S>>& fields);

// The in-process scratch size of a kernel: size_fn (bk_*_buffer_size) of bk_struct(args).
template <typename S>
uint32_t bk_buffer_size(const std::vector<BkArg>& args, const std::vector<BkField<S>>& fields,
                        uint32_t (*size_fn)(const S*)) {
  const S s = bk_struct(args, fields);
  return size_fn(&s);
}

template <typename S>
S bk_struct(const std::vector<BkArg>& args, const std::vector<BkField<S>>& fields) {
  S s = {};
  for (const BkArg& a : args) {
    if (a.pointer) continue;
    for (const BkField<S>& f : fields)
      if (std::string(f.name) == a.field) f.set(&s, a.value);
  }
  return s;
}

}  // namespace at
