// The .npy reader and writer: round trips of every type and shape, the bytes NumPy writes,
// and a clear error for every malformed file.
#include "data/npy.h"

#include <gtest/gtest.h>

#include <random>

namespace at::npy {
namespace {

std::vector<uint8_t> bytes_of(const std::string& header, const std::vector<uint8_t>& data,
                              int major = 1) {
  std::vector<uint8_t> b = {0x93, 'N', 'U', 'M', 'P', 'Y', uint8_t(major), 0};
  const size_t n = header.size();
  b.push_back(uint8_t(n & 0xff));
  b.push_back(uint8_t(n >> 8));
  if (major >= 2) {
    b.push_back(uint8_t(n >> 16));
    b.push_back(uint8_t(n >> 24));
  }
  b.insert(b.end(), header.begin(), header.end());
  b.insert(b.end(), data.begin(), data.end());
  return b;
}

// A header as NumPy pads it: to a multiple of 64 bytes with the magic, ending in '\n'.
std::string numpy_header(const std::string& dict) {
  std::string h = dict;
  while ((10 + h.size() + 1) % 64) h += ' ';
  return h + '\n';
}

TEST(Npy, ReadsWhatNumpyWrites) {
  // np.save(f, np.array([[1.5, -2], [3, 4]], dtype=np.float32))
  const std::vector<uint8_t> data = {0, 0, 0xc0, 0x3f, 0, 0, 0,    0xc0,
                                     0, 0, 0x40, 0x40, 0, 0, 0x80, 0x40};
  Array a;
  std::string err;
  ASSERT_TRUE(decode(
      bytes_of(numpy_header("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2), }"), data),
      "a.npy", &a, &err))
      << err;
  EXPECT_EQ(a.type, Type::kFloat32);
  EXPECT_EQ(a.shape, (std::vector<int64_t>{2, 2}));
  EXPECT_EQ(a.f32(), (std::vector<float>{1.5f, -2.f, 3.f, 4.f}));
  EXPECT_TRUE(a.i8().empty());
  // Our writer gives the same bytes.
  EXPECT_EQ(
      encode(a),
      bytes_of(numpy_header("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2), }"), data));
  // A scalar, a 1-D array (the trailing comma), key order free, version 2.0.
  ASSERT_TRUE(decode(bytes_of("{'shape': (), 'fortran_order': False, 'descr': '<i4'}\n",
                              {0xff, 0xff, 0xff, 0xff}, 2),
                     "s.npy", &a, &err))
      << err;
  EXPECT_EQ(a.shape.size(), 0u);
  EXPECT_EQ(a.i32(), (std::vector<int32_t>{-1}));
  ASSERT_TRUE(decode(bytes_of(numpy_header("{'descr': '|i1', 'fortran_order': False, "
                                           "'shape': (3,), }"),
                              {1, 0xfe, 3}),
                     "v.npy", &a, &err))
      << err;
  EXPECT_EQ(a.i8(), (std::vector<int8_t>{1, -2, 3}));
  EXPECT_EQ(encode(a),
            bytes_of(numpy_header("{'descr': '|i1', 'fortran_order': False, 'shape': (3,), }"),
                     {1, 0xfe, 3}));
}

TEST(Npy, RoundTripsEveryTypeAndShape) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<int64_t> shape(size_t(rng() % 5));
    int64_t n = 1;
    for (int64_t& d : shape) n *= (d = int64_t(rng() % 4));
    const Type t = Type(rng() % 5);
    Array a;
    switch (t) {
      case Type::kFloat32: {
        std::vector<float> v(static_cast<size_t>(n));
        for (float& x : v) x = std::uniform_real_distribution<float>(-1e6f, 1e6f)(rng);
        a = from_f32(shape, v);
        break;
      }
      case Type::kInt8:
        a = from_i8(shape, std::vector<int8_t>(size_t(n), int8_t(rng())));
        break;
      case Type::kUint8:
        a = from_u8(shape, std::vector<uint8_t>(size_t(n), uint8_t(rng())));
        break;
      case Type::kInt16:
        a = from_i16(shape, std::vector<int16_t>(size_t(n), int16_t(rng())));
        break;
      case Type::kInt32:
        a = from_i32(shape, std::vector<int32_t>(size_t(n), int32_t(rng())));
        break;
    }
    const std::vector<uint8_t> b = encode(a);
    ASSERT_EQ((b.size() - a.data.size()) % 64, 0u);
    Array r;
    std::string err;
    ASSERT_TRUE(decode(b, "r.npy", &r, &err)) << err;
    EXPECT_EQ(r.type, a.type);
    EXPECT_EQ(r.shape, a.shape);
    EXPECT_EQ(r.data, a.data);
    EXPECT_EQ(r.count(), n);
  }
}

