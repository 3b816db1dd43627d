#include "flow/runner.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "emulator.h"
#include "flow/toolchain.h"
#include "memory/l3_image.h"
#include "ops/op.h"

namespace at {
namespace {

std::string number(const char* format, double v) {
  char s[32];
  std::snprintf(s, sizeof s, format, v);
  return s;
}

// The emulator's configuration: what program_command gives the gap8-emu command.
gap8emu::EmuConfig emu_config(const ProgramIo& io, const EmuOptions& emu) {
  gap8emu::EmuConfig c;
  c.fc_mhz = c.cl_mhz = emu.mhz;
  c.hyper_mbps = emu.hyper_mbps;
  c.max_cycles = emu.max_cycles;
  c.l3_file = io.l3_image;
  // The camera's settings only with a camera, as the flags give them (program_command), so
  // that both ways of running see the same configuration.
  c.camera_frames_dir = io.frames_dir;
  if (!io.frames_dir.empty()) {
    c.camera_fps = emu.camera_fps;
    c.spi_mhz = emu.spi_mhz;
  }
  c.spi_out_file = io.spi_out;
  c.device_log_file = io.device_log;
  return c;
}

// The emulator library run as the gap8-emu command runs (-q): the console as its standard
// output, a fault as its standard error, its exit code.
void run_in_process(const std::string& elf, const gap8emu::EmuConfig& config, ProcessResult* pr) {
  const gap8emu::RunResult r = gap8emu::run_elf(elf, config);
  *pr = ProcessResult{};
  pr->status = r.exit_code;
  pr->out = r.console;
  pr->err = gap8emu::stop_line(r);
  if (!pr->err.empty()) pr->err += "\n";
}

// start(), with on_wait called every 100 ms from this thread while it runs.
bool run_polled(const std::function<bool(std::string*)>& start,
                const std::function<void()>& on_wait, std::string* err) {
  if (!on_wait) return start(err);
  bool started = false;
  std::string run_err;
  std::atomic<bool> finished{false};
  std::thread runner([&] {
    started = start(&run_err);
    finished = true;
  });
  while (!finished) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    on_wait();
  }
  runner.join();
  if (!started) *err = run_err;
  return started;
}

}  // namespace

const char* to_string(Target t) {
  return t == Target::kEmu ? "emu" : "host";
}

bool program_l3_image(const Graph& g, const Compiled& c, const ref::WeightSet& w,
                      const std::vector<int16_t>& input, std::vector<uint8_t>* image,
                      std::string* err) {
  if (c.tiling.int8()) {
    // The parameters as the int8 kernels read them (packed at generate time), the input's
    // 8-bit values as bytes.
    std::vector<std::vector<uint8_t>> wv(g.nodes.size()), bv(g.nodes.size());
    for (size_t n = 0; n < g.nodes.size() && n < w.nodes.size(); ++n) {
      const NodeKernel& nk = c.tiling.nodes[n].nk;
      const OpDef& d = kernel_def(nk.kind, true);
      if (!d.has_weights) continue;
      if (!d.pack_tiled_params(nk, c.tiling.nodes[n].best, w.nodes[n].weights_i8,
                               w.nodes[n].bias_i32, &wv[n], &bv[n])) {
        *err = "node '" + g.nodes[n].name + "': its int8 parameters do not fit its kernel";
        return false;
      }
    }
    std::vector<uint8_t> in(input.size());
    for (size_t i = 0; i < input.size(); ++i) in[i] = uint8_t(input[i]);
    *image = mem::l3_image_bytes(g, c.memory, wv, bv, in);
    return true;
  }
  std::vector<std::vector<int16_t>> wv, bv;
  for (const ref::NodeParams& p : w.nodes) {
    wv.push_back(p.weights);
    bv.push_back(p.bias);
  }
  *image = mem::l3_image(g, c.memory, wv, bv, input);
  return true;
}

