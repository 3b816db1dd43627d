#include "data/npy.h"

#include <cctype>
#include <cstring>
#include <fstream>
#include <type_traits>

#include "host_file.h"

namespace at::npy {
namespace {

struct TypeRow {
  Type type;
  const char* name;
  const char* descr;  // as written; reading also takes '<i1' and '<u1'
  int bytes;
};
constexpr TypeRow kTypes[] = {
    {Type::kFloat32, "float32", "<f4", 4}, {Type::kInt8, "int8", "|i1", 1},
    {Type::kUint8, "uint8", "|u1", 1},     {Type::kInt16, "int16", "<i2", 2},
    {Type::kInt32, "int32", "<i4", 4},
};

const TypeRow& row(Type t) {
  return kTypes[size_t(t)];
}

// The header's Python dict literal: {'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }
class HeaderParser {
 public:
  explicit HeaderParser(const std::string& s) : s_(s) {}

  bool parse(std::string* descr, bool* fortran, std::vector<int64_t>* shape, std::string* why) {
    bool has_descr = false, has_fortran = false, has_shape = false;
    skip();
    if (!eat('{')) return fail("the header is not a dict", why);
    for (;;) {
      skip();
      if (eat('}')) break;
      std::string key;
      if (!string(&key)) return fail("a key of the header is not a quoted string", why);
      skip();
      if (!eat(':')) return fail("':' expected after '" + key + "'", why);
      skip();
      if (key == "descr") {
        if (has_descr || !string(descr)) return fail("bad or repeated 'descr'", why);
        has_descr = true;
      } else if (key == "fortran_order") {
        if (has_fortran) return fail("repeated 'fortran_order'", why);
        if (word("False"))
          *fortran = false;
        else if (word("True"))
          *fortran = true;
        else
          return fail("'fortran_order' must be True or False", why);
        has_fortran = true;
      } else if (key == "shape") {
        if (has_shape || !tuple(shape)) return fail("bad or repeated 'shape'", why);
        has_shape = true;
      } else {
        return fail("unknown key '" + key + "' in the header", why);
      }
      skip();
      if (eat(',')) continue;
      skip();
      if (eat('}')) break;
      return fail("',' or '}' expected in the header", why);
    }
    skip();
    if (i_ != s_.size()) return fail("text after the header's dict", why);
    if (!has_descr || !has_fortran || !has_shape)
      return fail("the header needs 'descr', 'fortran_order' and 'shape'", why);
    return true;
  }

 private:
  static bool fail(const std::string& m, std::string* why) {
    *why = m;
    return false;
  }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t')) ++i_;
  }
  bool eat(char c) {
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  bool word(const char* w) {
    const size_t n = std::strlen(w);
    if (s_.compare(i_, n, w) != 0) return false;
    i_ += n;
    return true;
  }
  bool string(std::string* out) {
    if (i_ >= s_.size() || (s_[i_] != '\'' && s_[i_] != '"')) return false;
    const char q = s_[i_++];
    const size_t end = s_.find(q, i_);
    if (end == std::string::npos) return false;
    *out = s_.substr(i_, end - i_);
    i_ = end + 1;
    return true;
  }
  // (), (n,), (a, b), (a, b, ...), each a non-negative integer below 2^62.
  bool tuple(std::vector<int64_t>* out) {
    out->clear();
    if (!eat('(')) return false;
    skip();
    if (eat(')')) return true;
    for (;;) {
      if (i_ >= s_.size() || !std::isdigit(static_cast<unsigned char>(s_[i_]))) return false;
      int64_t v = 0;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) {
        if (v > ((int64_t(1) << 62) - 9) / 10) return false;  // v * 10 + 9 stays below 2^62
        v = v * 10 + (s_[i_++] - '0');
      }
      out->push_back(v);
      skip();
      if (eat(',')) {
        skip();
        if (eat(')')) return true;
        continue;
      }
      return eat(')') && out->size() > 1;  // (n) is not a tuple
    }
  }

  const std::string& s_;
  size_t i_ = 0;
};

template <typename T>
std::vector<T> values(const Array& a, Type t) {
  if (a.type != t) return {};
  std::vector<T> v(a.data.size() / sizeof(T));
  for (size_t k = 0; k < v.size(); ++k) {
    uint32_t u = 0;
    for (size_t b = 0; b < sizeof(T); ++b) u |= uint32_t(a.data[k * sizeof(T) + b]) << (8 * b);
    if constexpr (std::is_same_v<T, float>)
      std::memcpy(&v[k], &u, sizeof(float));
    else
      v[k] = T(typename std::make_unsigned<T>::type(u));
  }
  return v;
}

template <typename T>
Array make(Type t, std::vector<int64_t> shape, const std::vector<T>& v) {
  Array a;
  a.type = t;
  a.shape = std::move(shape);
  a.data.resize(v.size() * sizeof(T));
  for (size_t k = 0; k < v.size(); ++k) {
    uint32_t u = 0;
    if constexpr (std::is_same_v<T, float>)
      std::memcpy(&u, &v[k], sizeof(float));
    else
      u = uint32_t(typename std::make_unsigned<T>::type(v[k]));
    for (size_t b = 0; b < sizeof(T); ++b) a.data[k * sizeof(T) + b] = uint8_t(u >> (8 * b));
  }
  return a;
}

}  // namespace

const char* to_string(Type t) {
  return row(t).name;
}

int type_bytes(Type t) {
  return row(t).bytes;
}

int64_t Array::count() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

