// The PMSIS variant of generated code (generate/run --api pmsis): it compiles against the
// vendor's PMSIS headers, runs on gap8-emu and on the host with the results of the
// runtime-API build and nearly its cycles, and generate's output folder is the same
// whatever the working and output folders.
#include <sys/stat.h>

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "flow/process.h"
#include "flow/run.h"
#include "flow/toolchain.h"
#include "front/parse.h"
#include "hostile_graph.h"
#include "pmsis_vendor.h"
#include "ref/weights.h"

namespace at {
namespace {

const std::string kShared = AT_SHARED_DIR;
const std::string kWeights = kShared + "/pulp-dronet-v1/weights";
const std::string kFrame = kShared + "/pulp-dronet-v1/frame_22.pgm";
const std::string kVendor = kShared + "/pmsis_api/include";

bool exists(const std::string& p) {
  struct stat sb;
  return stat(p.c_str(), &sb) == 0;
}

ProcessResult sh(const std::string& cmd, const std::string& scratch) {
  ProcessResult r;
  std::string err;
  EXPECT_TRUE(run_process({"sh", "-c", cmd}, {}, scratch, &r, &err)) << err;
  return r;
}

// In the build tree: the same test of two build trees run at once must not share a folder.
std::string fresh_dir(const std::string& name) {
  const std::string d = AT_BUILD_DIR "/test-scratch/pmsis_test_" + name;
  sh("rm -rf '" + d + "' && mkdir -p '" + d + "'", AT_BUILD_DIR);
  return d;
}

std::string generate_cmd(const std::string& extra) {
  return std::string(AT_AUTOTILER) + " generate " + AT_SOURCE_DIR +
         "/graphs/dronet.yaml --source-name graphs/dronet.yaml --api pmsis " + extra;
}

// DroNet v1 (Fixed16) generated with --api pmsis compiles with -Wall -Werror against the
// vendor's headers, with the project's implementation parts (runtime/pmsis), for the host
// and, when the cross compiler is there, for GAP8.
TEST(Pmsis, DroNetCompilesAgainstTheVendorHeaders) {
  if (!exists(kVendor + "/pmsis/cluster/dma/cl_dma.h"))
    GTEST_SKIP() << kVendor << " not found: the vendor-header compile check is skipped";
  const std::string d = fresh_dir("vendor");
  ProcessResult g = sh(generate_cmd("-o " + d + "/out"), d);
  ASSERT_EQ(g.status, 0) << g.err;
  // The camera application's main too (the runner's, not generate's).
  Graph graph;
  std::string err;
  ASSERT_TRUE(parse_graph_file(AT_SOURCE_DIR "/graphs/dronet.yaml", &graph, &err)) << err;
  AppMainOptions app;
  app.source_name = "graphs/dronet.yaml";
  app.api = find_api("pmsis");
  GeneratedFile camera;
  ASSERT_TRUE(emit_app_main(graph, app, &camera, &err)) << err;
  camera.name = "camera_main.c";
  ASSERT_TRUE(write_files(d + "/cam", {camera}, &err)) << err;
  const std::string cam_flags = " -std=gnu99 -Wall -Werror -DPMSIS_VENDOR_API -I" + d + "/out -I" +
                                AT_SOURCE_DIR "/runtime/pmsis/include -I" AT_SOURCE_DIR
                                              "/runtime/include -I" +
                                kVendor + " -c " + d + "/cam/camera_main.c";
  ProcessResult cam = sh("cd " + d + "/cam && cc" + cam_flags, d);
  EXPECT_EQ(cam.status, 0) << cam.out << cam.err;
  const std::vector<ProcessResult> r = test::compile_for_host_and_gap8(
      d, test::pmsis_vendor_flags(AT_SOURCE_DIR, kVendor, d + "/out"),
      d + "/out/dronet.c " + d + "/out/main.c " + AT_SOURCE_DIR "/runtime/pmsis/src/pmsis.c");
  for (const ProcessResult& c : r) EXPECT_EQ(c.status, 0) << c.out << c.err;
  if (r.size() < 2)
    std::printf(
        "riscv64-unknown-elf-gcc not found: GAP8 compile against the vendor headers skipped\n");
}

RunResult run_dronet(Target t, const char* api, bool streamed = false) {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(AT_SOURCE_DIR "/graphs/dronet.yaml", &g, &err)) << err;
  RunOptions o;
  o.target = t;
  o.weights_dir = kWeights;
  o.input_path = kFrame;
  o.compile.source_name = "graphs/dronet.yaml";
  o.compile.api = find_api(api);
  if (streamed) {
    // Weight streaming: prefetches, chunks, the asynchronous cluster call (network_fn.h).
    o.compile.memory.planner = "offset";
    o.compile.memory.reorder = true;
    o.compile.memory.inplace_eltwise = true;
    o.compile.memory.prefetch_weights = true;
    o.compile.memory.weight_chunk_bytes = 16384;
    o.compile.memory.l2_capacity = 262144;
  }
  RunResult r;
  EXPECT_TRUE(run_graph(g, o, &r, &err)) << err;
  return r;
}

// The same PMSIS program on gap8-emu and on the host: bit-exact with the reference and with
// the runtime-API build; its cycles beside the runtime-API build's (docs/board.md).
void same_results(Target t) {
  if (!exists(kWeights)) GTEST_SKIP() << kWeights << " not found: DroNet data test skipped";
  std::string why;
  if (!target_available(t, &why)) GTEST_SKIP() << why;
  const RunResult rt = run_dronet(t, "rt"), pm = run_dronet(t, "pmsis");
  ASSERT_TRUE(rt.bit_exact);
  ASSERT_TRUE(pm.bit_exact);
  ASSERT_EQ(rt.layers.size(), pm.layers.size());
  std::printf("%-3s %-8s %12s %12s %8s\n", "id", "layer", "rt cycles", "pmsis", "diff");
  for (size_t i = 0; i < rt.layers.size(); ++i) {
    EXPECT_EQ(rt.layers[i].checksum, pm.layers[i].checksum) << rt.layers[i].name;
    EXPECT_EQ(rt.layers[i].hash, pm.layers[i].hash) << rt.layers[i].name;
    const double a = double(rt.layers[i].cycles), b = double(pm.layers[i].cycles);
    std::printf("%-3zu %-8s %12.0f %12.0f %7.2f%%\n", i, rt.layers[i].name.c_str(), a, b,
                100.0 * (b - a) / a);
    // On the emulator cycles are simulated and deterministic: each layer within 2% of the
    // runtime-API build's. Both builds run the same kernels and runtime at the same addresses
    // (gap8.ld) and the same runtime calls on their hot path (pmsis_rt/implem.h); what is
    // left is instruction-cache refills (20 cycles each) of the code that differs, the node
    // functions' few bytes and pi_cl_l1_malloc. The floor, one refill, only matters for a
    // layer below 1,000 cycles. Every DroNet layer is within 1.8% here; moving both builds'
    // node functions by 16..640 bytes, as unrelated code changes do, moves the small layers'
    // figures by up to 0.7 points either way (docs/board.md): a failure after a change
    // elsewhere is the placement's before it is the PMSIS code's.
    if (t == Target::kEmu) {
      EXPECT_LT(std::abs(b - a), std::max(0.02 * a, 20.0)) << rt.layers[i].name;
    }
  }
  for (size_t o = 0; o < rt.outputs.size(); ++o)
    EXPECT_EQ(rt.outputs[o].values, pm.outputs[o].values);
  const double ta = double(rt.total_cycles), tb = double(pm.total_cycles);
  std::printf("total        %12.0f %12.0f %7.2f%%\n", ta, tb, 100.0 * (tb - ta) / ta);
  if (t == Target::kEmu) {
    EXPECT_LT(std::abs(tb - ta) / ta, 0.01);
  }
}

TEST(Pmsis, SameResultsAsTheRuntimeApiOnTheEmulator) {
  same_results(Target::kEmu);
}

TEST(Pmsis, SameResultsAsTheRuntimeApiOnTheHost) {
  same_results(Target::kHost);
}

// pi_perf_* (pmsis_rt/implem.h): PI_PERF_CYCLES counts while started, holds its count while
// stopped and restarts from 0 at a reset, on the FC and on the cluster, on gap8-emu (the
// timers themselves) and natively (in software).
const char* const kPerfProgram = R"(#include <stdio.h>
#include "pmsis.h"

static volatile uint32_t sink;
static int ok[2];

static void spin(int n) {
  for (int i = 0; i < n; i++) sink += (uint32_t)i;
}

/* 1 when the counter runs, holds while stopped and starts again from a reset. */
static int check(void) {
  pi_perf_conf(1 << PI_PERF_CYCLES);
  pi_perf_reset();
  pi_perf_start();
  spin(2000);
  const uint32_t a = pi_perf_read(PI_PERF_CYCLES);
  pi_perf_stop();
  const uint32_t b = pi_perf_read(PI_PERF_CYCLES);
  spin(2000);
  const uint32_t c = pi_perf_read(PI_PERF_CYCLES);
  pi_perf_start();
  spin(2000);
  const uint32_t d = pi_perf_read(PI_PERF_CYCLES);
  pi_perf_reset();
  const uint32_t e = pi_perf_read(PI_PERF_CYCLES);
  return a > 0 && b >= a && c == b && d > c && e < d - c && pi_perf_read(PI_PERF_INSTR) == 0;
}

static void on_cluster(void* arg) {
  (void)arg;
  ok[1] = check();
}

int main(void) {
  struct pi_device cluster;
  struct pi_cluster_conf conf;
  struct pi_cluster_task task;
  ok[0] = check();
  pi_cluster_conf_init(&conf);
  pi_open_from_conf(&cluster, &conf);
  pi_cluster_open(&cluster);
  pi_cluster_send_task_to_cl(&cluster, pi_cluster_task(&task, on_cluster, 0));
  printf("perf fc %d cluster %d\n", ok[0], ok[1]);
  pmsis_exit(0);
  return 0;
}
)";

