#include "front/parse.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "front/diag.h"
#include "front/source_map.h"
#include "front/verify.h"
#include "ops/op.h"

namespace at {
namespace {

using front::NodeSource;
using front::SourceMap;

// Larger files are not graphs a person wrote; the limit also bounds the parser's work.
constexpr size_t kMaxTextBytes = 4 << 20;
// yaml-cpp recurses once per nesting level; deeper flow nesting could exhaust the stack.
constexpr int kMaxNesting = 64;

constexpr int kMaxIndent = 256;

// A conservative bound on yaml-cpp's recursion depth, checked before parsing: flow brackets
// are counted everywhere (even in quotes and comments: over-counting is harmless, missing
// one is not), block nesting by the indentation and by the "- " / "? " indicators that
// open nested collections on one line. Only refuses pathological input.
bool nesting_ok(const std::string& text, int* line_out) {
  int depth = 0, line = 0;
  size_t i = 0;
  while (i < text.size()) {
    int indent = 0, indicators = 0;
    while (i < text.size() && text[i] == ' ') ++indent, ++i;
    while (i + 1 < text.size() && (text[i] == '-' || text[i] == '?') &&
           (text[i + 1] == ' ' || text[i + 1] == '\n')) {
      ++indicators;
      i += 2;
      while (i < text.size() && text[i] == ' ') ++i;
    }
    for (; i < text.size() && text[i] != '\n'; ++i) {
      const char c = text[i];
      if (c == '[' || c == '{') ++depth;
      if ((c == ']' || c == '}') && depth > 0) --depth;
      if (depth > kMaxNesting) break;
    }
    if (indent > kMaxIndent || indicators > kMaxNesting || depth > kMaxNesting) {
      *line_out = line;
      return false;
    }
    ++i;
    ++line;
  }
  return true;
}

// Reads the YAML tree into the IR, checking keys and types; positions come from marks.
class Reader {
 public:
  Reader(Diag* d) : d_(d) {}

  Loc loc(const YAML::Mark& m) const { return d_->loc(m.line, m.column); }
  Loc loc(const YAML::Node& n) const { return loc(n.Mark()); }
  bool fail(const YAML::Mark& m, const std::string& msg) { return d_->error(loc(m), msg); }

  // A map's entries, checked against the allowed keys (no unknown, no duplicate keys).
  struct Entry {
    std::string key;
    YAML::Node key_node, value;
  };
  struct Map {
    YAML::Mark mark;
    std::string what;
    std::vector<Entry> entries;
    const Entry* find(const std::string& k) const {
      for (const Entry& e : entries)
        if (e.key == k) return &e;
      return nullptr;
    }
  };

  bool map(const YAML::Node& n, const YAML::Mark& where, const std::string& what,
           const std::vector<const char*>& allowed, Map* out) {
    if (!n.IsMap()) return fail(mark_or(n, where), what + " must be a map" + got(n));
    out->mark = mark_or(n, where);
    out->what = what;
    out->entries.clear();
    for (const auto& kv : n) {
      const YAML::Node k = kv.first;
      if (!k.IsScalar()) return fail(k.Mark(), "keys of " + what + " must be plain names");
      const std::string key = k.Scalar();
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        return fail(k.Mark(), "unknown key '" + key + "' in " + what + " (expected " + list + ")");
      }
      if (out->find(key)) return fail(k.Mark(), "duplicate key '" + key + "' in " + what);
      out->entries.push_back(Entry{key, k, kv.second});
    }
    return true;
  }

  bool require(const Map& m, const char* key, const Entry** e) {
    *e = m.find(key);
    if (!*e) return fail(m.mark, m.what + " is missing key '" + key + "'");
    return true;
  }

  bool str(const Entry& e, std::string* out) {
    if (!e.value.IsScalar() || e.value.Scalar().empty())
      return fail(mark_or(e.value, e.key_node.Mark()),
                  "'" + e.key + "' must be a name" + got(e.value));
    if (!printable(e.value, "'" + e.key + "'")) return false;
    *out = e.value.Scalar();
    return true;
  }

  // Names travel into console lines, C strings and file names: a control byte (a newline, a
  // tab, an escape) in one would break those lines.
  bool printable(const YAML::Node& v, const std::string& what) {
    for (char c : v.Scalar()) {
      const unsigned char u = static_cast<unsigned char>(c);
      if (u < 0x20 || u == 0x7f)
        return fail(v.Mark(), what + " must not contain control characters (byte " +
                                  std::to_string(int(u)) + ")");
    }
    return true;
  }

