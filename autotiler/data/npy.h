// NumPy's .npy files (format versions 1.0, 2.0 and 3.0), read strictly and written in version
// 1.0: little-endian, C order, element types float32, int8, uint8, int16 and int32. The
// graph's float and integer parameters, ref's --input and --save tensors, the calibration
// tensors. Anything else (big-endian, Fortran order, another type, a bad or truncated
// header, data of the wrong size) is an error that names the file and what is wrong.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace at::npy {

enum class Type { kFloat32, kInt8, kUint8, kInt16, kInt32 };
const char* to_string(Type t);  // "float32", "int8", ...
int type_bytes(Type t);

struct Array {
  Type type = Type::kFloat32;
  std::vector<int64_t> shape;  // () for a scalar
  std::vector<uint8_t> data;   // the values, little-endian, C order
  int64_t count() const;       // the product of shape (1 for a scalar)

  // The values of an array of that type (empty for another type).
  std::vector<float> f32() const;
  std::vector<int8_t> i8() const;
  std::vector<uint8_t> u8() const;
  std::vector<int16_t> i16() const;
  std::vector<int32_t> i32() const;
};

Array from_f32(std::vector<int64_t> shape, const std::vector<float>& v);
Array from_i8(std::vector<int64_t> shape, const std::vector<int8_t>& v);
Array from_u8(std::vector<int64_t> shape, const std::vector<uint8_t>& v);
Array from_i16(std::vector<int64_t> shape, const std::vector<int16_t>& v);
Array from_i32(std::vector<int64_t> shape, const std::vector<int32_t>& v);

// Parses the bytes of a .npy file; name goes into the messages ("NAME: error: ...").
bool decode(const std::vector<uint8_t>& bytes, const std::string& name, Array* out,
            std::string* err);
// The bytes of a version 1.0 file, header padded to a multiple of 64 bytes.
std::vector<uint8_t> encode(const Array& a);

constexpr size_t kMaxFileBytes = size_t(1) << 30;
// A regular file of at most kMaxFileBytes (the project's bounded reader).
bool read_file(const std::string& path, Array* out, std::string* err);
bool write_file(const std::string& path, const Array& a, std::string* err);

}  // namespace at::npy
