// autotiler stream GRAPH --weights DIR --frames DIR: a camera-fed run of a DroNet-like graph:
// per frame the raw outputs, the collision probability and the filtered DroNet commands;
// then the frame rate achieved with double-buffered acquisition (app/acquisition.h).
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <ostream>

#include "app/acquisition.h"
#include "app/control.h"
#include "app/csv.h"
#include "app/metrics.h"
#include "app/progress.h"
#include "app/session.h"
#include "app/spi_message.h"
#include "cli/args.h"
#include "cli/common.h"

namespace at::cli {
namespace {

// Results per second from the SPI stamps of the emulator run.
double measured(const app::FramesRun& r) {
  const size_t n = r.result.size();
  if (n == 0 || r.fc_hz <= 0) return 0;
  if (n == 1) return r.result[0] ? r.fc_hz / double(r.result[0]) : 0;
  return double(n - 1) * r.fc_hz / double(r.result[n - 1] - r.result[0]);
}

}  // namespace

int cmd_stream(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args a("stream",
         "Feeds the frame_N.pgm files of a folder, in order, to a DroNet-like graph as a camera\n"
         "would, and prints per frame the raw outputs, the collision probability\n"
         "sigmoid(logit), the low-pass filtered probability and steering (a = 0.7) and the\n"
         "commands derived from them: forward velocity v_max (1 - p), 0 when p > 0.7, and\n"
         "yaw (pi/2) s. Then the frame rate achieved with double-buffered acquisition: the\n"
         "camera captures frame k+1 while frame k is inferred. On emu (the generated camera\n"
         "application on gap8-emu's HiMax camera and SPI devices) the rate is measured from\n"
         "the cycle stamps of the captures and SPI sends, with the model\n"
         "min(camera fps, 1 / (inference + SPI send)) beside it; on ref and host, the model\n"
         "(docs/app.md).");
  std::string graph, weights, frames_dir, target_name = "ref", mode, csv;
  std::string fps_s = "60", compute_s, spi_s = "10", vmax_s = "1", mhz_s = "50";
  bool no_progress = false, progress = false;
  a.positional("GRAPH", "graph file (docs/graph-format.md)", &graph);
  a.option("--weights", "DIR", "directory the graph's weight files are read from", &weights);
  a.option("--frames", "DIR", "folder of frame_N.pgm camera frames", &frames_dir);
  a.option("--target", "T", "ref (reference executor, default), host or emu (generated code)",
           &target_name);
  a.option("--camera-fps", "F", "camera frame rate, frames per second (default 60, the HiMax max)",
           &fps_s);
  a.option("--compute-ms", "MS",
           "model each inference as taking MS milliseconds instead of the measured time\n"
           "(wall clock for ref/host, emulated for emu; the emu measurement is unaffected)",
           &compute_s);
  a.option("--spi-mhz", "M", "SPI clock to the drone's MCU, MHz (default 10)", &spi_s);
  a.option("--mhz", "F", "emu: FC and cluster clock in MHz (default 50, the paper's)", &mhz_s);
  a.option("--v-max", "V", "forward velocity with no obstacle, m/s (default 1)", &vmax_s);
  a.option("--csv", "FILE", "also write the per-frame results to FILE (CSV)", &csv);
  a.option("--mode", "MODE", "override the arithmetic mode: per_input_channel or int32", &mode);
  a.flag("--progress", "progress on stderr even when it is not a terminal", &progress);
  a.flag("--no-progress", "no progress on stderr, not even on a terminal", &no_progress);
  a.epilog(
      "example:\n"
      "  autotiler stream graphs/dronet.yaml --weights ../shared/pulp-dronet-v1/weights \\\n"
      "      --frames ../shared/himax-dev/test_2 --camera-fps 30 --compute-ms 166.7\n");
  if (int rc = a.parse(args, out, err); rc >= 0) return rc;
  if (int rc = a.check_applies({{"--mhz", target_name == "emu", "with --target emu"}}, err);
      rc >= 0)
    return rc;
  double fps = 0, compute = -1, spi_mhz = 0, vmax = 0, mhz = 0;
  if (frames_dir.empty()) {
    err << "autotiler stream: --frames DIR is required\n" << a.usage();
    return 2;
  }
  if (!parse_real(fps_s, 1e-3, 1e6, &fps)) {
    err << "autotiler stream: --camera-fps: expected a number in [0.001, 1e6], not '" << fps_s
        << "'\n";
    return 2;
  }
  if (!compute_s.empty() && !parse_real(compute_s, 0, 1e9, &compute)) {
    err << "autotiler stream: --compute-ms: expected a number >= 0, not '" << compute_s << "'\n";
    return 2;
  }
  if (!parse_real(spi_s, 1e-3, 1e4, &spi_mhz)) {
    err << "autotiler stream: --spi-mhz: expected a number in [0.001, 1e4], not '" << spi_s
        << "'\n";
    return 2;
  }
  if (!parse_real(mhz_s, 1, 1000, &mhz)) {
    err << "autotiler stream: --mhz: expected a number in [1, 1000], not '" << mhz_s << "'\n";
    return 2;
  }
  if (!parse_real(vmax_s, 0, 1e3, &vmax)) {
    err << "autotiler stream: --v-max: expected a number in [0, 1000], not '" << vmax_s << "'\n";
    return 2;
  }
  app::SessionOptions so;
  so.label = "stream";
  so.frames_dir = frames_dir;
  so.weights_dir = weights;
  so.csv = csv;
  so.csv_header = {"frame",      "steering_raw",   "collision_raw", "collision_probability",
                   "p_filtered", "s_filtered",     "velocity_m_s",  "yaw_rad",
                   "stop",       "infer_start_ms", "result_ms",     "emu_in_l2_ms",
                   "emu_sent_ms"};
  so.run.emu.camera_fps = fps;
  so.run.emu.spi_mhz = spi_mhz;
  so.run.emu.mhz = mhz;
  so.tty = app::stderr_is_tty();
  so.progress = app::show_progress(so.tty, progress, no_progress);
  if (!app::set_target(target_name, &so, err)) return 2;
  if (so.target == app::Target::kEmu && fps > 60) {
    err << "autotiler stream: --camera-fps: the HiMax camera of gap8-emu runs at up to 60 fps\n";
    return 2;
  }
  app::Session session;
  if (int rc = load_graph(graph, mode, &session.graph, err); rc >= 0) return rc;
  if (!app::run_session(so, err, &session)) return 1;
  const Graph& g = session.graph;
  const std::vector<app::Frame>& frames = session.frames;

  // The SPI send is the one part of the loop that is not overlapped with anything.
  const double spi_s_per_frame = double(app::kSpiMessageBytes) * 8.0 / (spi_mhz * 1e6);
  app::AcquisitionModel acq(fps, spi_s_per_frame);
  app::ControlParams cp;
  cp.v_max = vmax;
  app::CommandFilter filter(cp);
  double compute_sum = 0;
  const double hz = session.run.fc_hz;
  auto ms = [&](uint64_t cyc) { return double(cyc) / hz * 1e3; };
  Table t({"frame", "steering", "collision", "prob", "p_filt", "s_filt", "v m/s", "yaw rad", "stop",
           session.run.timed ? "in L2 ms" : "model ms",
           session.run.timed ? "sent ms" : "result ms"});
  int64_t camera_waits = 0;  // measured: frames whose capture ended after the loop was ready
  for (size_t i = 0; i < frames.size(); ++i) {
    const app::Inference& r = session.run.frames[i];
    const double T = compute >= 0 ? compute * 1e-3 : r.seconds;
    compute_sum += T;
    const app::FrameTiming& ft = acq.add(T);
    if (session.run.timed && i > 0 &&
        session.run.capture_done[i] >
            session.run.capture_queued[i] + uint64_t(session.run.frames[i - 1].seconds * hz))
      ++camera_waits;
    const double prob = app::sigmoid(session.heads.collision_value(r.out.collision));
    const app::Command c = filter.step(prob, session.heads.steering_value(r.out.steering));
    const std::string t_in = session.run.timed ? fixed(ms(session.run.capture_done[i]), 3)
                                               : fixed(ft.infer_start * 1e3, 3);
    const std::string t_out =
        session.run.timed ? fixed(ms(session.run.result[i]), 3) : fixed(ft.result * 1e3, 3);
    t.row({frames[i].name, std::to_string(r.out.steering), std::to_string(r.out.collision),
           fixed(prob, 4), fixed(c.p, 4), fixed(c.s, 4), fixed(c.velocity, 3), fixed(c.yaw, 4),
           c.stop ? "1" : "0", t_in, t_out});
    if (session.csv.is_open())
      app::csv_row(
          session.csv.stream(),
          {frames[i].name, std::to_string(r.out.steering), std::to_string(r.out.collision),
           fixed(prob, 6), fixed(c.p, 6), fixed(c.s, 6), fixed(c.velocity, 6), fixed(c.yaw, 6),
           c.stop ? "1" : "0", fixed(ft.infer_start * 1e3, 3), fixed(ft.result * 1e3, 3),
           session.run.timed ? fixed(ms(session.run.capture_done[i]), 3) : "",
           session.run.timed ? fixed(ms(session.run.result[i]), 3) : ""});
  }
  if (!app::close_csv(so, &session, err)) return 1;

  const double T = compute_sum / double(frames.size());
  out << "graph " << g.name << ", target " << app::to_string(so.target) << ", " << frames.size()
      << " frames\n\n";
  t.print(out);
  out << "\ncamera " << fixed(fps, 3) << " fps (a frame every " << fixed(1e3 / fps, 3)
      << " ms), inference " << fixed(T * 1e3, 3) << " ms/frame ("
      << (compute >= 0                      ? "given"
          : so.target == app::Target::kEmu  ? "emulated, FC timer at " + fixed(mhz, 0) + " MHz"
          : so.target == app::Target::kHost ? "host program's timer"
                                            : "measured, wall clock")
      << "), SPI send " << fixed(spi_s_per_frame * 1e3, 4) << " ms/frame (not overlapped)\n";
  if (session.run.frame_buffers)
    out << "acquisition: "
        << (session.run.frame_buffers == 2
                ? "2 frame buffers (the capture of k+1 overlaps the pixel copy of k too)"
                : "1 frame buffer and the network input (L2 has no room for a second; the "
                  "capture of k+1 starts after the pixel copy of k)")
        << "\n";
  if (session.run.timed) {
    const size_t n = frames.size();
    const bool cam_bound = camera_waits * 2 > int64_t(n) - 1;
    out << "measured on gap8-emu: " << fixed(measured(session.run), 3) << " fps over " << n
        << " frames (SPI send stamps), " << (cam_bound ? "camera-bound" : "compute-bound") << " ("
        << camera_waits << " of " << (n - 1)
        << " frames waited for the camera); first result after "
        << fixed(ms(session.run.result[0]), 3) << " ms\n";
  }
  out << (session.run.timed ? "model (app/acquisition.h): " : "achieved ")
      << fixed(acq.achieved_fps(), 3) << " fps over " << frames.size() << " frames, "
      << (acq.camera_bound() ? "camera-bound" : "compute-bound") << "; first result after "
      << fixed(acq.frames().front().result * 1e3, 3) << " ms (one acquisition not overlapped)\n";
  return 0;
}

}  // namespace at::cli