  bool integer(const YAML::Node& v, const YAML::Mark& where, const std::string& what, int64_t lo,
               int64_t hi, int64_t* out) {
    if (!v.IsScalar()) return fail(mark_or(v, where), what + " must be an integer" + got(v));
    const std::string& s = v.Scalar();
    const char* p = s.c_str();
    char* end = nullptr;
    errno = 0;
    const long long x = std::strtoll(p, &end, 10);
    const bool digits = !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) ||
                                       ((s[0] == '-' || s[0] == '+') && s.size() > 1 &&
                                        std::isdigit(static_cast<unsigned char>(s[1]))));
    if (!digits || *end != '\0')
      return fail(v.Mark(), what + " must be an integer, got '" + s + "'");
    if (errno == ERANGE || x < lo || x > hi)
      return fail(v.Mark(), what + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) +
                                ", got " + s);
    *out = x;
    return true;
  }
  bool integer(const Entry& e, int64_t lo, int64_t hi, int64_t* out) {
    return integer(e.value, e.key_node.Mark(), "'" + e.key + "'", lo, hi, out);
  }
  bool int32(const Entry& e, int lo, int hi, int* out) {
    int64_t x = 0;
    if (!integer(e, lo, hi, &x)) return false;
    *out = int(x);
    return true;
  }

  bool seq(const Entry& e, const char* what_items) {
    if (!e.value.IsSequence())
      return fail(mark_or(e.value, e.key_node.Mark()),
                  "'" + e.key + "' must be a sequence of " + what_items + got(e.value));
    return true;
  }

  // The node's mark, or where's when the node has none (an empty value has no position).
  static YAML::Mark mark_or(const YAML::Node& n, const YAML::Mark& where) {
    const YAML::Mark m = n.Mark();
    return m.line < 0 ? where : m;
  }
  static std::string got(const YAML::Node& n) {
    switch (n.Type()) {
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
        return ", got nothing";
      case YAML::NodeType::Scalar:
        return ", got '" + n.Scalar() + "'";
      case YAML::NodeType::Sequence:
        return ", got a sequence";
      case YAML::NodeType::Map:
        return ", got a map";
    }
    return "";
  }

  Diag* d_;
};

constexpr int kMaxDim = INT32_MAX;

// The arithmetic mode of the graph or of one node.
bool read_mode(Reader& r, const Reader::Entry& e, Mode* mode) {
  std::string s;
  if (!r.str(e, &s)) return false;
  const std::optional<Mode> md = mode_from_string(s);
  if (!md)
    return r.fail(e.value.Mark(), "unknown mode '" + s + "' (expected per_input_channel or int32)");
  *mode = *md;
  return true;
}

// One integer of an attribute (the value, or one item of its pair or quadruple).
bool attr_int(Reader& r, const AttrSpec& a, const YAML::Node& v, const YAML::Mark& where,
              int* out) {
  const std::string what = "'" + std::string(a.key) + "'";
  int64_t x = 0;
  if (a.at_least_msg) {
    if (!r.integer(v, where, what, INT32_MIN, kMaxDim, &x)) return false;
    if (x < a.lo)
      return r.fail(v.Mark(), std::string(a.key) + " must be at least " + std::to_string(a.lo) +
                                  ", got " + v.Scalar());
  } else if (!r.integer(v, where, what, a.lo, kMaxDim, &x)) {
    return false;
  }
  *out = int(x);
  return true;
}

// A real number: a decimal or YAML's .inf / -.inf; never NaN.
bool real(Reader& r, const YAML::Node& v, const YAML::Mark& where, const std::string& what,
          double* out) {
  if (!v.IsScalar())
    return r.fail(Reader::mark_or(v, where), what + " must be a number" + Reader::got(v));
  const std::string& s = v.Scalar();
  if (s == ".inf" || s == "+.inf" || s == ".Inf" || s == ".INF") {
    *out = INFINITY;
    return true;
  }
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") {
    *out = -INFINITY;
    return true;
  }
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s.c_str(), &end);
  const bool starts = !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) ||
                                     s[0] == '-' || s[0] == '+' || s[0] == '.');
  if (!starts || *end != '\0' || !std::isfinite(x) || errno == ERANGE)
    return r.fail(v.Mark(), what + " must be a number, got '" + s + "'");
  *out = x;
  return true;
}

// An op's attribute, by its type (ops/op.h, AttrSpec).
bool read_attr(Reader& r, const AttrSpec& a, const Reader::Entry& e, Op* op) {
  const YAML::Node& v = e.value;
  const YAML::Mark where = e.key_node.Mark();
  const std::string key = "'" + std::string(a.key) + "'";
  switch (a.type) {
    case AttrSpec::Type::kInt:
      return attr_int(r, a, v, where, &(op->*a.f[0]));
    case AttrSpec::Type::kBool: {
      if (v.IsScalar() && (v.Scalar() == "true" || v.Scalar() == "false")) {
        op->*a.f[0] = v.Scalar() == "true";
        return true;
      }
      return r.fail(Reader::mark_or(v, where), key + " must be true or false" + Reader::got(v));
    }
    case AttrSpec::Type::kFloat: {
      double x = 0;
      if (!real(r, v, where, key, &x)) return false;
      op->*a.ff = float(x);
      return true;
    }
    case AttrSpec::Type::kPair:
    case AttrSpec::Type::kPads: {
      const bool pads = a.type == AttrSpec::Type::kPads;
      if (v.IsScalar()) {
        int x = 0;
        if (!attr_int(r, a, v, where, &x)) return false;
        for (int i = 0; i < (pads ? 4 : 2); ++i) op->*a.f[i] = x;
        return true;
      }
      const bool ok = v.IsSequence() && (v.size() == 2 || (pads && v.size() == 4));
      if (!ok)
        return r.fail(Reader::mark_or(v, where),
                      key +
                          (pads ? " must be an integer, [h, w] or [top, left, bottom, right]"
                                : " must be an integer or [h, w]") +
                          Reader::got(v));
      int x[4] = {0, 0, 0, 0};
      for (size_t i = 0; i < v.size(); ++i)
        if (!attr_int(r, a, v[i], v.Mark(), &x[i])) return false;
      if (!pads) {
        op->*a.f[0] = x[0];
        op->*a.f[1] = x[1];
      } else if (v.size() == 2) {  // [h, w]: top = bottom, left = right
        op->*a.f[0] = op->*a.f[2] = x[0];
        op->*a.f[1] = op->*a.f[3] = x[1];
      } else {
        for (int i = 0; i < 4; ++i) op->*a.f[i] = x[i];
      }
      return true;
    }
  }
  return false;
}

