#include "front/onnx/tensor.h"

#include <onnx/onnx_pb.h>

#include <cstring>

#include "front/onnx/onnx_diag.h"
#include "host_file.h"

namespace at::onnx_in {
namespace {

constexpr size_t kMaxTensorFileBytes = size_t(1) << 30;

template <typename T>
void from_raw(const std::string& raw, std::vector<T>* out) {
  out->resize(raw.size() / sizeof(T));
  if (!out->empty()) std::memcpy(out->data(), raw.data(), out->size() * sizeof(T));
}

}  // namespace

std::string file_error(const std::string& path, const std::string& reason) {
  // host_file's reasons start with the path.
  const std::string r = reason.compare(0, path.size() + 2, path + ": ") == 0
                            ? reason.substr(path.size() + 2)
                            : reason;
  return path + ": error: " + r + "\n";
}

int64_t elem_count(const std::vector<int64_t>& dims) {
  int64_t n = 1;
  for (int64_t d : dims) {
    if (d < 0) return -1;
    if (d != 0 && n > kMaxTensorElems / d) return -1;
    n *= d;
  }
  return n > kMaxTensorElems ? -1 : n;
}

std::string dims_str(const std::vector<int64_t>& dims) {
  std::string s = "[";
  for (size_t k = 0; k < dims.size(); ++k) s += (k ? "," : "") + std::to_string(dims[k]);
  return s + "]";
}

std::string elem_type_name(int t) {
  static const char* const kNames[] = {"UNDEFINED",  "FLOAT",   "UINT8",  "INT8",   "UINT16",
                                       "INT16",      "INT32",   "INT64",  "STRING", "BOOL",
                                       "FLOAT16",    "DOUBLE",  "UINT32", "UINT64", "COMPLEX64",
                                       "COMPLEX128", "BFLOAT16"};
  if (t >= 0 && t < int(sizeof kNames / sizeof kNames[0])) return kNames[t];
  return "type " + std::to_string(t);
}

bool from_proto(const onnx::TensorProto& t, Dense* out, std::string* why) {
  if (t.data_location() == onnx::TensorProto::EXTERNAL || t.external_data_size() > 0) {
    *why = "external tensor data is not supported (the model must hold its weights)";
    return false;
  }
  if (t.has_segment()) {
    *why = "segmented tensors are not supported";
    return false;
  }
  Dense d;
  d.dims.assign(t.dims().begin(), t.dims().end());
  const int64_t n = elem_count(d.dims);
  if (n < 0) {
    *why = "dims " + dims_str(d.dims) + " are negative or hold more than 2^28 elements";
    return false;
  }
  const int type = t.data_type();
  const bool raw = t.has_raw_data();
  int64_t got = -1;
  if (type == onnx::TensorProto::FLOAT) {
    d.is_float = true;
    if (raw) {
      if (t.raw_data().size() % 4 == 0) from_raw(t.raw_data(), &d.f);
      got = t.raw_data().size() % 4 ? -1 : int64_t(d.f.size());
    } else {
      d.f.assign(t.float_data().begin(), t.float_data().end());
      got = int64_t(d.f.size());
    }
  } else if (type == onnx::TensorProto::INT64) {
    d.is_float = false;
    if (raw) {
      if (t.raw_data().size() % 8 == 0) from_raw(t.raw_data(), &d.i);
      got = t.raw_data().size() % 8 ? -1 : int64_t(d.i.size());
    } else {
      d.i.assign(t.int64_data().begin(), t.int64_data().end());
      got = int64_t(d.i.size());
    }
  } else if (type == onnx::TensorProto::INT32) {
    d.is_float = false;
    if (raw) {
      std::vector<int32_t> v;
      if (t.raw_data().size() % 4 == 0) from_raw(t.raw_data(), &v);
      d.i.assign(v.begin(), v.end());
      got = t.raw_data().size() % 4 ? -1 : int64_t(d.i.size());
    } else {
      d.i.assign(t.int32_data().begin(), t.int32_data().end());
      got = int64_t(d.i.size());
    }
  } else if (type == onnx::TensorProto::BOOL) {
    d.is_float = false;
    if (raw) {
      for (char c : t.raw_data()) d.i.push_back(c != 0);
    } else {
      for (int32_t v : t.int32_data()) d.i.push_back(v != 0);
    }
    got = int64_t(d.i.size());
  } else {
    *why = "element type " + elem_type_name(type) + " is not supported (FLOAT, INT64, INT32, BOOL)";
    return false;
  }
  if (got != n) {
    *why = "holds " + (got < 0 ? std::string("a partial element") : std::to_string(got)) +
           " values where dims " + dims_str(d.dims) + " need " + std::to_string(n);
    return false;
  }
  *out = std::move(d);
  return true;
}

bool read_tensor_file(const std::string& path, Dense* out, std::string* err) {
  std::vector<uint8_t> bytes;
  if (!gap8emu::read_input_file(path, kMaxTensorFileBytes, &bytes, err)) {
    *err = file_error(path, *err);
    return false;
  }
  onnx::TensorProto t;
  if (bytes.empty() || !t.ParseFromArray(bytes.data(), int(bytes.size()))) {
    *err = path + ": error: not an ONNX TensorProto file (empty, truncated or another format)\n";
    return false;
  }
  std::string why;
  if (!from_proto(t, out, &why)) {
    *err = path + ": error: tensor " + quoted(t.name()) + ": " + why + "\n";
    return false;
  }
  return true;
}

}  // namespace at::onnx_in
