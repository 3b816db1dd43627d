// ONNX tensors (TensorProto) as plain values: dims and either float or integer data. Used
// for initializers, Constant nodes, and the conformance suite's input_*.pb / output_*.pb.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace onnx {
class TensorProto;
}

namespace at::onnx_in {

// Largest tensor the importer reads (elements); far above any GAP8 model.
constexpr int64_t kMaxTensorElems = int64_t(1) << 28;

struct Dense {
  std::vector<int64_t> dims;  // empty: a scalar
  bool is_float = true;       // FLOAT (float32); otherwise INT64/INT32 in ints
  std::vector<float> f;
  std::vector<int64_t> i;
  int64_t count() const { return is_float ? int64_t(f.size()) : int64_t(i.size()); }
  double at(int64_t k) const { return is_float ? double(f[size_t(k)]) : double(i[size_t(k)]); }
};

// The element count of dims (1 for a scalar), or -1 when a dim is negative or the count
// exceeds kMaxTensorElems.
int64_t elem_count(const std::vector<int64_t>& dims);

// "[1,3,224,224]".
std::string dims_str(const std::vector<int64_t>& dims);

// The name of an ONNX element type ("FLOAT", "INT64", ..., or "type N").
std::string elem_type_name(int t);

// Converts t (FLOAT, INT64, INT32 or BOOL; inline data or raw_data, little-endian). On failure why
// says what is wrong (external data, element type, a data size that does not match dims).
bool from_proto(const onnx::TensorProto& t, Dense* out, std::string* why);

// "PATH: error: REASON\n" from host_file's "PATH: REASON".
std::string file_error(const std::string& path, const std::string& reason);

// Reads a serialized TensorProto file (.pb), bounded in size; errors start with the path.
bool read_tensor_file(const std::string& path, Dense* out, std::string* err);

}  // namespace at::onnx_in
