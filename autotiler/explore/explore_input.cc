#include "explore/explore_input.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <sstream>

namespace at::explore {

namespace {

struct KindEntry {
  LayerKind kind;
  const char* name;
};
constexpr KindEntry kKinds[] = {
#define AT_X(id, name, doc) {LayerKind::id, name},
    AT_EXPLORE_KINDS(AT_X)
#undef AT_X
};

struct DTypeEntry {
  const char* name;
  double peak_mac_per_cycle;
};
constexpr DTypeEntry kDTypes[] = {
#define AT_X(name, peak, doc) {name, peak},
    AT_EXPLORE_DTYPES(AT_X)
#undef AT_X
};

// JSON is a subset of YAML 1.2, so yaml-cpp reads it and keeps line/column marks.
class Reader {
 public:
  Reader(const std::string& file, std::string* err) : file_(file), err_(err) {}

  bool fail(const YAML::Node& n, const std::string& msg) {
    std::ostringstream os;
    YAML::Mark m = n.Mark();
    int line = m.line >= 0 ? m.line + 1 : 1;
    int col = m.column >= 0 ? m.column + 1 : 1;
    os << file_ << ":" << line << ":" << col << ": error: " << msg;
    *err_ = os.str();
    return false;
  }

  bool read_str(const YAML::Node& obj, const char* key, std::string* out, bool required) {
    YAML::Node v = obj[key];
    if (!v) return required ? fail(obj, std::string("missing key \"") + key + "\"") : true;
    if (!v.IsScalar()) return fail(v, std::string("\"") + key + "\" must be a string");
    *out = v.Scalar();
    return true;
  }

  bool read_int(const YAML::Node& obj, const char* key, int64_t* out, bool required) {
    YAML::Node v = obj[key];
    if (!v) return required ? fail(obj, std::string("missing key \"") + key + "\"") : true;
    int64_t x = 0;
    if (!v.IsScalar() || !YAML::convert<int64_t>::decode(v, x))
      return fail(v, std::string("\"") + key + "\" must be an integer");
    if (x < 0) return fail(v, std::string("\"") + key + "\" must not be negative");
    *out = x;
    return true;
  }

  bool read_num(const YAML::Node& obj, const char* key, double* out) {
    YAML::Node v = obj[key];
    if (!v) return true;
    double x = 0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, x))
      return fail(v, std::string("\"") + key + "\" must be a number");
    *out = x;
    return true;
  }

  bool read_layer(const YAML::Node& n, LayerFigures* l) {
    if (!n.IsMap()) return fail(n, "a layer must be an object");
    std::string kind;
    if (!read_str(n, "name", &l->name, true) || !read_str(n, "kind", &kind, true)) return false;
    if (!layer_kind_from_name(kind, &l->kind)) {
      std::string names;
      for (const KindEntry& k : kKinds) names += std::string(names.empty() ? "" : ", ") + k.name;
      return fail(n["kind"], "unknown kind \"" + kind + "\" (expected one of " + names + ")");
    }
    if (!read_int(n, "macs", &l->macs, false) ||
        !read_int(n, "cluster_cycles", &l->cluster_cycles, true) ||
        !read_int(n, "fc_cycles", &l->fc_cycles, false) ||
        !read_int(n, "l3_bytes", &l->l3_bytes, false) ||
        !read_int(n, "l3_cycles", &l->l3_cycles, false) ||
        !read_int(n, "dma_stall_cycles", &l->dma_stall_cycles, false) ||
        !read_str(n, "tiling", &l->tiling, false) || !read_str(n, "dtype", &l->dtype, false) ||
        !read_num(n, "l3_clock_mhz", &l->l3_clock_mhz) ||
        !read_num(n, "paper_power_mw", &l->paper_power_mw) ||
        !read_num(n, "paper_time_ms", &l->paper_time_ms))
      return false;
    if (!layer_dtype_known(l->dtype)) {
      std::string names;
      for (const DTypeEntry& d : kDTypes) names += std::string(names.empty() ? "" : ", ") + d.name;
      return fail(n["dtype"], "unknown dtype \"" + l->dtype + "\" (expected one of " + names + ")");
    }
    if (n["predicted_cycles"] && !read_int(n, "predicted_cycles", &l->predicted_cycles, true))
      return false;
    if (l->cluster_cycles == 0 && l->fc_cycles == 0)
      return fail(n, "layer \"" + l->name + "\" has neither cluster_cycles nor fc_cycles");
    if (YAML::Node c = n["candidates"]) {
      if (!c.IsSequence()) return fail(c, "\"candidates\" must be an array");
      for (const YAML::Node& e : c) {
        if (!e.IsMap()) return fail(e, "a candidate must be an object");
        TilingCandidate t;
        if (!read_str(e, "scheme", &t.scheme, true) || !read_str(e, "tiles", &t.tiles, false) ||
            !read_int(e, "l1_bytes", &t.l1_bytes, true) ||
            !read_int(e, "predicted_cycles", &t.predicted_cycles, true))
          return false;
        if (YAML::Node ch = e["chosen"]) {
          bool b = false;
          if (!YAML::convert<bool>::decode(ch, b)) return fail(ch, "\"chosen\" must be a boolean");
          t.chosen = b;
        }
        l->candidates.push_back(t);
      }
    }
    return true;
  }