bool read_dtype(Reader& r, const Reader::Entry& e, DType* t) {
  std::string s;
  if (!r.str(e, &s)) return false;
  const std::optional<DType> d = dtype_from_string(s);
  if (!d)
    return r.fail(e.value.Mark(),
                  "unknown dtype '" + s + "' (expected fixed16, float32, int8, uint8 or int32)");
  *t = *d;
  return true;
}

// A positive real scale.
bool read_scale(Reader& r, const YAML::Node& v, const YAML::Mark& where, const std::string& what,
                float* out) {
  double x = 0;
  if (!real(r, v, where, what, &x)) return false;
  if (!(x > 0) || std::isinf(x) || float(x) <= 0 || std::isinf(float(x)))
    return r.fail(Reader::mark_or(v, where),
                  what + " must be a positive number, got '" + v.Scalar() + "'");
  *out = float(x);
  return true;
}

// The parameter's dtype: given, or the default of the graph's dtype (fixed16 and float32:
// the same; int8 and uint8: int8 weights, an int32 bias).
bool read_param(Reader& r, const Reader::Entry& e, DType def, Param* p, Loc* frac_loc) {
  Reader::Map m;
  if (!r.map(e.value, e.key_node.Mark(), "'" + e.key + "'",
             {"file", "synthetic", "dtype", "frac", "scale", "sum"}, &m))
    return false;
  p->src.loc = r.loc(m.mark);
  const Reader::Entry* f = nullptr;
  p->dtype = def;
  if ((f = m.find("dtype")) && !read_dtype(r, *f, &p->dtype)) return false;
  if (p->dtype == DType::kUint8)
    return r.fail(f->value.Mark(), "a parameter cannot be uint8 (weights are int8)");
  if (p->dtype == DType::kFixed16) {
    if (!r.require(m, "frac", &f) || !r.int32(*f, 0, 15, &p->frac)) return false;
    *frac_loc = r.loc(f->value);
  } else if ((f = m.find("frac"))) {
    return r.fail(f->key_node.Mark(), "'frac' is for fixed16 parameters; this one is " +
                                          std::string(to_string(p->dtype)));
  }
  if ((f = m.find("scale"))) {
    if (p->dtype != DType::kInt8)
      return r.fail(f->key_node.Mark(), "'scale' is for int8 parameters; this one is " +
                                            std::string(to_string(p->dtype)));
    if (f->value.IsSequence()) {
      if (f->value.size() == 0) return r.fail(f->value.Mark(), "'scale' must not be empty");
      for (const YAML::Node& x : f->value) {
        float s = 0;
        if (!read_scale(r, x, f->value.Mark(), "a scale", &s)) return false;
        p->scale.push_back(s);
      }
    } else {
      float s = 0;
      if (!read_scale(r, f->value, f->key_node.Mark(), "'scale'", &s)) return false;
      p->scale.push_back(s);
    }
  } else if (p->dtype == DType::kInt8) {
    return r.require(m, "scale", &f);
  }
  const Reader::Entry* file = m.find("file");
  const Reader::Entry* syn = m.find("synthetic");
  if (file && syn)
    return r.fail(syn->key_node.Mark(), "'" + e.key + "' takes either 'file' or 'synthetic'");
  if (!file && !syn) return r.fail(m.mark, "'" + e.key + "' needs 'file' or 'synthetic'");
  if (file) {
    p->src.kind = ParamSource::Kind::kFile;
    if (!r.str(*file, &p->src.file)) return false;
    p->src.loc = r.loc(file->value);
  } else {
    p->src.kind = ParamSource::Kind::kSynthetic;
    Reader::Map sm;
    if (!r.map(syn->value, syn->key_node.Mark(), "'synthetic'", {"seed", "range"}, &sm))
      return false;
    p->src.loc = r.loc(sm.mark);
    const Reader::Entry* seed = nullptr;
    int64_t s = 0;
    if (!r.require(sm, "seed", &seed) || !r.integer(*seed, 0, UINT32_MAX, &s)) return false;
    p->src.seed = uint32_t(s);
    if (const Reader::Entry* range = sm.find("range")) {
      if (!range->value.IsSequence() || range->value.size() != 2)
        return r.fail(Reader::mark_or(range->value, range->key_node.Mark()),
                      "'range' must be a sequence [lo, hi]" + Reader::got(range->value));
      int64_t lo = 0, hi = 0;
      if (!r.integer(range->value[0], range->key_node.Mark(), "range lo", INT16_MIN, INT16_MAX,
                     &lo) ||
          !r.integer(range->value[1], range->key_node.Mark(), "range hi", INT16_MIN, INT16_MAX,
                     &hi))
        return false;
      if (lo > hi)
        return r.fail(range->value.Mark(),
                      "range [" + std::to_string(lo) + ", " + std::to_string(hi) + "] is empty");
      p->src.lo = int(lo);
      p->src.hi = int(hi);
    }
  }
  if (const Reader::Entry* sum = m.find("sum")) {
    int64_t s = 0;
    if (!r.integer(*sum, 0, UINT32_MAX, &s)) return false;
    p->src.has_sum = true;
    p->src.sum = uint32_t(s);
  }
  return true;
}

