#include "app/camera_app.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/spi_message.h"
#include "flow/runner.h"
#include "ref/weights.h"
#include "tiling/fuse8.h"

namespace at::app {
namespace fs = std::filesystem;
namespace {

// The emulator's device log (runtime/emu/camera.cc, spi.cc).
bool parse_device_log(const std::string& text, std::vector<CameraFrameResult>* fr,
                      std::string* err) {
  std::istringstream lines(text);
  std::string line;
  size_t cams = 0, spis = 0;
  while (std::getline(lines, line)) {
    std::istringstream is(line);
    std::string dev, name, w[4];
    unsigned long long k = 0, bytes = 0, q = 0, s = 0, d = 0;
    if (!(is >> dev)) continue;
    if (dev == "camera" && (is >> k >> name >> w[0] >> q >> w[1] >> s >> w[2] >> d) && k == cams &&
        k < fr->size()) {
      (*fr)[k].capture_queued = q, (*fr)[k].capture_start = s, (*fr)[k].capture_done = d;
      ++cams;
    } else if (dev == "spi" && (is >> k >> w[3] >> bytes >> w[0] >> q >> w[1] >> s >> w[2] >> d) &&
               k == spis && k < fr->size()) {
      (*fr)[k].result_cycle = d;
      ++spis;
    } else {
      *err = "cannot parse the emulator's device log line: " + line;
      return false;
    }
  }
  if (cams != fr->size() || spis != fr->size()) {
    *err = "the device log has " + std::to_string(cams) + " captures and " + std::to_string(spis) +
           " SPI sends for " + std::to_string(fr->size()) + " frames";
    return false;
  }
  return true;
}

// The camera's folder: the frames as frame_<k>.pgm links, so both camera implementations
// (the host runtime's and the emulator's) see exactly this order.
bool link_frames(const std::vector<std::string>& frames, const std::string& dir, std::string* err) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  for (size_t k = 0; k < frames.size() && !ec; ++k)
    fs::create_symlink(fs::absolute(frames[k], ec), dir + "/frame_" + std::to_string(k) + ".pgm",
                       ec);
  if (!ec) return true;
  *err = dir + ": cannot link the frames: " + ec.message();
  return false;
}

// Enough for n frames at 2 s of simulated time each, and at least the flow's default.
EmuOptions emu_options(const CameraAppOptions& opt) {
  EmuOptions e = opt.emu;
  e.max_cycles = std::max<uint64_t>(e.max_cycles, uint64_t(e.mhz * 1e6 * 2.0 * opt.frames.size()));
  return e;
}

// The frames' outputs from the SPI record, and on the emulator their stamps from the
// device log.
bool read_results(const CameraAppOptions& opt, const Built& b, const ProcessResult& pr,
                  CameraAppResult* out, std::string* err) {
  const size_t n = opt.frames.size();
  const std::string& console = pr.out;
  out->console = console;
  const size_t fb = console.find("frame buffers ");
  if (fb != std::string::npos) out->frame_buffers = std::atoi(console.c_str() + fb + 14);
  if (console.find("done\n") == std::string::npos) {
    *err = "the camera application did not finish (no 'done' line):\n" + pr.out + pr.err;
    return false;
  }
  std::string spi_bytes;
  std::vector<SpiMessage> msgs;
  if (!read_file(b.io.spi_out, &spi_bytes) ||
      !decode_spi_messages(std::vector<uint8_t>(spi_bytes.begin(), spi_bytes.end()), &msgs) ||
      msgs.size() != n) {
    *err = b.io.spi_out + ": the SPI record does not hold " + std::to_string(n) + " messages";
    return false;
  }
  out->frames.resize(n);
  for (size_t k = 0; k < n; ++k) {
    if (msgs[k].seq != uint16_t(k)) {
      *err = "SPI message " + std::to_string(k) + " carries frame number " +
             std::to_string(msgs[k].seq);
      return false;
    }
    out->frames[k].out.steering = msgs[k].steering;
    out->frames[k].out.collision = msgs[k].collision;
    out->frames[k].infer_cycles = msgs[k].infer;
  }
  if (b.target != at::Target::kEmu) return true;
  std::string log;
  if (!read_file(b.io.device_log, &log) || !parse_device_log(log, &out->frames, err)) {
    if (err->empty()) *err = b.io.device_log + ": cannot read the device log";
    return false;
  }
  out->timed = true;
  out->fc_hz = opt.emu.mhz * 1e6;
  return true;
}

}  // namespace

bool run_camera_app(const Graph& given, const CameraAppOptions& opt, CameraAppResult* out,
                    std::string* err) {
  *out = CameraAppResult{};
  std::vector<int> origin;  // int8: epilogues fused (tiling/fuse8.h); the weights follow
  const Graph g = fuse_int8_epilogues(given, &origin);
  if (opt.frames.empty()) {
    *err = "autotiler: error: no frames to run\n";
    return false;
  }
  if (!check_target(opt.target, err)) return false;
  ProgramMain main;  // the camera application's loop, not the network's per-layer main
  main.camera = true;
  main.app.source_name =
      opt.compile.source_name.empty() ? source_name_for(g.file) : opt.compile.source_name;
  main.app.nb_frames = int(opt.frames.size());
  main.app.steering = opt.steering;
  main.app.collision = opt.collision;
  ref::WeightSet ws;
  Compiled c;
  Program program;
  if (!ref::load_weights(g, opt.weights_dir, &ws, err) || !compile_graph(g, opt.compile, &c, err) ||
      !make_program(g, opt.target, c, main, ws, {}, &program, err))
    return false;
  WorkDir work;
  Built built;
  if (!work.open(opt.work_dir, "autotiler-app", false, err) ||
      !build(program, work.path(), &built, err))
    return false;
  out->build_ms = built.build_ms;
  built.io.frames_dir = built.dir + "/frames";
  built.io.spi_out = built.dir + "/spi.bin";
  if (opt.target == at::Target::kEmu) built.io.device_log = built.dir + "/devices.log";
  if (!link_frames(opt.frames, built.io.frames_dir, err)) return false;
  std::function<void()> on_wait;
  if (opt.on_progress)
    on_wait = [&] {
      std::error_code ec;
      const auto sz = fs::file_size(built.io.spi_out, ec);
      if (!ec) opt.on_progress(int64_t(sz / kSpiMessageBytes));
    };
  Ran ran;
  if (!run(built, emu_options(opt), "the camera application", on_wait, &ran, err)) return false;
  out->run_ms = ran.run_ms;
  return read_results(opt, built, ran.process, out, err);
}

double measured_fps(const CameraAppResult& r) {
  if (!r.timed || r.frames.empty()) return 0;
  const double t0 = double(r.frames.front().result_cycle) / r.fc_hz;
  if (r.frames.size() == 1) return t0 > 0 ? 1.0 / t0 : 0;
  const double t1 = double(r.frames.back().result_cycle) / r.fc_hz;
  return t1 > t0 ? double(r.frames.size() - 1) / (t1 - t0) : 0;
}

}  // namespace at::app
