#include "flow/process.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

extern char** environ;

namespace at {

bool read_file(const std::string& path, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  *out = ss.str();
  return true;
}

bool write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  return bool(out);
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string s;
  for (const std::string& a : argv) {
    if (!s.empty()) s += ' ';
    s += a;
  }
  return s;
}

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> v;
  std::string cur;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == ';') {
      if (!cur.empty()) v.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) v.push_back(cur);
  return v;
}

bool run_process(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                 const std::string& scratch_dir, ProcessResult* r, std::string* err) {
  *r = ProcessResult{};
  const std::string out_path = scratch_dir + "/.stdout", err_path = scratch_dir + "/.stderr";
  std::vector<std::string> envs;
  // The extra entries replace inherited ones of the same name.
  auto named = [](const std::string& entry, const std::string& other) {
    const size_t eq = other.find('=');
    return entry.compare(0, eq + 1, other, 0, eq + 1) == 0;
  };
  for (char** e = environ; *e; ++e) {
    bool replaced = false;
    for (const std::string& x : env) replaced = replaced || named(*e, x);
    if (!replaced) envs.push_back(*e);
  }
  for (const std::string& e : env) envs.push_back(e);
  std::vector<char*> cargv, cenv;
  for (const std::string& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  for (const std::string& e : envs) cenv.push_back(const_cast<char*>(e.c_str()));
  cenv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    *err = std::string("fork: ") + std::strerror(errno);
    return false;
  }
  if (pid == 0) {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) signal(sig, SIG_DFL);
    setpgid(0, 0);  // its own group: a signal's cleanup stops it with all its children
    int fo = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int fe = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fo < 0 || fe < 0) _exit(126);
    dup2(fo, 1);
    dup2(fe, 2);
    close(fo);
    close(fe);
    environ = cenv.data();
    execvp(cargv[0], cargv.data());
    _exit(127);
  }
  set_interrupt_child(pid);
  int st = 0;
  while (waitpid(pid, &st, 0) < 0) {
    if (errno != EINTR) {
      set_interrupt_child(0);
      *err = std::string("waitpid: ") + std::strerror(errno);
      return false;
    }
  }
  set_interrupt_child(0);
  r->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  read_file(out_path, &r->out);
  read_file(err_path, &r->err);
  unlink(out_path.c_str());
  unlink(err_path.c_str());
  if (r->status == 127 && r->out.empty()) {
    *err = "cannot run " + argv[0];
    return false;
  }
  return true;
}

bool make_temp_dir(const std::string& prefix, std::string* dir, std::string* err) {
  const char* t = std::getenv("TMPDIR");
  std::string tmpl = std::string(t && *t ? t : "/tmp") + "/" + prefix + "-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) {
    *err = "cannot create a temporary folder: " + std::string(std::strerror(errno));
    return false;
  }
  *dir = buf.data();
  return true;
}

void remove_tree(const std::string& dir) {
  DIR* d = opendir(dir.c_str());
  if (d) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n == "." || n == "..") continue;
      const std::string p = dir + "/" + n;
      struct stat sb;
      if (lstat(p.c_str(), &sb) == 0 && S_ISDIR(sb.st_mode))
        remove_tree(p);
      else
        unlink(p.c_str());
    }
    closedir(d);
  }
  rmdir(dir.c_str());
}

WorkDir::~WorkDir() {
  if (remove_) remove_tree(path_);
  on_signal_.release();
}

bool WorkDir::open(const std::string& given, const std::string& prefix, bool keep,
                   std::string* err) {
  if (!given.empty()) {
    path_ = given;
    return true;
  }
  if (!make_temp_dir(prefix, &path_, err)) return false;
  remove_ = !keep;
  if (remove_) on_signal_.track(path_);
  return true;
}

}  // namespace at