// One op item: a bare name (`relu`) or a one-key map (`conv: {k: 3, out: 32}`).
bool read_op(Reader& r, const YAML::Node& item, Stage stage, Node* n, NodeSource* ns) {
  Op op;
  op.stage = stage;
  op.loc = r.loc(item);
  std::string name;
  YAML::Node params;
  YAML::Mark name_mark = item.Mark();
  if (item.IsScalar()) {
    name = item.Scalar();
  } else if (item.IsMap() && item.size() == 1) {
    const auto kv = *item.begin();
    const YAML::Node key = kv.first;
    name_mark = key.Mark();
    if (!key.IsScalar())
      return r.fail(name_mark, "an op is a name or a map with one key, the op's name");
    name = key.Scalar();
    params = kv.second;
  } else {
    return r.fail(item.Mark(),
                  "an op is a name or a map with one key, the op's name" + Reader::got(item));
  }
  const std::optional<OpKind> kind = op_from_string(name);
  if (!kind) {
    std::string names;
    for (const OpDef* d : op_table())
      names += (names.empty() ? "" : ", ") + std::string(to_string(d->kind));
    return r.fail(name_mark, "unknown op '" + name + "' (expected " + names + ")");
  }
  op.kind = *kind;
  const OpDef& def = op_def(op.kind);
  if (def.attrs.empty()) {
    if (params && !params.IsNull())
      return r.fail(Reader::mark_or(params, name_mark), "op '" + name + "' takes no parameters");
    n->ops.push_back(op);
    return true;
  }
  bool required = false;
  for (const AttrSpec& a : def.attrs) required = required || a.required;
  if ((!params || params.IsNull()) && required)
    return r.fail(name_mark,
                  "op '" + name + "' needs parameters (" + std::string(def.attrs_hint) + ")");
  std::vector<const char*> keys;
  for (const AttrSpec& a : def.attrs) keys.push_back(a.key);
  Reader::Map m;
  // An op whose attributes all have defaults may stand as a bare name.
  if (params && !params.IsNull()) {
    if (!r.map(params, name_mark, "'" + name + "'", keys, &m)) return false;
  } else {
    m.mark = name_mark;
  }
  for (const AttrSpec& a : def.attrs) {
    const Reader::Entry* e = m.find(a.key);
    if (!e) {
      if (a.required && !r.require(m, a.key, &e)) return false;
      if (a.default_k) {
        op.*a.f[0] = op.kh;
        op.*a.f[1] = op.kw;
      }
      continue;
    }
    if (!read_attr(r, a, *e, &op)) return false;
    const char* key = "";
    const std::string msg = def.check_attrs(op, &key);
    if (!msg.empty()) return r.fail(m.find(key) ? m.find(key)->value.Mark() : name_mark, msg);
  }
  if (op.out) ns->cout = op.out;
  n->ops.push_back(op);
  return true;
}

