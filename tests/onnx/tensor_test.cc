// TensorProto values: inline and raw data, the supported element types, size checks, and
// the .pb files of the conformance suite.
#include "front/onnx/tensor.h"

#include <gtest/gtest.h>
#include <onnx/onnx_pb.h>

#include <filesystem>
#include <fstream>

#include "model_builder.h"

namespace at::onnx_in {
namespace {

TEST(OnnxTensor, InlineAndRawData) {
  Dense d;
  std::string why;
  ASSERT_TRUE(from_proto(onnx_test::float_tensor("a", {2, 2}, {1, 2, 3, 4}), &d, &why)) << why;
  EXPECT_EQ(d.dims, (std::vector<int64_t>{2, 2}));
  EXPECT_EQ(d.f, (std::vector<float>{1, 2, 3, 4}));
  onnx::TensorProto raw;
  raw.set_data_type(onnx::TensorProto::INT32);
  raw.add_dims(2);
  const int32_t v[2] = {-7, 9};
  raw.set_raw_data(std::string(reinterpret_cast<const char*>(v), sizeof v));
  ASSERT_TRUE(from_proto(raw, &d, &why)) << why;
  EXPECT_FALSE(d.is_float);
  EXPECT_EQ(d.i, (std::vector<int64_t>{-7, 9}));
  // A scalar holds one value.
  ASSERT_TRUE(from_proto(onnx_test::int64_tensor("s", {}, {5}), &d, &why)) << why;
  EXPECT_EQ(d.count(), 1);
}

TEST(OnnxTensor, BadTensors) {
  Dense d;
  std::string why;
  EXPECT_FALSE(from_proto(onnx_test::float_tensor("a", {3}, {1, 2}), &d, &why));
  EXPECT_EQ(why, "holds 2 values where dims [3] need 3");
  EXPECT_FALSE(from_proto(onnx_test::float_tensor("a", {-1}, {}), &d, &why));
  EXPECT_EQ(why, "dims [-1] are negative or hold more than 2^28 elements");
  EXPECT_FALSE(from_proto(onnx_test::float_tensor("a", {1 << 20, 1 << 20}, {}), &d, &why));
  onnx::TensorProto ext = onnx_test::float_tensor("a", {1}, {1});
  ext.set_data_location(onnx::TensorProto::EXTERNAL);
  EXPECT_FALSE(from_proto(ext, &d, &why));
  EXPECT_EQ(why, "external tensor data is not supported (the model must hold its weights)");
  onnx::TensorProto str;
  str.set_data_type(onnx::TensorProto::STRING);
  EXPECT_FALSE(from_proto(str, &d, &why));
  EXPECT_EQ(why, "element type STRING is not supported (FLOAT, INT64, INT32, BOOL)");
}

TEST(OnnxTensor, PbFiles) {
  const std::string dir = testing::TempDir();
  const std::string good = dir + "/t.pb", bad = dir + "/bad.pb", empty = dir + "/empty.pb";
  {
    std::ofstream(good, std::ios::binary)
        << onnx_test::float_tensor("x", {1, 2}, {0.5f, -1}).SerializeAsString();
    std::ofstream(bad, std::ios::binary) << "\xff\xff\xff";
    std::ofstream{empty};
  }
  Dense d;
  std::string err;
  ASSERT_TRUE(read_tensor_file(good, &d, &err)) << err;
  EXPECT_EQ(d.f, (std::vector<float>{0.5f, -1}));
  EXPECT_FALSE(read_tensor_file(bad, &d, &err));
  EXPECT_EQ(err,
            bad + ": error: not an ONNX TensorProto file (empty, truncated or another format)\n");
  EXPECT_FALSE(read_tensor_file(empty, &d, &err));
  EXPECT_FALSE(read_tensor_file(dir + "/none.pb", &d, &err));
  EXPECT_EQ(err, dir + "/none.pb: error: cannot open\n");
  // The conformance suite's files, when installed.
  const std::string suite = std::string(AT_ONNX_TESTDATA) + "/test_relu/test_data_set_0/input_0.pb";
  if (std::filesystem::exists(suite)) {
    ASSERT_TRUE(read_tensor_file(suite, &d, &err)) << err;
    EXPECT_EQ(d.dims, (std::vector<int64_t>{3, 4, 5}));
  }
  for (const std::string& p : {good, bad, empty}) std::filesystem::remove(p);
}

}  // namespace
}  // namespace at::onnx_in
