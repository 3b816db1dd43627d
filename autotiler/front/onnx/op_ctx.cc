#include "front/onnx/op_ctx.h"

namespace at::onnx_in {

const std::string& ConvertState::resolve(const std::string& name) const {
  auto it = alias.find(name);
  return it == alias.end() ? name : it->second;
}

const Val* OpCtx::val(int k) const {
  // The name's own entry: an alias has its own ONNX shape.
  auto it = s_->vals.find(node.input(k));
  return it == s_->vals.end() ? nullptr : &it->second;
}

bool OpCtx::need(int k, const char* what, const Val** v) {
  if (!has_input(k))
    return error(std::string("the ") + what + " (input " + std::to_string(k) + ") is missing");
  *v = val(k);
  if (!*v) return error("input " + quoted(node.input(k)) + " has no known shape");
  return true;
}

bool OpCtx::need_const(int k, const char* what, const Dense** v) {
  const Val* x;
  if (!need(k, what, &x)) return false;
  if (!x->constant)
    return error(std::string("the ") + what + " " + quoted(node.input(k)) +
                 " must be an initializer or a constant (computed tensors are not supported "
                 "here)");
  *v = &*x->constant;
  return true;
}

bool OpCtx::need_tensor(int k, const Dims** dims) {
  const Val* x;
  if (!need(k, "data input", &x)) return false;
  if (x->constant)
    return error("input " + quoted(node.input(k)) +
                 " is a constant; the op is supported on computed tensors only");
  *dims = &x->dims;
  return true;
}

bool OpCtx::need_map(int k, const Dims** dims) {
  const Val* x = nullptr;
  const Dims* d;
  if (!need_tensor(k, &d)) return false;
  x = val(k);
  if (x->dims.size() != 4)
    return error("input " + quoted(node.input(k)) + " has shape " + dims_str(x->dims) + "; " +
                 node.op_type() + " needs [1,C,H,W] (2-D, batch 1)");
  *dims = &x->dims;
  return true;
}

bool OpCtx::get_int(const char* name, int64_t* v) {
  std::string why;
  return attrs.get_int(name, v, &why) || error(why);
}
bool OpCtx::get_ints(const char* name, std::vector<int64_t>* v) {
  std::string why;
  return attrs.get_ints(name, v, &why) || error(why);
}
bool OpCtx::get_float(const char* name, float* v) {
  std::string why;
  return attrs.get_float(name, v, &why) || error(why);
}
bool OpCtx::get_string(const char* name, std::string* v) {
  std::string why;
  return attrs.get_string(name, v, &why) || error(why);
}
bool OpCtx::get_tensor(const char* name, Dense* v) {
  std::string why;
  return attrs.get_tensor(name, v, &why) || error(why);
}

bool OpCtx::at_most_outputs(int k) {
  for (int i = k; i < node.output_size(); ++i)
    if (!node.output(i).empty())
      return error("output " + std::to_string(i) + " (" + quoted(node.output(i)) +
                   ") is not supported; only the first " + std::to_string(k) +
                   (k == 1 ? " output is" : " outputs are"));
  return true;
}

void OpCtx::set_output(int k, Dims dims) {
  s_->vals[node.output(k)] = Val{std::move(dims), {}};
}

void OpCtx::set_constant(int k, Dense v) {
  Dims d = v.dims;
  s_->vals[node.output(k)] = Val{std::move(d), std::move(v)};
}

void OpCtx::set_alias(int k, const std::string& of, Dims dims) {
  s_->alias[node.output(k)] = of;
  s_->vals[node.output(k)] = Val{std::move(dims), {}};
}

Layer& OpCtx::emit(LayerKind kind, int out) {
  Layer l;
  l.kind = kind;
  l.src = ref_;
  if (has_input(0)) l.inputs.push_back(input(0));
  l.output = node.output(out);
  s_->out.layers.push_back(std::move(l));
  return s_->out.layers.back();
}

bool OpCtx::finish() {
  if (const onnx::AttributeProto* a = attrs.unread())
    return error("attribute " + quoted(a->name()) + " is not supported");
  return true;
}

}  // namespace at::onnx_in
