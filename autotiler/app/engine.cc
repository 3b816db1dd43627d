#include "app/engine.h"

#include <chrono>
#include <cmath>

#include "app/camera_app.h"
#include "ref/executor.h"
#include "ref/input.h"
#include "ref/int8_executor.h"

namespace at::app {
namespace {

// By Target, in --help order.
const char* const kTargetNames[] = {"ref", "host", "emu"};

class RefEngine : public Engine {
 public:
  RefEngine(const Graph& g, const ref::WeightSet& w, const OutputMap& m) : g_(g), w_(w), m_(m) {}
  bool infer(const std::vector<int16_t>& input, Inference* r, std::string* err) override {
    const auto t0 = std::chrono::steady_clock::now();
    ref::RefResult rr;
    if (ref::is_int8_graph(g_)) {
      // The integer reference; its 8-bit values as the programs send them.
      ref::Int8Result r8;
      if (!ref::run_int8(g_, w_, std::vector<int32_t>(input.begin(), input.end()), &r8, err))
        return false;
      for (const std::vector<int32_t>& o : r8.outputs) rr.outputs.emplace_back(o.begin(), o.end());
    } else if (!ref::run_reference(g_, w_, input, &rr, err)) {
      return false;
    }
    r->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto value = [&](int i) {
      const int p = g_.producer(g_.outputs[size_t(i)]);
      return p < 0 ? input[0] : rr.outputs[size_t(p)][0];
    };
    r->out.steering = value(m_.steering);
    r->out.collision = value(m_.collision);
    return true;
  }

 private:
  const Graph& g_;
  const ref::WeightSet& w_;
  OutputMap m_;
};

}  // namespace

bool map_outputs(const Graph& g, OutputMap* m, std::string* err, const std::string& steering,
                 const std::string& collision) {
  *m = OutputMap{};
  for (size_t i = 0; i < g.outputs.size(); ++i) {
    const Tensor* t = g.tensor(g.outputs[i]);
    if (!t || t->shape.elems() != 1) continue;
    const bool q8 = t->dtype == DType::kInt8 || t->dtype == DType::kUint8;
    const double unit = q8 ? double(t->scale) : std::ldexp(1.0, -t->frac);
    if (t->name == steering)
      m->steering = int(i), m->steering_frac = t->frac, m->steering_scale = unit;
    if (t->name == collision)
      m->collision = int(i), m->collision_frac = t->frac, m->collision_scale = unit;
  }
  if (m->steering < 0 || m->collision < 0) {
    *err = g.file + ": error: the graph needs two one-element outputs named '" + steering +
           "' and '" + collision + "' (the steering and collision heads)\n";
    return false;
  }
  return true;
}

std::unique_ptr<Engine> make_ref_engine(const Graph& g, const ref::WeightSet& w,
                                        const OutputMap& m) {
  return std::make_unique<RefEngine>(g, w, m);
}

bool parse_target(const std::string& s, Target* t) {
  for (int i = 0; i < 3; ++i)
    if (s == kTargetNames[i]) {
      *t = Target(i);
      return true;
    }
  return false;
}

const char* to_string(Target t) {
  return kTargetNames[int(t)];
}

bool make_engine(Target t, const Graph& g, const ref::WeightSet& w, const std::string& weights_dir,
                 const OutputMap& m, std::unique_ptr<Engine>* e, std::string* err) {
  (void)weights_dir;
  if (t == Target::kRef) {
    *e = make_ref_engine(g, w, m);
    return true;
  }
  *err = std::string("autotiler: error: target '") + to_string(t) +
         "' runs whole frame lists (run_frames), not single frames\n";
  return false;
}

bool run_frames(Target t, const Graph& g, const ref::WeightSet& w, const OutputMap& m,
                const std::vector<std::string>& paths, const FramesOptions& opt, FramesRun* out,
                std::string* err) {
  *out = FramesRun{};
  if (t == Target::kRef) {
    RefEngine e(g, w, m);
    for (size_t i = 0; i < paths.size(); ++i) {
      std::vector<int16_t> x;
      Inference r;
      if (!ref::load_input(g, paths[i], &x, err) || !e.infer(x, &r, err)) return false;
      out->frames.push_back(r);
      if (opt.on_progress) opt.on_progress(int64_t(i + 1));
    }
    return true;
  }
  CameraAppOptions o;
  o.target = t == Target::kEmu ? at::Target::kEmu : at::Target::kHost;
  o.compile.source_name = source_name_for(g.file);
  o.weights_dir = opt.weights_dir;
  o.frames = paths;
  o.steering = g.outputs[size_t(m.steering)];
  o.collision = g.outputs[size_t(m.collision)];
  o.emu = opt.emu;
  o.on_progress = opt.on_progress;
  CameraAppResult r;
  if (!run_camera_app(g, o, &r, err)) {
    if (!err->empty() && err->back() != '\n') *err += "\n";
    return false;
  }
  out->timed = r.timed;
  out->frame_buffers = r.frame_buffers;
  out->fc_hz = r.fc_hz;
  out->build_ms = r.build_ms;
  out->run_ms = r.run_ms;
  for (const CameraFrameResult& f : r.frames) {
    Inference i;
    i.out = f.out;
    // The emulator's FC timer counts FC cycles; the host's counts nanoseconds.
    i.seconds = double(f.infer_cycles) / (r.timed ? r.fc_hz : 1e9);
    out->frames.push_back(i);
    out->capture_queued.push_back(f.capture_queued);
    out->capture_done.push_back(f.capture_done);
    out->result.push_back(f.result_cycle);
  }
  return true;
}

}  // namespace at::app
