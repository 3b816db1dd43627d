// The importer's entry points: an ONNX model (a file or bytes) -> a verified float32 Graph
// with its float parameters in memory (docs/onnx.md). Every error is a located diagnostic.
#pragma once

#include <string>

#include "front/onnx/import_options.h"
#include "front/onnx/lower.h"
#include "ir/graph.h"

namespace at::onnx_in {

// The graph's name: the model's graph name when it is a usable identifier-like name, else
// the file's stem.
bool import_onnx_file(const std::string& path, const ImportOptions& opt, Graph* g, FloatParams* p,
                      std::string* err);
bool import_onnx_bytes(const void* data, size_t size, const std::string& file,
                       const ImportOptions& opt, Graph* g, FloatParams* p, std::string* err);

// Whether path names an ONNX model (by its extension, ".onnx").
bool is_onnx_path(const std::string& path);

}  // namespace at::onnx_in
