#include "app/camera_app.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <thread>

#include "app/spi_message.h"
#include "codegen/app_main_emit.h"
#include "flow/process.h"
#include "flow/toolchain.h"
#include "ref/input.h"
#include "ref/weights.h"

namespace at::app {
namespace fs = std::filesystem;
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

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

}  // namespace

bool run_camera_app(const Graph& g, const CameraAppOptions& opt, CameraAppResult* out,
                    std::string* err) {
  *out = CameraAppResult{};
  const size_t n = opt.frames.size();
  if (n == 0) {
    *err = "autotiler: error: no frames to run\n";
    return false;
  }
  if (opt.target == at::Target::kEmu) {
    std::string why;
    if (!target_available(at::Target::kEmu, &why)) {
      *err = why;
      return false;
    }
  }
  Compiled c;
  if (!compile_graph(g, opt.compile, &c, err)) return false;
  AppMainOptions am;
  am.source_name =
      opt.compile.source_name.empty() ? source_name_for(g.file) : opt.compile.source_name;
  am.nb_frames = int(n);
  GeneratedFile main_c;
  if (!emit_app_main(g, am, &main_c, err)) return false;
  for (GeneratedFile& f : c.files)
    if (f.name == "main.c") f = main_c;

  ref::WeightSet ws;
  if (!ref::load_weights(g, opt.weights_dir, &ws, err)) return false;
  std::vector<std::vector<int16_t>> wv, bv;
  for (const ref::NodeParams& p : ws.nodes) {
    wv.push_back(p.weights);
    bv.push_back(p.bias);
  }
  const std::vector<uint8_t> image = l3_image(g, c.memory, wv, bv, {});

  WorkDir work;
  if (!work.open(opt.work_dir, "autotiler-app", false, err)) return false;
  const std::string& dir = work.path();
  if (!opt.work_dir.empty() && !write_files(dir, {}, err)) return false;
  if (!write_files(dir + "/src", c.files, err)) return false;
  const std::string l3_path = dir + "/l3.bin", spi_path = dir + "/spi.bin",
                    log_path = dir + "/devices.log", frames_dir = dir + "/frames";
  if (!write_file(l3_path, std::string(image.begin(), image.end()))) {
    *err = "cannot write " + l3_path;
    return false;
  }
  // The camera's folder: the frames as frame_<k>.pgm links, so both camera
  // implementations see exactly this order.
  std::error_code ec;
  fs::remove_all(frames_dir, ec);
  fs::create_directories(frames_dir, ec);
  for (size_t k = 0; k < n && !ec; ++k)
    fs::create_symlink(fs::absolute(opt.frames[k], ec),
                       frames_dir + "/frame_" + std::to_string(k) + ".pgm", ec);
  if (ec) {
    *err = frames_dir + ": cannot link the frames: " + ec.message();
    return false;
  }

  auto t0 = std::chrono::steady_clock::now();
  std::string program;
  if (!build_program(opt.target, dir + "/src", c.files, dir, &program, err)) return false;
  out->build_ms = ms_since(t0);

  std::vector<std::string> argv, env;
  if (opt.target == at::Target::kHost) {
    argv = {program};
    env = {"RT_L3_IMAGE=" + l3_path, "RT_CAMERA_FRAMES=" + frames_dir, "RT_SPI_OUT=" + spi_path};
  } else {
    char mhz[32], mbps[32], fps[32], spi[32];
    std::snprintf(mhz, sizeof mhz, "%g", opt.mhz);
    std::snprintf(mbps, sizeof mbps, "%g", opt.hyper_mbps);
    std::snprintf(fps, sizeof fps, "%.17g", opt.camera_fps);
    std::snprintf(spi, sizeof spi, "%.17g", opt.spi_mhz);
    // Enough for n frames at 2 s of simulated time each, and at least the flow's default.
    const uint64_t max_cycles =
        opt.max_cycles ? opt.max_cycles
                       : std::max<uint64_t>(2000000000ull, uint64_t(opt.mhz * 1e6 * 2.0 * n));
    argv = {emulator_path(),
            "--fc-mhz",
            mhz,
            "--cl-mhz",
            mhz,
            "--hyper-mbps",
            mbps,
            "--max-cycles",
            std::to_string(max_cycles),
            "--l3",
            l3_path,
            "--frames",
            frames_dir,
            "--camera-fps",
            fps,
            "--spi-mhz",
            spi,
            "--spi-out",
            spi_path,
            "--device-log",
            log_path,
            "-q",
            program};
  }
  t0 = std::chrono::steady_clock::now();
  ProcessResult pr;
  bool started = false;
  std::string run_err;
  std::atomic<bool> finished{false};
  std::thread runner([&] {
    started = run_process(argv, env, dir, &pr, &run_err);
    finished = true;
  });
  while (!finished) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (opt.on_progress) {
      const auto sz = fs::file_size(spi_path, ec);
      if (!ec) opt.on_progress(int64_t(sz / kSpiMessageBytes));
    }
  }
  runner.join();
  out->run_ms = ms_since(t0);
  if (!started) {
    *err = run_err;
    return false;
  }
  out->console = pr.out;
  if (pr.status != 0) {
    *err = std::string("the camera application failed ") +
           (opt.target == at::Target::kHost ? "on the host" : "on gap8-emu") + " (exit " +
           std::to_string(pr.status) + "):\n" + pr.out + pr.err;
    return false;
  }
  const size_t fb = pr.out.find("frame buffers ");
  if (fb != std::string::npos) out->frame_buffers = std::atoi(pr.out.c_str() + fb + 14);
  if (pr.out.find("done\n") == std::string::npos) {
    *err = "the camera application did not finish (no 'done' line):\n" + pr.out + pr.err;
    return false;
  }
  std::string spi_bytes;
  std::vector<SpiMessage> msgs;
  if (!read_file(spi_path, &spi_bytes) ||
      !decode_spi_messages(std::vector<uint8_t>(spi_bytes.begin(), spi_bytes.end()), &msgs) ||
      msgs.size() != n) {
    *err = spi_path + ": the SPI record does not hold " + std::to_string(n) + " messages";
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
  if (opt.target == at::Target::kEmu) {
    std::string log;
    if (!read_file(log_path, &log) || !parse_device_log(log, &out->frames, err)) {
      if (err->empty()) *err = log_path + ": cannot read the device log";
      return false;
    }
    out->timed = true;
    out->fc_hz = opt.mhz * 1e6;
  }
  return true;
}

double measured_fps(const CameraAppResult& r) {
  if (!r.timed || r.frames.empty()) return 0;
  const double t0 = double(r.frames.front().result_cycle) / r.fc_hz;
  if (r.frames.size() == 1) return t0 > 0 ? 1.0 / t0 : 0;
  const double t1 = double(r.frames.back().result_cycle) / r.fc_hz;
  return t1 > t0 ? double(r.frames.size() - 1) / (t1 - t0) : 0;
}

}  // namespace at::app
