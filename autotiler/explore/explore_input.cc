#include "explore/explore_input.h"

#include <yaml-cpp/yaml.h>

#include <sstream>

namespace at {
namespace explore {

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

// JSON is a subset of YAML 1.2, so yaml-cpp reads it and keeps line/column marks.
class Reader {
 public:
  Reader(const std::string& file, std::string* err) : file_(file), err_(err) {}

  bool Fail(const YAML::Node& n, const std::string& msg) {
    std::ostringstream os;
    YAML::Mark m = n.Mark();
    int line = m.line >= 0 ? m.line + 1 : 1;
    int col = m.column >= 0 ? m.column + 1 : 1;
    os << file_ << ":" << line << ":" << col << ": error: " << msg;
    *err_ = os.str();
    return false;
  }

  bool Str(const YAML::Node& obj, const char* key, std::string* out, bool required) {
    YAML::Node v = obj[key];
    if (!v) return required ? Fail(obj, std::string("missing key \"") + key + "\"") : true;
    if (!v.IsScalar()) return Fail(v, std::string("\"") + key + "\" must be a string");
    *out = v.Scalar();
    return true;
  }

  bool Int(const YAML::Node& obj, const char* key, int64_t* out, bool required) {
    YAML::Node v = obj[key];
    if (!v) return required ? Fail(obj, std::string("missing key \"") + key + "\"") : true;
    int64_t x = 0;
    if (!v.IsScalar() || !YAML::convert<int64_t>::decode(v, x))
      return Fail(v, std::string("\"") + key + "\" must be an integer");
    if (x < 0) return Fail(v, std::string("\"") + key + "\" must not be negative");
    *out = x;
    return true;
  }

  bool Num(const YAML::Node& obj, const char* key, double* out) {
    YAML::Node v = obj[key];
    if (!v) return true;
    double x = 0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, x))
      return Fail(v, std::string("\"") + key + "\" must be a number");
    *out = x;
    return true;
  }

  bool Layer(const YAML::Node& n, LayerFigures* l) {
    if (!n.IsMap()) return Fail(n, "a layer must be an object");
    std::string kind;
    if (!Str(n, "name", &l->name, true) || !Str(n, "kind", &kind, true)) return false;
    if (!LayerKindFromName(kind, &l->kind)) {
      std::string names;
      for (const KindEntry& k : kKinds) names += std::string(names.empty() ? "" : ", ") + k.name;
      return Fail(n["kind"], "unknown kind \"" + kind + "\" (expected one of " + names + ")");
    }
    if (!Int(n, "macs", &l->macs, false) || !Int(n, "cluster_cycles", &l->cluster_cycles, true) ||
        !Int(n, "fc_cycles", &l->fc_cycles, false) || !Int(n, "l3_bytes", &l->l3_bytes, false) ||
        !Int(n, "l3_cycles", &l->l3_cycles, false) ||
        !Int(n, "dma_stall_cycles", &l->dma_stall_cycles, false) ||
        !Str(n, "tiling", &l->tiling, false) || !Num(n, "l3_clock_mhz", &l->l3_clock_mhz) ||
        !Num(n, "paper_power_mw", &l->paper_power_mw) ||
        !Num(n, "paper_time_ms", &l->paper_time_ms))
      return false;
    if (n["predicted_cycles"] && !Int(n, "predicted_cycles", &l->predicted_cycles, true))
      return false;
    if (l->cluster_cycles == 0 && l->fc_cycles == 0)
      return Fail(n, "layer \"" + l->name + "\" has neither cluster_cycles nor fc_cycles");
    if (YAML::Node c = n["candidates"]) {
      if (!c.IsSequence()) return Fail(c, "\"candidates\" must be an array");
      for (const YAML::Node& e : c) {
        if (!e.IsMap()) return Fail(e, "a candidate must be an object");
        TilingCandidate t;
        if (!Str(e, "scheme", &t.scheme, true) || !Str(e, "tiles", &t.tiles, false) ||
            !Int(e, "l1_bytes", &t.l1_bytes, true) ||
            !Int(e, "predicted_cycles", &t.predicted_cycles, true))
          return false;
        if (YAML::Node ch = e["chosen"]) {
          bool b = false;
          if (!YAML::convert<bool>::decode(ch, b)) return Fail(ch, "\"chosen\" must be a boolean");
          t.chosen = b;
        }
        l->candidates.push_back(t);
      }
    }
    return true;
  }

  bool Plan(const YAML::Node& n, L2Plan* p) {
    if (!n.IsMap()) return Fail(n, "\"l2_plan\" must be an object");
    if (!Str(n, "strategy", &p->strategy, false)) return false;
    if (YAML::Node s = n["stacks"]) {
      if (!s.IsSequence()) return Fail(s, "\"stacks\" must be an array");
      for (const YAML::Node& e : s) {
        if (!e.IsMap()) return Fail(e, "a stack must be an object");
        L2Plan::Stack st;
        if (!Str(e, "name", &st.name, true) || !Int(e, "peak_bytes", &st.peak_bytes, true))
          return false;
        p->stacks.push_back(st);
      }
    }
    if (YAML::Node b = n["buffers"]) {
      if (!b.IsSequence()) return Fail(b, "\"buffers\" must be an array");
      for (const YAML::Node& e : b) {
        if (!e.IsMap()) return Fail(e, "a buffer must be an object");
        L2Buffer buf;
        int64_t first = 0, last = 0;
        if (!Str(e, "name", &buf.name, true) || !Str(e, "stack", &buf.stack, false) ||
            !Int(e, "offset", &buf.offset, true) || !Int(e, "bytes", &buf.bytes, true) ||
            !Int(e, "first", &first, true) || !Int(e, "last", &last, true))
          return false;
        if (last < first) return Fail(e, "buffer \"" + buf.name + "\": last < first");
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

const char* LayerKindName(LayerKind k) {
  for (const KindEntry& e : kKinds)
    if (e.kind == k) return e.name;
  return "?";
}

bool LayerKindFromName(const std::string& name, LayerKind* out) {
  for (const KindEntry& e : kKinds) {
    if (name == e.name) {
      *out = e.kind;
      return true;
    }
  }
  return false;
}

bool ParseExploreJson(const std::string& text, const std::string& file_name, ExploreInput* out,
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
  if (!r.Str(root, "graph", &out->graph_name, true) || !r.Str(root, "source", &out->source, false))
    return false;
  YAML::Node layers = root["layers"];
  if (!layers) return r.Fail(root, "missing key \"layers\"");
  if (!layers.IsSequence() || layers.size() == 0)
    return r.Fail(layers, "\"layers\" must be a non-empty array");
  for (const YAML::Node& n : layers) {
    LayerFigures l;
    if (!r.Layer(n, &l)) return false;
    out->layers.push_back(l);
  }
  if (YAML::Node p = root["l2_plan"]) {
    out->has_l2_plan = true;
    if (!r.Plan(p, &out->l2_plan)) return false;
  }
  return true;
}

}  // namespace explore
}  // namespace at
