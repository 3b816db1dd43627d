#include "quant/write.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "data/npy.h"
#include "front/write_graph.h"

namespace at::quant {
namespace {

std::string safe(const std::string& name) {
  std::string s;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    s += std::isalnum(u) || c == '-' || c == '_' ? c : '_';
  }
  return s.empty() ? "node" : s;
}

bool make_dir(const std::string& d, std::string* err) {
  std::error_code ec;
  std::filesystem::create_directories(d, ec);
  if (ec || !std::filesystem::is_directory(d)) {
    *err = d + ": error: cannot create the folder" + (ec ? ": " + ec.message() : "") + "\n";
    return false;
  }
  return true;
}

}  // namespace

bool write_quantized(Quantized* q, const std::string& out_dir, std::string* path,
                     std::string* err) {
  Graph& g = q->g;
  const std::string wdir = out_dir + "/weights";
  if (!make_dir(wdir, err)) return false;
  g.weights = "weights";
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    Node& n = g.nodes[i];
    const ref::NodeParams& p = q->w.nodes[i];
    const std::string stem = std::to_string(i) + "_" + safe(n.name);
    auto put = [&](Param& par, const std::string& suffix, const npy::Array& a) {
      par.src = ParamSource{};
      par.src.kind = ParamSource::Kind::kFile;
      par.src.file = stem + suffix;
      return npy::write_file(wdir + "/" + par.src.file, a, err);
    };
    const bool int8 =
        n.weights ? n.weights->dtype == DType::kInt8 : (n.bias && n.bias->dtype == DType::kInt32);
    if (n.weights) {
      const int64_t c = n.weights->count;
      if (!(int8 ? put(*n.weights, ".w.npy", npy::from_i8({c}, p.weights_i8))
                 : put(*n.weights, ".w.npy", npy::from_i16({c}, p.weights))))
        return false;
    }
    if (n.bias) {
      const int64_t c = n.bias->count;
      if (!(int8 ? put(*n.bias, ".b.npy", npy::from_i32({c}, p.bias_i32))
                 : put(*n.bias, ".b.npy", npy::from_i16({c}, p.bias))))
        return false;
    }
  }
  *path = out_dir + "/" + safe(g.name) + ".yaml";
  std::ofstream f(*path, std::ios::binary);
  f << write_graph(g);
  if (!f.flush()) {
    *err = *path + ": error: cannot write the graph file\n";
    return false;
  }
  return true;
}

}  // namespace at::quant
