// Reading and checking ONNX models: files that are not models, and graphs that are
// inconsistent, get a located error, never a crash.
#include "front/onnx/model.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "front/onnx/convert.h"
#include "model_builder.h"

namespace at::onnx_in {
namespace {

using onnx_test::ModelBuilder;

std::string check(const ModelBuilder& b) {
  const std::string bytes = b.bytes();
  Net net;
  std::string err;
  if (!read_model_bytes(bytes.data(), bytes.size(), "m.onnx", &net, &err)) return err;
  OnnxDiag d("m.onnx");
  Layers ls;
  convert(net, &ls, &d);
  return d.str();
}

// A valid one-node model: y = Relu(x).
ModelBuilder relu_model(int opset = 13) {
  ModelBuilder b(opset);
  b.input("x", {1, 2, 3, 3});
  b.node("Relu", {"x"}, {"y"});
  b.output("y");
  return b;
}

TEST(OnnxModel, ValidModelPasses) {
  EXPECT_EQ(check(relu_model()), "");
}

TEST(OnnxModel, NotOnnxEmptyTruncatedOrMissing) {
  Net net;
  std::string err;
  EXPECT_FALSE(read_model_bytes("", 0, "m.onnx", &net, &err));
  EXPECT_EQ(err, "m.onnx: error: empty file, not an ONNX model\n");
  const std::string text = "name: not a model\n";
  EXPECT_FALSE(read_model_bytes(text.data(), text.size(), "m.onnx", &net, &err));
  EXPECT_NE(err.find("m.onnx: error: not an ONNX model"), std::string::npos) << err;
  const std::string full = relu_model().bytes();
  for (size_t cut : {size_t(1), full.size() / 3, full.size() - 1}) {
    EXPECT_FALSE(read_model_bytes(full.data(), cut, "m.onnx", &net, &err)) << cut;
    EXPECT_EQ(err.rfind("m.onnx: ", 0), 0u) << err;
  }
  EXPECT_FALSE(read_model("no/such/model.onnx", &net, &err));
  EXPECT_EQ(err, "no/such/model.onnx: error: cannot open\n");
  EXPECT_FALSE(read_model("/", &net, &err));
  EXPECT_NE(err.find("not a regular file"), std::string::npos) << err;
}

TEST(OnnxModel, HugeFileIsRefusedBeforeReading) {
  const std::string path = testing::TempDir() + "/huge.onnx";
  { std::ofstream f(path); }
  // A sparse file: no disk space used.
  ASSERT_EQ(::truncate(path.c_str(), off_t(kMaxModelBytes) + 1), 0);
  Net net;
  std::string err;
  EXPECT_FALSE(read_model(path, &net, &err));
  EXPECT_NE(err.find(": error: larger than"), std::string::npos) << err;
  std::filesystem::remove(path);
}

TEST(OnnxModel, OpsetOutOfRange) {
  EXPECT_EQ(check(relu_model(8)),
            "m.onnx: error: opset 8 of the default domain; opsets 9 to 17 are supported\n");
  EXPECT_EQ(check(relu_model(18)),
            "m.onnx: error: opset 18 of the default domain; opsets 9 to 17 are supported\n");
}

TEST(OnnxModel, InputsMustBeOneFloatTensorOfBatchOne) {
  ModelBuilder two = relu_model();
  two.input("z", {1, 2, 3, 3});
  EXPECT_EQ(check(two),
            "m.onnx: input 'z': error: a second graph input (the first is 'x'); the importer "
            "takes models with one input\n");
  // An initializer listed among the inputs is a default value, not an input.
  ModelBuilder with_init = relu_model();
  with_init.input("w", {2});
  with_init.init("w", {2}, {1, 2});
  EXPECT_EQ(check(with_init), "");
  ModelBuilder batch(13);
  batch.input("x", {2, 2, 3, 3});
  batch.node("Relu", {"x"}, {"y"});
  batch.output("y");
  EXPECT_EQ(check(batch),
            "m.onnx: input 'x': error: has batch 2 (shape [2,2,3,3]); batch must be 1\n");
  ModelBuilder ints(13);
  ints.input("x", {1, 2}, onnx::TensorProto::INT64);
  ints.node("Relu", {"x"}, {"y"});
  ints.output("y");
  EXPECT_EQ(check(ints),
            "m.onnx: input 'x': error: has element type INT64; only FLOAT (float32) is "
            "supported\n");
  ModelBuilder sym = relu_model();
  sym.model()
      .mutable_graph()
      ->mutable_input(0)
      ->mutable_type()
      ->mutable_tensor_type()
      ->mutable_shape()
      ->mutable_dim(0)
      ->set_dim_param("N");
  EXPECT_EQ(check(sym),
            "m.onnx: input 'x': error: has a symbolic dimension 'N'; the importer needs a fixed "
            "shape (batch 1)\n");
}

TEST(OnnxModel, MissingInitializerAndUndefinedTensors) {
  ModelBuilder b(13);
  b.input("x", {1, 2, 4, 4});
  b.node("Conv", {"x", "w"}, {"y"}, "conv1");
  b.output("y");
  EXPECT_EQ(check(b),
            "m.onnx: node 'conv1' (Conv, opset 13): error: input 'w' is not defined: no "
            "initializer, graph input or node output has this name\n");
}

TEST(OnnxModel, CycleIsFound) {
  ModelBuilder b(13);
  b.input("x", {1, 2, 4, 4});
  b.node("Add", {"x", "b"}, {"a"}, "first");
  b.node("Relu", {"a"}, {"b"}, "second");
  b.node("Relu", {"b"}, {"y"}, "after");
  b.output("y");
  const std::string e = check(b);
  EXPECT_TRUE(e == "m.onnx: node 'first' (Add, opset 13): error: the graph has a cycle through "
                   "this node (one of its inputs depends on its own output)\n" ||
              e == "m.onnx: node 'second' (Relu, opset 13): error: the graph has a cycle "
                   "through this node (one of its inputs depends on its own output)\n")
      << e;
}

TEST(OnnxModel, DeclaredOutputShapeMustMatchTheInferredOne) {
  ModelBuilder b = relu_model();
  onnx::TensorShapeProto* s = b.model()
                                  .mutable_graph()
                                  ->mutable_output(0)
                                  ->mutable_type()
                                  ->mutable_tensor_type()
                                  ->mutable_shape();
  for (int64_t d : {1, 2, 3, 3}) s->add_dim()->set_dim_value(d);
  EXPECT_EQ(check(b), "");
  s->mutable_dim(3)->set_dim_value(4);
  EXPECT_EQ(check(b),
            "m.onnx: output 'y': error: the model declares shape [1,2,3,4], the importer infers "
            "[1,2,3,3]\n");
}

TEST(OnnxModel, NodesOutOfOrderAreSorted) {
  ModelBuilder b(13);
  b.input("x", {1, 2, 4, 4});
  b.node("Relu", {"a"}, {"y"});
  b.node("Sigmoid", {"x"}, {"a"});
  b.output("y");
  EXPECT_EQ(check(b), "");
}

TEST(OnnxModel, DuplicateOutputs) {
  ModelBuilder b(13);
  b.input("x", {1, 2, 4, 4});
  b.node("Relu", {"x"}, {"y"}, "r1");
  b.node("Sigmoid", {"x"}, {"y"}, "");
  b.output("y");
  EXPECT_EQ(check(b),
            "m.onnx: node #1 (Sigmoid, opset 13): error: output 'y' is also produced by node "
            "'r1' (Relu, opset 13)\n");
  ModelBuilder twice = relu_model();
  twice.output("y");
  EXPECT_EQ(check(twice), "m.onnx: output 'y': error: listed twice among the graph outputs\n");
  ModelBuilder over = relu_model();
  over.node("Relu", {"x"}, {"x"}, "r2");
  EXPECT_EQ(check(over),
            "m.onnx: node 'r2' (Relu, opset 13): error: output 'x' is already the graph input "
            "or an initializer\n");
}

TEST(OnnxModel, WrongElementTypesOfInitializers) {
  ModelBuilder b = relu_model();
  onnx::TensorProto* t = b.model().mutable_graph()->add_initializer();
  t->set_name("d");
  t->set_data_type(onnx::TensorProto::DOUBLE);
  t->add_dims(1);
  t->add_double_data(1.0);
  EXPECT_EQ(check(b),
            "m.onnx: initializer 'd': error: element type DOUBLE is not supported (FLOAT, INT64, "
            "INT32, BOOL)\n");
  ModelBuilder short_data = relu_model();
  short_data.init("w", {2, 2}, {1, 2, 3});
  EXPECT_EQ(check(short_data),
            "m.onnx: initializer 'w': error: holds 3 values where dims [2,2] need 4\n");
  ModelBuilder raw = relu_model();
  onnx::TensorProto* r = raw.model().mutable_graph()->add_initializer();
  r->set_name("r");
  r->set_data_type(onnx::TensorProto::FLOAT);
  r->add_dims(2);
  r->set_raw_data(std::string(7, '\0'));
  EXPECT_EQ(check(raw),
            "m.onnx: initializer 'r': error: holds a partial element values where dims [2] need "
            "2\n");
}

TEST(OnnxModel, UnsupportedOpNamesOpTypeAndOpset) {
  ModelBuilder b(11);
  b.input("x", {1, 2, 4, 4});
  b.node("Tanh", {"x"}, {"y"}, "");
  b.output("y");
  const std::string e = check(b);
  EXPECT_EQ(e.rfind("m.onnx: node #0 (Tanh, opset 11): error: op type 'Tanh' is not supported "
                    "(the importer supports Conv, ",
                    0),
            0u)
      << e;
}

TEST(OnnxModel, HostileNamesAreEscapedInMessages) {
  ModelBuilder b(13);
  b.input("x", {1, 2, 4, 4});
  b.node("Relu", {"x\n'evil"}, {"y"}, "n\x01");
  b.output("y");
  EXPECT_EQ(check(b),
            "m.onnx: node 'n\\x01' (Relu, opset 13): error: input 'x\\x0a\\x27evil' is not "
            "defined: no initializer, graph input or node output has this name\n");
}

}  // namespace
}  // namespace at::onnx_in
