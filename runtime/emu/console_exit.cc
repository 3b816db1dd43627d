#include "console_exit.h"

#include "address_map.h"

namespace gap8emu {

Acc ConsoleExit::read(Access&, uint32_t view, uint32_t off, uint32_t* val) {
  if (view != kConsoleViewSocCtrl)
    *val = 0;
  else if (off == kReg_SOC_CTRL_INFO)
    *val = (kClusterCores << 16) | 1;
  else
    *val = soc_ctrl_.get(off);
  return Acc::kOk;
}

Acc ConsoleExit::write(Access& a, uint32_t view, uint32_t off, uint32_t val) {
  if (view != kConsoleViewSocCtrl)
    put(off >> 3, static_cast<char>(val & 0xff));
  else if (off == kReg_SOC_CTRL_EXIT && (val & 0x80000000u))
    host_.exit(a.core, static_cast<int>(val & 0x7fffffff));
  else
    soc_ctrl_.set(off, val);
  return Acc::kOk;
}

void ConsoleExit::put(uint32_t stream, char ch) {
  std::string& line = lines_[stream];
  line += ch;
  if (ch == '\n' || line.size() >= 4096) {
    text_ += line;
    if (env_.cfg->echo_console) {
      std::fwrite(line.data(), 1, line.size(), stdout);
      std::fflush(stdout);
    }
    line.clear();
  }
}

void ConsoleExit::flush() {
  for (auto& kv : lines_) {
    if (kv.second.empty()) continue;
    text_ += kv.second;
    if (env_.cfg->echo_console) std::fwrite(kv.second.data(), 1, kv.second.size(), stdout);
    kv.second.clear();
  }
  if (env_.cfg->echo_console) std::fflush(stdout);
}

std::unique_ptr<Device> make_console_exit(const DeviceEnv& env) {
  return std::make_unique<ConsoleExit>(env);
}

}  // namespace gap8emu