bool read_node(Reader& r, const YAML::Node& y, Node* n, NodeSource* ns, Mode graph_mode,
               DType graph_dtype) {
  Reader::Map m;
  if (!r.map(
          y, y.Mark(), "a node",
          {"name", "inputs", "output", "prologue", "body", "epilogue", "weights", "bias", "mode"},
          &m))
    return false;
  n->loc = r.loc(m.mark);
  const Reader::Entry* e = nullptr;
  if (!r.require(m, "name", &e) || !r.str(*e, &n->name)) return false;
  n->loc = r.loc(e->value);
  m.what = "node '" + n->name + "'";
  if (!r.require(m, "inputs", &e) || !r.seq(*e, "tensor names")) return false;
  if (e->value.size() == 0) return r.fail(e->value.Mark(), "'inputs' must not be empty");
  for (const YAML::Node& in : e->value) {
    if (!in.IsScalar() || in.Scalar().empty())
      return r.fail(Reader::mark_or(in, e->value.Mark()),
                    "an input must be a tensor name" + Reader::got(in));
    if (!r.printable(in, "an input")) return false;
    n->inputs.push_back(in.Scalar());
    ns->input_locs.push_back(r.loc(in));
  }
  if (!r.require(m, "output", &e)) return false;
  if (e->value.IsScalar()) {
    if (!r.str(*e, &n->output)) return false;
    ns->output_loc = r.loc(e->value);
  } else {
    Reader::Map om;
    if (!r.map(e->value, e->key_node.Mark(), "'output'", {"name", "dtype", "frac", "scale"}, &om))
      return false;
    const Reader::Entry* oe = nullptr;
    if (!r.require(om, "name", &oe) || !r.str(*oe, &n->output)) return false;
    ns->output_loc = r.loc(oe->value);
    if ((oe = om.find("dtype"))) {
      if (!read_dtype(r, *oe, &ns->output_dtype)) return false;
      ns->output_dtype_given = true;
      ns->output_dtype_loc = r.loc(oe->value);
    }
    if ((oe = om.find("frac"))) {
      if (!r.int32(*oe, 0, 15, &ns->output_frac)) return false;
      ns->output_frac_given = true;
      ns->output_frac_loc = r.loc(oe->value);
    }
    if ((oe = om.find("scale"))) {
      if (!read_scale(r, oe->value, oe->key_node.Mark(), "'scale'", &ns->output_scale))
        return false;
      ns->output_scale_given = true;
      ns->output_scale_loc = r.loc(oe->value);
    }
  }
  const char* stage_keys[] = {"prologue", "body", "epilogue"};
  const Stage stages[] = {Stage::kPrologue, Stage::kBody, Stage::kEpilogue};
  for (int s = 0; s < 3; ++s) {
    e = m.find(stage_keys[s]);
    if (!e) {
      if (s == 1) return r.require(m, "body", &e);
      continue;
    }
    if (!r.seq(*e, "ops")) return false;
    if (s == 1) ns->body_loc = r.loc(e->key_node);
    for (const YAML::Node& item : e->value)
      if (!read_op(r, item, stages[s], n, ns)) return false;
  }
  if ((e = m.find("weights"))) {
    n->weights.emplace();
    ns->weights_key_loc = r.loc(e->key_node);
    const DType def = graph_dtype == DType::kUint8 ? DType::kInt8 : graph_dtype;
    if (!read_param(r, *e, def, &*n->weights, &ns->weights_frac_loc)) return false;
  }
  if ((e = m.find("bias"))) {
    n->bias.emplace();
    ns->bias_key_loc = r.loc(e->key_node);
    const bool q8 = graph_dtype == DType::kInt8 || graph_dtype == DType::kUint8;
    if (!read_param(r, *e, q8 ? DType::kInt32 : graph_dtype, &*n->bias, &ns->bias_frac_loc))
      return false;
  }
  n->mode = graph_mode;
  return !(e = m.find("mode")) || read_mode(r, *e, &n->mode);
}

// "1/255" or a decimal, positive.
bool read_pixel_scale(Reader& r, const Reader::Entry& e, Input* in) {
  if (!e.value.IsScalar())
    return r.fail(
        Reader::mark_or(e.value, e.key_node.Mark()),
        "'pixel_scale' must be a number or a fraction such as 1/255" + Reader::got(e.value));
  const std::string& s = e.value.Scalar();
  const size_t slash = s.find('/');
  double v = 0;
  auto positive = [&](const std::string& t, double* x) {
    char* end = nullptr;
    errno = 0;
    *x = std::strtod(t.c_str(), &end);
    return !t.empty() && (std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '.') &&
           *end == '\0' && errno != ERANGE && std::isfinite(*x) && *x > 0;
  };
  double a = 0, b = 1;
  if (slash == std::string::npos
          ? !positive(s, &a)
          : !positive(s.substr(0, slash), &a) || !positive(s.substr(slash + 1), &b))
    return r.fail(
        e.value.Mark(),
        "'pixel_scale' must be a positive number or a fraction such as 1/255, got '" + s + "'");
  v = a / b;
  if (!(v > 0) || !std::isfinite(v) || float(v) <= 0)
    return r.fail(e.value.Mark(), "'pixel_scale' " + s + " is out of range");
  in->pixel_scale = v;
  in->pixel_scale_text = s;
  return true;
}

