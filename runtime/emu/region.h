// Memory storage: a zero-filled buffer and a region (bytes plus the decode cache of the
// code in it), shared by the memory devices (l2.h, l1_tcdm.h, fc_tcdm.h).
#ifndef GAP8EMU_REGION_H
#define GAP8EMU_REGION_H

#include <cstdint>
#include <cstdlib>
#include <memory>

#include "isa.h"

namespace gap8emu {

// A zero-filled array from calloc: large memories cost nothing until touched.
template <typename T>
class ZeroBuf {
 public:
  void reset(size_t n) {
    p_.reset(n ? static_cast<T*>(std::calloc(n, sizeof(T))) : nullptr);
    n_ = p_ ? n : 0;
  }
  T* data() { return p_.get(); }
  const T* data() const { return p_.get(); }
  size_t size() const { return n_; }
  T& operator[](size_t i) { return p_.get()[i]; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> p_;
  size_t n_ = 0;
};

struct Region {
  uint32_t base = 0, size = 0;
  ZeroBuf<uint8_t> mem;
  ZeroBuf<Decoded> dec;                        // one per halfword
  uint32_t code_lo = 0xffffffff, code_hi = 0;  // decoded offsets, for invalidation
  // Called before a write destroys decoded instructions (cores running ahead may have run
  // them: machine.cc).
  void (*on_code_write)(void*) = nullptr;
  void* owner = nullptr;
  bool in_code(uint32_t off, uint32_t len) const {
    return off < code_hi && off + len + 2 > code_lo;
  }
  void invalidate(uint32_t off, uint32_t len) {
    if (!in_code(off, len)) return;
    uint32_t a = off >= 2 ? (off - 2) >> 1 : 0;
    uint32_t b = (off + len - 1) >> 1;
    bool told = false;
    for (uint32_t i = a; i <= b && i < dec.size(); ++i) {
      if (dec[i].op == OP_INVALID) continue;
      if (!told && on_code_write) on_code_write(owner);
      told = true;
      dec[i].op = OP_INVALID;
    }
  }
};

}  // namespace gap8emu

#endif  // GAP8EMU_REGION_H