void perf_counters(Target t) {
  std::string why;
  if (!target_available(t, &why)) GTEST_SKIP() << why;
  Program p;
  p.target = t;
  p.pmsis = true;
  GeneratedFile f;
  f.name = "main.c";
  f.text = kPerfProgram;
  p.files = {f};
  const std::string d = fresh_dir(std::string("perf_") + to_string(t));
  Built b;
  std::string err;
  ASSERT_TRUE(build(p, d, &b, &err)) << err;
  Ran r;
  ASSERT_TRUE(run(b, EmuOptions{}, "the perf program", {}, &r, &err)) << err;
  EXPECT_NE(r.process.out.find("perf fc 1 cluster 1"), std::string::npos) << r.process.out;
}

TEST(PmsisPerf, CountsHoldsAndResetsOnTheEmulator) {
  perf_counters(Target::kEmu);
}

TEST(PmsisPerf, CountsHoldsAndResetsOnTheHost) {
  perf_counters(Target::kHost);
}

// The camera application's loop (codegen/app_main_emit.h) on PMSIS: built with the network
// and run on frames from the camera, its SPI messages carry the steering and collision of
// the runtime-API build's, on the host and on gap8-emu.
std::string camera_spi(Target t, const char* api, const std::string& frames) {
  Graph g;
  std::string err;
  EXPECT_TRUE(parse_graph_file(AT_SOURCE_DIR "/graphs/dronet.yaml", &g, &err)) << err;
  CompileOptions opt;
  opt.source_name = "graphs/dronet.yaml";
  opt.api = find_api(api);
  Compiled c;
  EXPECT_TRUE(compile_graph(g, opt, &c, &err)) << err;
  ref::WeightSet w;
  EXPECT_TRUE(ref::load_weights(g, kWeights, &w, &err)) << err;
  ProgramMain m;
  m.camera = true;
  m.app.source_name = "graphs/dronet.yaml";
  m.app.nb_frames = 2;
  Program p;
  EXPECT_TRUE(make_program(g, t, c, m, w, {}, &p, &err)) << err;
  const std::string d = fresh_dir(std::string("camera_") + api + "_" + to_string(t));
  Built b;
  EXPECT_TRUE(build(p, d, &b, &err)) << err;
  b.io.frames_dir = frames;
  b.io.spi_out = d + "/spi.bin";
  Ran r;
  EXPECT_TRUE(run(b, EmuOptions{}, "the camera application", {}, &r, &err)) << err;
  EXPECT_NE(r.process.out.find("done"), std::string::npos) << r.process.out;
  std::string spi;
  EXPECT_TRUE(read_file(d + "/spi.bin", &spi));
  return spi;
}