bool read_input(Reader& r, const Reader::Entry& e, DType graph_dtype, Graph* g) {
  Reader::Map m;
  if (!r.map(e.value, e.key_node.Mark(), "'input'",
             {"name", "shape", "dtype", "frac", "scale", "frame"}, &m))
    return false;
  Tensor t;
  t.loc = r.loc(m.mark);
  const Reader::Entry* x = nullptr;
  if (!r.require(m, "name", &x) || !r.str(*x, &t.name)) return false;
  t.loc = r.loc(x->value);
  if (!r.require(m, "shape", &x)) return false;
  if (!x->value.IsSequence() || x->value.size() != 3)
    return r.fail(Reader::mark_or(x->value, x->key_node.Mark()),
                  "'shape' must be a sequence [C, H, W]" +
                      (x->value.IsSequence() ? ", got " + std::to_string(x->value.size()) +
                                                   " element" + (x->value.size() == 1 ? "" : "s")
                                             : Reader::got(x->value)));
  int64_t dims[3];
  const char* dn[] = {"C", "H", "W"};
  for (int i = 0; i < 3; ++i)
    if (!r.integer(x->value[size_t(i)], x->key_node.Mark(), std::string("shape ") + dn[i], 1,
                   kMaxDim, &dims[i]))
      return false;
  t.shape = Shape{int(dims[0]), int(dims[1]), int(dims[2])};
  t.dtype = graph_dtype;
  if ((x = m.find("dtype")) && !read_dtype(r, *x, &t.dtype)) return false;
  if (t.dtype == DType::kInt32) return r.fail(x->value.Mark(), "the input cannot be int32");
  if (t.dtype == DType::kFixed16) {
    if (!r.require(m, "frac", &x) || !r.int32(*x, 0, 15, &t.frac)) return false;
  } else if ((x = m.find("frac"))) {
    return r.fail(x->key_node.Mark(),
                  "'frac' is for a fixed16 input; this one is " + std::string(to_string(t.dtype)));
  }
  const bool q8 = t.dtype == DType::kInt8 || t.dtype == DType::kUint8;
  if ((x = m.find("scale"))) {
    if (!q8)
      return r.fail(x->key_node.Mark(), "'scale' is for an int8 or uint8 input; this one is " +
                                            std::string(to_string(t.dtype)));
    if (!read_scale(r, x->value, x->key_node.Mark(), "'scale'", &t.scale)) return false;
  }
  g->input.tensor = t.name;
  if ((x = m.find("frame"))) {
    Reader::Map fm;
    if (!r.map(x->value, x->key_node.Mark(), "'frame'",
               {"width", "height", "x", "y", "pixel_scale"}, &fm))
      return false;
    const Reader::Entry* f = nullptr;
    if (!r.require(fm, "width", &f) || !r.int32(*f, 1, kMaxDim, &g->input.frame_w)) return false;
    if (!r.require(fm, "height", &f) || !r.int32(*f, 1, kMaxDim, &g->input.frame_h)) return false;
    if ((f = fm.find("x")) && !r.int32(*f, 0, kMaxDim, &g->input.crop_x)) return false;
    if ((f = fm.find("y")) && !r.int32(*f, 0, kMaxDim, &g->input.crop_y)) return false;
    if ((f = fm.find("pixel_scale")) && !read_pixel_scale(r, *f, &g->input)) return false;
    if (!f && t.dtype != DType::kFixed16)
      return r.fail(fm.mark, "a " + std::string(to_string(t.dtype)) +
                                 " input read from a camera frame needs 'pixel_scale' (the "
                                 "real value of one pixel step, e.g. 1/255)");
    if (f && q8 && m.find("scale") && float(g->input.pixel_scale) != t.scale)
      return r.fail(m.find("scale")->value.Mark(),
                    "the input's scale must be the frame's pixel_scale (pixels enter as they are)");
    if (f && q8) t.scale = float(g->input.pixel_scale);
    if (t.shape.c != 1)
      return r.fail(fm.mark, "a camera frame is grey: the input needs 1 channel, not " +
                                 std::to_string(t.shape.c));
    if (int64_t(g->input.crop_x) + t.shape.w > g->input.frame_w ||
        int64_t(g->input.crop_y) + t.shape.h > g->input.frame_h)
      return r.fail(fm.mark, "the crop " + std::to_string(t.shape.w) + "x" +
                                 std::to_string(t.shape.h) + " at (" +
                                 std::to_string(g->input.crop_x) + ", " +
                                 std::to_string(g->input.crop_y) + ") does not fit in the " +
                                 std::to_string(g->input.frame_w) + "x" +
                                 std::to_string(g->input.frame_h) + " frame");
  }
  if (q8 && !(t.scale > 0))
    return r.fail(m.mark, "an " + std::string(to_string(t.dtype)) + " input needs 'scale'");
  g->tensors.push_back(t);
  return true;
}

bool read_graph(Reader& r, const YAML::Node& root, Graph* g, SourceMap* src) {
  Reader::Map m;
  if (!r.map(root, root.Mark(), "the graph",
             {"name", "dtype", "mode", "weights", "input", "nodes", "outputs"}, &m))
    return false;
  const Reader::Entry* e = nullptr;
  if (!r.require(m, "name", &e) || !r.str(*e, &g->name)) return false;
  Mode mode = Mode::kPerInputChannel;
  if ((e = m.find("mode")) && !read_mode(r, *e, &mode)) return false;
  DType dtype = DType::kFixed16;
  if ((e = m.find("dtype")) && !read_dtype(r, *e, &dtype)) return false;
  if (dtype == DType::kInt32)
    return r.fail(e->value.Mark(), "a graph cannot be int32 (only parameters can)");
  if ((e = m.find("weights"))) {
    if (!r.str(*e, &g->weights)) return false;
    const std::filesystem::path p(g->weights);
    g->weights_dir =
        p.is_absolute() ? g->weights : (std::filesystem::path(g->file).parent_path() / p).string();
    while (g->weights_dir.size() > 1 && g->weights_dir.back() == '/') g->weights_dir.pop_back();
    if (g->weights_dir.empty()) g->weights_dir = ".";
  }
  if (!r.require(m, "input", &e) || !read_input(r, *e, dtype, g)) return false;
  if (!r.require(m, "nodes", &e) || !r.seq(*e, "nodes")) return false;
  src->nodes_loc = r.loc(e->key_node);
  if (e->value.size() == 0) return r.fail(e->key_node.Mark(), "'nodes' must not be empty");
  for (const YAML::Node& y : e->value) {
    g->nodes.emplace_back();
    src->nodes.emplace_back();
    if (!read_node(r, y, &g->nodes.back(), &src->nodes.back(), mode, dtype)) return false;
  }
  if ((e = m.find("outputs"))) {
    if (!r.seq(*e, "tensor names")) return false;
    if (e->value.size() == 0) return r.fail(e->value.Mark(), "'outputs' must not be empty");
    src->outputs_given = true;
    for (const YAML::Node& o : e->value) {
      if (!o.IsScalar() || o.Scalar().empty())
        return r.fail(Reader::mark_or(o, e->value.Mark()),
                      "an output must be a tensor name" + Reader::got(o));
      if (!r.printable(o, "an output")) return false;
      g->outputs.push_back(o.Scalar());
      src->output_locs.push_back(r.loc(o));
    }
  }
  return true;
}

}  // namespace