  bool read_plan(const YAML::Node& n, L2Plan* p) {
    if (!n.IsMap()) return fail(n, "\"l2_plan\" must be an object");
    if (!read_str(n, "strategy", &p->strategy, false)) return false;
    if (YAML::Node s = n["stacks"]) {
      if (!s.IsSequence()) return fail(s, "\"stacks\" must be an array");
      for (const YAML::Node& e : s) {
        if (!e.IsMap()) return fail(e, "a stack must be an object");
        L2Plan::Stack st;
        if (!read_str(e, "name", &st.name, true) ||
            !read_int(e, "peak_bytes", &st.peak_bytes, true))
          return false;
        p->stacks.push_back(st);
      }
    }
    if (YAML::Node b = n["buffers"]) {
      if (!b.IsSequence()) return fail(b, "\"buffers\" must be an array");
      for (const YAML::Node& e : b) {
        if (!e.IsMap()) return fail(e, "a buffer must be an object");
        L2Buffer buf;
        int64_t first = 0, last = 0;
        if (!read_str(e, "name", &buf.name, true) || !read_str(e, "stack", &buf.stack, false) ||
            !read_int(e, "offset", &buf.offset, true) || !read_int(e, "bytes", &buf.bytes, true) ||
            !read_int(e, "first", &first, true) || !read_int(e, "last", &last, true))
          return false;
        if (last < first) return fail(e, "buffer \"" + buf.name + "\": last < first");
        buf.first = static_cast<int>(first);
        buf.last = static_cast<int>(last);
        p->buffers.push_back(buf);
      }
    }
    return true;
  }

 private:
  std::string file_;
  std::string* err_;
};

}  // namespace

bool layer_dtype_known(const std::string& dtype) {
  for (const DTypeEntry& d : kDTypes)
    if (dtype == d.name) return true;
  return false;
}

double cluster_peak_mac_per_cycle(const std::string& dtype) {
  for (const DTypeEntry& d : kDTypes)
    if (dtype == d.name) return d.peak_mac_per_cycle;
  return kDTypes[0].peak_mac_per_cycle;
}

std::string network_dtype(const std::vector<LayerFigures>& layers) {
  std::string s;
  std::vector<std::string> seen;
  for (const LayerFigures& l : layers) {
    if (std::find(seen.begin(), seen.end(), l.dtype) != seen.end()) continue;
    seen.push_back(l.dtype);
    s += (s.empty() ? "" : "+") + l.dtype;
  }
  return s;
}

const char* layer_kind_name(LayerKind k) {
  for (const KindEntry& e : kKinds)
    if (e.kind == k) return e.name;
  return "?";
}

bool layer_kind_from_name(const std::string& name, LayerKind* out) {
  for (const KindEntry& e : kKinds) {
    if (name == e.name) {
      *out = e.kind;
      return true;
    }
  }
  return false;
}

bool parse_explore_json(const std::string& text, const std::string& file_name, ExploreInput* out,
                        std::string* err) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream os;
    os << file_name << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": error: " << e.msg;
    *err = os.str();
    return false;
  }
  Reader r(file_name, err);
  if (!root.IsMap()) {
    *err = file_name + ":1:1: error: the top level must be an object";
    return false;
  }
  *out = ExploreInput();
  if (!r.read_str(root, "graph", &out->graph_name, true) ||
      !r.read_str(root, "source", &out->source, false))
    return false;
  YAML::Node layers = root["layers"];
  if (!layers) return r.fail(root, "missing key \"layers\"");
  if (!layers.IsSequence() || layers.size() == 0)
    return r.fail(layers, "\"layers\" must be a non-empty array");
  for (const YAML::Node& n : layers) {
    LayerFigures l;
    if (!r.read_layer(n, &l)) return false;
    out->layers.push_back(l);
  }
  if (YAML::Node p = root["l2_plan"]) {
    out->has_l2_plan = true;
    if (!r.read_plan(p, &out->l2_plan)) return false;
  }
  return true;
}

}  // namespace at::explore
