// The autotiler and gap8-emu commands as processes: what a signal leaves behind (nothing:
// no temporary folder, no partial output; exit 128 + signal), and --version.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kAutotiler = AT_CLI_BIN;
const std::string kEmu = AT_EMU_BIN;
const std::string kSource = AT_SOURCE_DIR;

std::string scratch(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("cli_process_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// Starts argv with TMPDIR=tmp, its output into files of dir; returns the pid.
pid_t start(const std::vector<std::string>& argv, const std::string& tmp, const std::string& dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("TMPDIR", tmp.c_str(), 1);
    if (!freopen((dir + "/stdout").c_str(), "w", stdout) ||
        !freopen((dir + "/stderr").c_str(), "w", stderr))
      _exit(126);
    std::vector<char*> a;
    for (const std::string& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(127);
  }
  return pid;
}

// Waits (at most a minute) until some file exists under tmp: the command is at work.
bool wait_for_work(const std::string& tmp, pid_t pid) {
  for (int i = 0; i < 60000; ++i) {
    for (const auto& e :
         fs::recursive_directory_iterator(tmp, fs::directory_options::skip_permission_denied))
      if (e.is_regular_file()) return true;
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(dir)) v.push_back(e.path().string());
  return v;
}

int exit_code(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 1000 + WTERMSIG(st);
}

// `run` builds and runs the generated DroNet in a temporary folder; SIGTERM while it works
// (generating, compiling or running) removes the folder and exits 143.
TEST(Signals, RunLeavesNoTemporaryFolder) {
  const std::string d = scratch("run"), tmp = d + "/tmp";
  fs::create_directories(tmp);
  const pid_t pid = start({kAutotiler, "run", kSource + "/graphs/dronet_synthetic.yaml", "--target",
                           "host", "--no-check"},
                          tmp, d);
  ASSERT_TRUE(wait_for_work(tmp, pid)) << "the command ended before it wrote a file";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  EXPECT_EQ(exit_code(pid), 143);
  EXPECT_EQ(entries(tmp), std::vector<std::string>{});
}

// `eval --csv` stopped by SIGINT: no temporary folder, no CSV (not even a partial one), 130.
TEST(Signals, EvalLeavesNoPartialCsv) {
  const std::string d = scratch("eval"), tmp = d + "/tmp", data = d + "/data";
  fs::create_directories(tmp);
  fs::create_directories(data);
  std::string labels;
  for (int i = 1; i <= 3; ++i) {
    std::ofstream f(data + "/frame_" + std::to_string(i) + ".pgm", std::ios::binary);
    f << "P5\n324 244\n255\n" << std::string(324 * 244, char(i * 40));
    labels += "0\n";
  }
  std::ofstream(data + "/labels.txt") << labels;
  const pid_t pid =
      start({kAutotiler, "eval", kSource + "/graphs/dronet_synthetic.yaml", "--dataset", data,
             "--target", "host", "--csv", d + "/out.csv", "--no-progress"},
            tmp, d);
  ASSERT_TRUE(wait_for_work(tmp, pid)) << "the command ended before it wrote a file";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  EXPECT_EQ(exit_code(pid), 130);
  EXPECT_EQ(entries(tmp), std::vector<std::string>{});
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find("out.csv"), std::string::npos) << e.path();
}

std::string output_of(const std::vector<std::string>& argv, int* rc) {
  const std::string d = scratch("version");
  *rc = exit_code(start(argv, d, d));
  std::ifstream f(d + "/stdout");
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// Both commands print the one project version (CMake's project(VERSION)).
TEST(Version, BothCommandsPrintTheProjectVersion) {
  int rc = -1;
  EXPECT_EQ(output_of({kAutotiler, "--version"}, &rc), "autotiler " AT_VERSION_EXPECTED "\n");
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(output_of({kEmu, "--version"}, &rc), "gap8-emu " AT_VERSION_EXPECTED "\n");
  EXPECT_EQ(rc, 0);
}

}  // namespace