void camera_app(Target t) {
  if (!exists(kWeights)) GTEST_SKIP() << kWeights << " not found: DroNet data test skipped";
  std::string why;
  if (!target_available(t, &why)) GTEST_SKIP() << why;
  const std::string frames = fresh_dir(std::string("frames_") + to_string(t));
  for (int k = 0; k < 2; ++k) {
    std::string s = "P5\n324 244\n255\n";
    uint32_t x = uint32_t(7 + k) * 2654435761u + 1;
    for (int i = 0; i < 324 * 244; ++i) {
      x = x * 1664525u + 1013904223u;
      s += char(x >> 24);
    }
    std::FILE* f = std::fopen((frames + "/frame_" + std::to_string(k) + ".pgm").c_str(), "wb");
    ASSERT_TRUE(f);
    std::fwrite(s.data(), 1, s.size(), f);
    std::fclose(f);
  }
  const std::string a = camera_spi(t, "rt", frames), b = camera_spi(t, "pmsis", frames);
  ASSERT_EQ(a.size(), 24u);
  ASSERT_EQ(b.size(), 24u);
  // 'D' 'N', frame, steering, collision: the same; the cycles (bytes 8..11) are each build's.
  for (size_t m = 0; m < 2; ++m)
    EXPECT_EQ(a.substr(m * 12, 8), b.substr(m * 12, 8)) << "message " << m;
}