namespace {

constexpr int kMaxExtends = 8;

// Where a second YAML document starts (0-based line and column of its first content, or of
// its "---" when it has none): a "---" or "..." marker at column 0 after the first
// document's content. Markers cannot stand at column 0 inside a document, so no parse is
// needed.
bool second_document(const std::string& text, int* line, int* col) {
  auto marker = [](const std::string& l, const char* m) {
    return l.compare(0, 3, m) == 0 &&
           (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
  };
  bool content = false, ended = false;
  int marker_line = -1;
  size_t start = 0;
  for (int n = 0; start <= text.size(); ++n) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string l = text.substr(start, end - start);
    start = end + 1;
    size_t from = 0;
    if (marker(l, "---")) {
      if (content) ended = true;
      if (ended && marker_line < 0) marker_line = n;
      from = 3;
    } else if (marker(l, "...")) {
      if (content) ended = true;
      continue;
    }
    const size_t c = l.find_first_not_of(" \t\r", from);
    if (c == std::string::npos || l[c] == '#') continue;
    if (ended) {
      *line = n;
      *col = int(c);
      return true;
    }
    content = true;
  }
  if (marker_line < 0) return false;
  *line = marker_line;
  *col = 0;
  return true;
}

bool parse_impl(const std::string& text, const std::string& file_name, int depth, Graph* g,
                std::string* err);

// Reads a regular file of at most kMaxTextBytes; err names the file.
bool read_text_file(const std::string& path, std::string* text, std::string* why) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *why = std::filesystem::exists(path, ec) ? "not a regular file" : "no such file";
    return false;
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    *why = "cannot open it";
    return false;
  }
  text->clear();
  char buf[65536];
  while (f.read(buf, sizeof buf) || f.gcount() > 0) {
    text->append(buf, size_t(f.gcount()));
    if (text->size() > kMaxTextBytes) break;  // parse_impl reports the size
  }
  return true;
}

// The files of the 'extends' chain being read (outermost first), to name a cycle.
class ExtendsChain {
 public:
  explicit ExtendsChain(const std::string& file) { files().push_back(file); }
  ~ExtendsChain() { files().pop_back(); }
  // "a.yaml -> b.yaml -> a.yaml" when base is a file of the chain, else "".
  std::string cycle_to(const std::string& base) const {
    std::error_code ec;
    const auto canon = [&](const std::string& f) {
      return std::filesystem::weakly_canonical(f, ec).string();
    };
    const std::string b = canon(base);
    for (size_t i = 0; i < files().size(); ++i)
      if (canon(files()[i]) == b) {
        std::string s;
        for (size_t k = i; k < files().size(); ++k) s += files()[k] + " -> ";
        return s + base;
      }
    return "";
  }

 private:
  static std::vector<std::string>& files() {
    thread_local std::vector<std::string> f;
    return f;
  }
};