TEST(Npy, MalformedFilesAreClearErrors) {
  const std::string ok = "{'descr': '<f4', 'fortran_order': False, 'shape': (2,), }\n";
  const std::vector<uint8_t> d8(8, 0);
  struct Case {
    std::vector<uint8_t> bytes;
    const char* msg;
  } cases[] = {
      {{'P', '5', '\n'}, "not a .npy file"},
      {bytes_of(ok, d8, 4), "format version 4.0"},
      {bytes_of(ok, {0, 0, 0}), "(truncated)"},
      {bytes_of(ok, std::vector<uint8_t>(9, 0)), "the data is 9 bytes"},
      {bytes_of("{'descr': '>f4', 'fortran_order': False, 'shape': (2,), }\n", d8), "big-endian"},
      {bytes_of("{'descr': '<f4', 'fortran_order': True, 'shape': (2,), }\n", d8), "Fortran order"},
      {bytes_of("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }\n", d8),
       "element type '<f8'"},
      {bytes_of("{'descr': '<f4', 'shape': (2,), }\n", d8), "needs 'descr'"},
      {bytes_of("{'descr': '<f4', 'fortran_order': False, 'shape': (2), }\n", d8),
       "bad or repeated 'shape'"},
      {bytes_of("{'descr': '<f4', 'fortran_order': False, 'shape': (-2,), }\n", d8),
       "bad or repeated 'shape'"},
      {bytes_of("{'descr': '<f4', 'fortran_order': False, 'shape': (2,), 'x': 1}\n", d8),
       "unknown key 'x'"},
      {bytes_of("['descr']\n", d8), "not a dict"},
      {bytes_of("{'descr': '<f4', 'fortran_order': False, 'shape': (2,)} junk\n", d8),
       "text after"},
      {bytes_of("{'descr': '<f4', 'fortran_order': False, 'shape': (99999999999999999999,)}\n", d8),
       "bad or repeated 'shape'"},
  };
  for (const Case& c : cases) {
    Array a;
    std::string err;
    EXPECT_FALSE(decode(c.bytes, "x.npy", &a, &err)) << c.msg;
    EXPECT_NE(err.find("x.npy: error: "), std::string::npos) << err;
    EXPECT_NE(err.find(c.msg), std::string::npos) << err;
  }
  // A truncated header length.
  std::vector<uint8_t> b = bytes_of(ok, d8);
  b.resize(20);
  Array a;
  std::string err;
  EXPECT_FALSE(decode(b, "x.npy", &a, &err));
  EXPECT_NE(err.find("truncated .npy header"), std::string::npos) << err;
}

TEST(Npy, FilesRoundTrip) {
  const std::string path = testing::TempDir() + "/npy_test.npy";
  std::string err;
  ASSERT_TRUE(write_file(path, from_i16({2, 1}, {-3, 7}), &err)) << err;
  Array a;
  ASSERT_TRUE(read_file(path, &a, &err)) << err;
  EXPECT_EQ(a.i16(), (std::vector<int16_t>{-3, 7}));
  EXPECT_FALSE(read_file(path + ".missing", &a, &err));
  EXPECT_NE(err.find("cannot read the .npy file"), std::string::npos) << err;
}

}  // namespace
}  // namespace at::npy