std::vector<float> Array::f32() const {
  return values<float>(*this, Type::kFloat32);
}
std::vector<int8_t> Array::i8() const {
  return values<int8_t>(*this, Type::kInt8);
}
std::vector<uint8_t> Array::u8() const {
  return values<uint8_t>(*this, Type::kUint8);
}
std::vector<int16_t> Array::i16() const {
  return values<int16_t>(*this, Type::kInt16);
}
std::vector<int32_t> Array::i32() const {
  return values<int32_t>(*this, Type::kInt32);
}

Array from_f32(std::vector<int64_t> shape, const std::vector<float>& v) {
  return make(Type::kFloat32, std::move(shape), v);
}
Array from_i8(std::vector<int64_t> shape, const std::vector<int8_t>& v) {
  return make(Type::kInt8, std::move(shape), v);
}
Array from_u8(std::vector<int64_t> shape, const std::vector<uint8_t>& v) {
  return make(Type::kUint8, std::move(shape), v);
}
Array from_i16(std::vector<int64_t> shape, const std::vector<int16_t>& v) {
  return make(Type::kInt16, std::move(shape), v);
}
Array from_i32(std::vector<int64_t> shape, const std::vector<int32_t>& v) {
  return make(Type::kInt32, std::move(shape), v);
}

bool decode(const std::vector<uint8_t>& b, const std::string& name, Array* out, std::string* err) {
  auto fail = [&](const std::string& m) {
    *err = name + ": error: " + m + "\n";
    return false;
  };
  static const uint8_t kMagic[6] = {0x93, 'N', 'U', 'M', 'P', 'Y'};
  if (b.size() < 10 || std::memcmp(b.data(), kMagic, 6) != 0)
    return fail("not a .npy file (no \\x93NUMPY magic)");
  const int major = b[6];
  size_t hlen = 0, start = 0;
  if (major == 1) {
    hlen = size_t(b[8]) | size_t(b[9]) << 8;
    start = 10;
  } else if (major == 2 || major == 3) {
    if (b.size() < 12) return fail("truncated .npy header");
    hlen = size_t(b[8]) | size_t(b[9]) << 8 | size_t(b[10]) << 16 | size_t(b[11]) << 24;
    start = 12;
  } else {
    return fail(".npy format version " + std::to_string(major) + "." + std::to_string(b[7]) +
                " (expected 1.0, 2.0 or 3.0)");
  }
  if (hlen > b.size() - start) return fail("truncated .npy header");
  const std::string header(b.begin() + long(start), b.begin() + long(start + hlen));
  for (char c : header)
    if (static_cast<unsigned char>(c) >= 0x7f || (c < 0x20 && c != '\n'))
      return fail("the .npy header is not ASCII text");
  std::string descr, why;
  bool fortran = false;
  std::vector<int64_t> shape;
  if (!HeaderParser(header).parse(&descr, &fortran, &shape, &why))
    return fail("bad .npy header: " + why);
  if (fortran) return fail("the array is in Fortran order (only C order is read)");
  const TypeRow* r = nullptr;
  for (const TypeRow& t : kTypes)
    if (descr == t.descr) r = &t;
  if (descr == "<i1") r = &row(Type::kInt8);
  if (descr == "<u1") r = &row(Type::kUint8);
  if (!r) {
    if (!descr.empty() && descr[0] == '>')
      return fail("the array is big-endian ('" + descr + "'); only little-endian is read");
    return fail("element type '" + descr +
                "' is not read (float32 '<f4', int8 '|i1', uint8 '|u1', int16 '<i2', int32 "
                "'<i4')");
  }
  Array a;
  a.type = r->type;
  a.shape = shape;
  int64_t n = 1;
  for (int64_t d : shape) {
    if (d != 0 && n > int64_t(kMaxFileBytes) / d) return fail("the array is too large");
    n *= d;
  }
  const size_t data = b.size() - start - hlen;
  const uint64_t want = uint64_t(n) * uint64_t(r->bytes);
  if (data != want)
    return fail("the data is " + std::to_string(data) +
                " bytes, the header's shape and type need " + std::to_string(want) +
                (data < want ? " (truncated)" : ""));
  a.data.assign(b.begin() + long(start + hlen), b.end());
  *out = std::move(a);
  return true;
}

std::vector<uint8_t> encode(const Array& a) {
  std::string h =
      std::string("{'descr': '") + row(a.type).descr + "', 'fortran_order': False, 'shape': (";
  for (size_t i = 0; i < a.shape.size(); ++i)
    h += std::to_string(a.shape[i]) + (a.shape.size() == 1 || i + 1 < a.shape.size() ? "," : "") +
         (i + 1 < a.shape.size() ? " " : "");
  h += "), }";
  const size_t total = (10 + h.size() + 1 + 63) / 64 * 64;
  h.append(total - 10 - h.size() - 1, ' ');
  h += '\n';
  std::vector<uint8_t> out(10 + h.size() + a.data.size());
  const uint8_t head[10] = {
      0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, uint8_t(h.size() & 0xff), uint8_t(h.size() >> 8)};
  std::memcpy(out.data(), head, 10);
  std::memcpy(out.data() + 10, h.data(), h.size());
  if (!a.data.empty()) std::memcpy(out.data() + 10 + h.size(), a.data.data(), a.data.size());
  return out;
}

bool read_file(const std::string& path, Array* out, std::string* err) {
  std::vector<uint8_t> bytes;
  std::string why;
  if (!gap8emu::read_input_file(path, kMaxFileBytes, &bytes, &why)) {
    *err = path + ": error: cannot read the .npy file: " + why + "\n";
    return false;
  }
  return decode(bytes, path, out, err);
}

bool write_file(const std::string& path, const Array& a, std::string* err) {
  const std::vector<uint8_t> b = encode(a);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
  f.close();
  if (!f) {
    *err = path + ": error: cannot write the .npy file\n";
    return false;
  }
  return true;
}

}  // namespace at::npy