// A graph that extends another: the base graph with a new name and, optionally, every
// accumulating node's mode or every parameter replaced (docs/graph-format.md, "extends").
bool read_extends(Reader& r, const YAML::Node& root, const std::string& file_name, int depth,
                  Graph* g) {
  Reader::Map m;
  if (!r.map(root, root.Mark(), "a graph that extends another",
             {"extends", "name", "mode", "synthetic"}, &m))
    return false;
  const Reader::Entry* e = m.find("extends");
  std::string base;
  if (!r.str(*e, &base)) return false;
  if (depth >= kMaxExtends)
    return r.fail(e->value.Mark(), "'extends' chain longer than " + std::to_string(kMaxExtends) +
                                       " graphs (a cycle?)");
  const std::filesystem::path p(base);
  const std::string path =
      p.is_absolute() ? base : (std::filesystem::path(file_name).parent_path() / p).string();
  std::string text, why;
  if (!read_text_file(path, &text, &why))
    return r.fail(e->value.Mark(), "cannot read the base graph " + path + ": " + why);
  ExtendsChain chain(file_name);
  if (const std::string cycle = chain.cycle_to(path); !cycle.empty())
    return r.fail(e->value.Mark(), "'extends' cycle: " + cycle);
  std::string base_err;
  if (!parse_impl(text, path, depth + 1, g, &base_err)) {
    r.fail(e->value.Mark(), "the base graph " + path + " has errors:");
    r.d_->append(base_err);
    return false;
  }
  g->file = file_name;
  if (!r.require(m, "name", &e) || !r.str(*e, &g->name)) return false;
  if ((e = m.find("mode"))) {
    std::string s;
    if (!r.str(*e, &s)) return false;
    const std::optional<Mode> md = mode_from_string(s);
    if (!md)
      return r.fail(e->value.Mark(),
                    "unknown mode '" + s + "' (expected per_input_channel or int32)");
    *g = with_mode(*g, *md);
  }
  if ((e = m.find("synthetic"))) {
    Reader::Map sm;
    if (!r.map(e->value, e->key_node.Mark(), "'synthetic'", {"seed", "range"}, &sm)) return false;
    const Reader::Entry* x = nullptr;
    int64_t seed = 0;
    if (!r.require(sm, "seed", &x) || !r.integer(*x, 0, UINT32_MAX, &seed)) return false;
    ParamSource src;
    src.kind = ParamSource::Kind::kSynthetic;
    src.loc = r.loc(sm.mark);
    if ((x = sm.find("range"))) {
      int64_t lo = 0, hi = 0;
      if (!x->value.IsSequence() || x->value.size() != 2)
        return r.fail(Reader::mark_or(x->value, x->key_node.Mark()),
                      "'range' must be a sequence [lo, hi]" + Reader::got(x->value));
      if (!r.integer(x->value[0], x->key_node.Mark(), "range lo", INT16_MIN, INT16_MAX, &lo) ||
          !r.integer(x->value[1], x->key_node.Mark(), "range hi", INT16_MIN, INT16_MAX, &hi))
        return false;
      if (lo > hi)
        return r.fail(x->value.Mark(),
                      "range [" + std::to_string(lo) + ", " + std::to_string(hi) + "] is empty");
      src.lo = int(lo);
      src.hi = int(hi);
    }
    // Seeds: 2i for node i's weights, 2i + 1 for its bias, offset by the given seed.
    for (size_t i = 0; i < g->nodes.size(); ++i) {
      Node& n = g->nodes[i];
      if (n.weights) {
        n.weights->src = src;
        n.weights->src.seed = uint32_t(uint64_t(seed) + 2 * i);
      }
      if (n.bias) {
        n.bias->src = src;
        n.bias->src.seed = uint32_t(uint64_t(seed) + 2 * i + 1);
      }
    }
  }
  return true;
}

bool parse_impl(const std::string& text, const std::string& file_name, int depth, Graph* g,
                std::string* err) {
  Diag d(file_name, text);
  *g = Graph{};
  g->file = file_name;
  if (text.size() > kMaxTextBytes) {
    d.error(d.loc(-1, -1), "the file is larger than " + std::to_string(kMaxTextBytes) + " bytes");
    *err = d.str();
    return false;
  }
  if (text.find('\0') != std::string::npos) {
    d.error(d.loc(-1, -1), "the file contains a NUL byte: not a text file");
    *err = d.str();
    return false;
  }
  int deep_line = 0;
  if (!nesting_ok(text, &deep_line)) {
    d.error(d.loc(deep_line, 0), "nesting too deep (more than " + std::to_string(kMaxNesting) +
                                     " levels, or indentation beyond " +
                                     std::to_string(kMaxIndent) + " columns)");
    *err = d.str();
    return false;
  }
  SourceMap src;
  bool ok = false;
  try {
    // Found by its marker, not by YAML::LoadAll: LoadAll can loop on a broken later document.
    int doc_line = 0, doc_col = 0;
    if (second_document(text, &doc_line, &doc_col)) {
      d.error(d.loc(doc_line, doc_col),
              "a second YAML document: a graph file holds one (remove the '---' before it)");
      *err = d.str();
      return false;
    }
    const YAML::Node root = YAML::Load(text);
    Reader r(&d);
    if (root.IsMap() && root["extends"])
      ok = read_extends(r, root, file_name, depth, g);
    else
      ok = read_graph(r, root, g, &src) && front::verify_graph(g, src, &d);
  } catch (const YAML::Exception& ex) {
    // yaml-cpp's messages are fine; its mark points at the offending token.
    d.error(d.loc(ex.mark.line, ex.mark.column), ex.msg);
    ok = false;
  } catch (const std::exception& ex) {
    d.error(d.loc(-1, -1), std::string("cannot read the graph: ") + ex.what());
    ok = false;
  }
  if (!ok) {
    *err = d.str();
    if (err->empty()) *err = file_name + ": error: invalid graph\n";
  }
  return ok;
}

}  // namespace

bool parse_graph_text(const std::string& text, const std::string& file_name, Graph* g,
                      std::string* err) {
  return parse_impl(text, file_name, 0, g, err);
}

bool parse_graph_file(const std::string& path, Graph* g, std::string* err) {
  std::string text, why;
  if (!read_text_file(path, &text, &why)) {
    *err = path + ": error: cannot read the graph file: " + why + "\n";
    return false;
  }
  return parse_graph_text(text, path, g, err);
}

Graph with_mode(const Graph& g, Mode m) {
  Graph out = g;
  for (Node& n : out.nodes)
    if (const OpDef* d = body_def(n); d && d->has_weights) n.mode = m;
  return out;
}

}  // namespace at