bool make_program(const Graph& g, Target target, const Compiled& c, const ProgramMain& main,
                  const ref::WeightSet& w, const std::vector<int16_t>& input, Program* out,
                  std::string* err) {
  *out = Program{};
  out->target = target;
  out->pmsis = c.api && c.api->pmsis();
  ProgramMain m = main;
  m.app.api = c.api;  // the application's main is written against the network's API
  if (!program_files(g, c.files, m, &out->files, err)) return false;
  return program_l3_image(g, c, w, input, &out->l3_image, err);
}

Command program_command(Target target, const std::string& program, const ProgramIo& io,
                        const EmuOptions& emu) {
  Command c;
  if (target == Target::kHost) {
    c.argv = {program};
    if (!io.l3_image.empty()) c.env.push_back("RT_L3_IMAGE=" + io.l3_image);
    if (!io.frames_dir.empty()) c.env.push_back("RT_CAMERA_FRAMES=" + io.frames_dir);
    if (!io.spi_out.empty()) c.env.push_back("RT_SPI_OUT=" + io.spi_out);
    return c;
  }
  // The configuration as gap8-emu's flags (runtime/emu/main.cc).
  const gap8emu::EmuConfig e = emu_config(io, emu);
  c.argv = {emulator_path(),
            "--fc-mhz",
            number("%g", e.fc_mhz),
            "--cl-mhz",
            number("%g", e.cl_mhz),
            "--hyper-mbps",
            number("%g", e.hyper_mbps),
            "--max-cycles",
            std::to_string(e.max_cycles)};
  auto add = [&](const char* flag, const std::string& v) {
    if (v.empty()) return;
    c.argv.push_back(flag);
    c.argv.push_back(v);
  };
  add("--l3", e.l3_file);
  if (!e.camera_frames_dir.empty()) {
    add("--frames", e.camera_frames_dir);
    add("--camera-fps", number("%.17g", e.camera_fps));
    add("--spi-mhz", number("%.17g", e.spi_mhz));
  }
  add("--spi-out", e.spi_out_file);
  add("--device-log", e.device_log_file);
  c.argv.push_back("-q");
  c.argv.push_back(program);
  return c;
}

bool check_target(Target target, std::string* err) {
  std::string why;
  if (target_available(target, &why)) return true;
  *err = why;
  return false;
}

bool build(const Program& p, const std::string& dir, Built* out, std::string* err) {
  *out = Built{};
  out->target = p.target;
  out->dir = dir;
  out->io.l3_image = dir + "/l3.bin";
  // write_files makes the folder and is the one way the files reach the disk.
  if (!write_files(dir, {{"l3.bin", std::string(p.l3_image.begin(), p.l3_image.end())}}, err) ||
      !write_files(dir + "/src", p.files, err))
    return false;
  const auto t0 = std::chrono::steady_clock::now();
  if (!build_program(p.target, p.pmsis, dir + "/src", p.files, dir, &out->program, err))
    return false;
  out->build_ms = ms_since(t0);
  return true;
}

bool run(const Built& b, const EmuOptions& emu, const std::string& what,
         const std::function<void()>& on_wait, Ran* out, std::string* err) {
  *out = Ran{};
  if (b.target == Target::kEmu && !check_target(b.target, err)) return false;
  const auto t0 = std::chrono::steady_clock::now();
  ProcessResult* pr_out = &out->process;
  std::function<bool(std::string*)> start;
  if (b.target == Target::kEmu && emu.in_process) {
    start = [&](std::string*) {
      run_in_process(b.program, emu_config(b.io, emu), pr_out);
      return true;
    };
  } else {
    const Command c = program_command(b.target, b.program, b.io, emu);
    start = [&, c](std::string* e) { return run_process(c.argv, c.env, b.dir, pr_out, e); };
  }
  if (!run_polled(start, on_wait, err)) return false;
  out->run_ms = ms_since(t0);
  const ProcessResult& pr = out->process;
  if (pr.status != 0) {
    *err = what + (b.target == Target::kHost ? " failed on the host" : " failed on gap8-emu") +
           " (exit " + std::to_string(pr.status) + "):\n" + pr.out + pr.err;
    return false;
  }
  return true;
}

}  // namespace at