TEST(Pmsis, CameraApplicationOnTheHost) {
  camera_app(Target::kHost);
}

TEST(Pmsis, CameraApplicationOnTheEmulator) {
  camera_app(Target::kEmu);
}

// The streaming network function on PMSIS (pi_ram_read_async into tasks, chunks, the
// asynchronous cluster task): the runtime-API build's results on both targets.
TEST(Pmsis, StreamedWeightsOnBothTargets) {
  if (!exists(kWeights)) GTEST_SKIP() << kWeights << " not found: DroNet data test skipped";
  for (Target t : {Target::kHost, Target::kEmu}) {
    std::string why;
    if (!target_available(t, &why)) {
      std::printf("%s skipped: %s\n", to_string(t), why.c_str());
      continue;
    }
    const RunResult rt = run_dronet(t, "rt", true), pm = run_dronet(t, "pmsis", true);
    EXPECT_TRUE(rt.bit_exact);
    EXPECT_TRUE(pm.bit_exact);
    ASSERT_EQ(rt.layers.size(), pm.layers.size());
    for (size_t i = 0; i < rt.layers.size(); ++i)
      EXPECT_EQ(rt.layers[i].hash, pm.layers[i].hash) << rt.layers[i].name;
    std::printf("%s: total cycles rt %llu, pmsis %llu\n", to_string(t),
                static_cast<unsigned long long>(rt.total_cycles),
                static_cast<unsigned long long>(pm.total_cycles));
  }
}

