#include "flow/runner.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "flow/toolchain.h"
#include "memory/l3_image.h"

namespace at {
namespace {

std::string number(const char* format, double v) {
  char s[32];
  std::snprintf(s, sizeof s, format, v);
  return s;
}

// run_process, with on_wait called every 100 ms from this thread while the command runs.
bool run_polled(const Command& c, const std::string& dir, const std::function<void()>& on_wait,
                ProcessResult* pr, std::string* err) {
  if (!on_wait) return run_process(c.argv, c.env, dir, pr, err);
  bool started = false;
  std::string run_err;
  std::atomic<bool> finished{false};
  std::thread runner([&] {
    started = run_process(c.argv, c.env, dir, pr, &run_err);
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

bool make_program(const Graph& g, Target target, const Compiled& c, const ProgramMain& main,
                  const ref::WeightSet& w, const std::vector<int16_t>& input, Program* out,
                  std::string* err) {
  *out = Program{};
  out->target = target;
  if (!program_files(g, c.files, main, &out->files, err)) return false;
  std::vector<std::vector<int16_t>> wv, bv;
  for (const ref::NodeParams& p : w.nodes) {
    wv.push_back(p.weights);
    bv.push_back(p.bias);
  }
  out->l3_image = mem::l3_image(g, c.memory, wv, bv, input);
  return true;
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
  const std::string mhz = number("%g", emu.mhz);
  c.argv = {emulator_path(),
            "--fc-mhz",
            mhz,
            "--cl-mhz",
            mhz,
            "--hyper-mbps",
            number("%g", emu.hyper_mbps),
            "--max-cycles",
            std::to_string(emu.max_cycles)};
  auto add = [&](const char* flag, const std::string& v) {
    if (v.empty()) return;
    c.argv.push_back(flag);
    c.argv.push_back(v);
  };
  add("--l3", io.l3_image);
  if (!io.frames_dir.empty()) {
    add("--frames", io.frames_dir);
    add("--camera-fps", number("%.17g", emu.camera_fps));
    add("--spi-mhz", number("%.17g", emu.spi_mhz));
  }
  add("--spi-out", io.spi_out);
  add("--device-log", io.device_log);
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
  // The one writer: the folder, the image, then the sources.
  if (!write_files(dir, {{"l3.bin", std::string(p.l3_image.begin(), p.l3_image.end())}}, err) ||
      !write_files(dir + "/src", p.files, err))
    return false;
  const auto t0 = std::chrono::steady_clock::now();
  if (!build_program(p.target, dir + "/src", p.files, dir, &out->program, err)) return false;
  out->build_ms = ms_since(t0);
  return true;
}

bool run(const Built& b, const EmuOptions& emu, const std::string& what,
         const std::function<void()>& on_wait, Ran* out, std::string* err) {
  *out = Ran{};
  if (b.target == Target::kEmu && !check_target(b.target, err)) return false;
  const auto t0 = std::chrono::steady_clock::now();
  if (!run_polled(program_command(b.target, b.program, b.io, emu), b.dir, on_wait, &out->process,
                  err))
    return false;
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