// Names that break naive emission (quotes, comment marks, backslashes, trigraphs), a graph
// named like PMSIS's header and a source name with a newline: the PMSIS program still
// compiles and runs, and generate's Makefile and README keep the name in their comments.
TEST(Pmsis, HostileNames) {
  const std::string text = hostile_graph_text("pmsis");
  Graph g;
  std::string err;
  ASSERT_TRUE(parse_graph_text(text, "names.yaml", &g, &err)) << err;
  RunOptions o;
  o.target = Target::kHost;
  o.compile.source_name = "x*/\n#error injected \\";
  o.compile.api = find_api("pmsis");
  RunResult r;
  ASSERT_TRUE(run_graph(g, o, &r, &err)) << err;
  EXPECT_TRUE(r.bit_exact);
  const std::string d = fresh_dir("hostile");
  std::FILE* f = std::fopen((d + "/names.yaml").c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs(text.c_str(), f);
  std::fclose(f);
  ProcessResult gen =
      sh(std::string(AT_AUTOTILER) + " generate " + d + "/names.yaml --api pmsis -o " + d +
             "/out --source-name 'x*/\n$(shell false)'",
         d);
  ASSERT_EQ(gen.status, 0) << gen.err;
  std::string mk;
  ASSERT_TRUE(read_file(d + "/out/Makefile", &mk));
  EXPECT_EQ(mk.find("\n$(shell"), std::string::npos) << mk;
  EXPECT_NE(mk.find("APP = pmsis_net"), std::string::npos) << mk;
}

// Two generate runs from different working folders, into differently named output folders,
// give byte-identical folders that name no folder of this machine.
TEST(Pmsis, GenerateIsTheSameFromAnyFolder) {
  const std::string d = fresh_dir("twice");
  const std::string w = exists(kWeights) ? "--weights " + kWeights : "";
  ASSERT_EQ(sh("mkdir -p " + d + "/a/deep/cwd " + d + "/b", d).status, 0);
  ProcessResult r1 = sh("cd " + d + "/a/deep/cwd && " + generate_cmd(w + " -o ../../out1"), d);
  ASSERT_EQ(r1.status, 0) << r1.err;
  ProcessResult r2 = sh("cd " + d + "/b && " + generate_cmd(w + " -o " + d + "/b/second"), d);
  ASSERT_EQ(r2.status, 0) << r2.err;
  ProcessResult diff = sh("diff -r " + d + "/a/out1 " + d + "/b/second", d);
  EXPECT_EQ(diff.status, 0) << diff.out;
  ProcessResult paths = sh(
      "grep -rl -e '" + d + "' -e '" AT_SOURCE_DIR "' -e '" AT_BUILD_DIR "' " + d + "/a/out1", d);
  EXPECT_NE(paths.status, 0) << "host paths in: " << paths.out;
  ProcessResult files = sh("ls " + d + "/a/out1", d);
  EXPECT_NE(files.out.find("Makefile"), std::string::npos);
  EXPECT_NE(files.out.find("README.md"), std::string::npos);
  if (!w.empty()) {
    EXPECT_NE(files.out.find("dronet_l3.bin"), std::string::npos);
  }
}

// The autotiler binary holds no path of the build tree (it finds autotiler_flow.txt at run
// time); debug information, when the build has it, names its sources and is left out.
TEST(Pmsis, TheAutotilerHoldsNoBuildPath) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer names each module's source in its global-variable metadata, and a
  // generated source lives in the build tree: the check is for the builds that ship.
  GTEST_SKIP() << "an AddressSanitizer build names its sources: the check applies to others";
#endif
  const std::string d = fresh_dir("binary");
  ProcessResult r = sh("objcopy --strip-debug " AT_AUTOTILER " " + d +
                           "/autotiler && grep -c '" AT_BUILD_DIR "' " + d + "/autotiler",
                       d);
  EXPECT_EQ(r.out, "0\n") << r.err;
}

}  // namespace
}  // namespace at
