#include "emulator.h"

#include "elf_loader.h"
#include "machine.h"

namespace gap8emu {

int exit_code_of(StopReason reason, int guest_status) {
  switch (reason) {
    case StopReason::kExit:
      return guest_status & 0xff;
    case StopReason::kLoadError:
      return 1;
    case StopReason::kBadAddress:
      return 100;
    case StopReason::kMisaligned:
      return 101;
    case StopReason::kIllegalInstruction:
      return 102;
    case StopReason::kStackOverflow:
      return 103;
    case StopReason::kMaxCycles:
      return 104;
    case StopReason::kDeadlock:
      return 105;
    case StopReason::kBadSyscall:
      return 106;
    case StopReason::kDeviceError:
      return 107;
  }
  return 1;
}

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::kExit:
      return "exit";
    case StopReason::kLoadError:
      return "load-error";
    case StopReason::kBadAddress:
      return "bad-address";
    case StopReason::kMisaligned:
      return "misaligned";
    case StopReason::kIllegalInstruction:
      return "illegal-instruction";
    case StopReason::kStackOverflow:
      return "stack-overflow";
    case StopReason::kMaxCycles:
      return "max-cycles";
    case StopReason::kDeadlock:
      return "deadlock";
    case StopReason::kBadSyscall:
      return "bad-syscall";
    case StopReason::kDeviceError:
      return "device-error";
  }
  return "?";
}

Emulator::Emulator(const EmuConfig& config) : m_(new Machine(config)) {}
Emulator::~Emulator() = default;

bool Emulator::ok(std::string* err) const {
  return m_->ok(err);
}

bool Emulator::load_elf_file(const std::string& path, std::string* err) {
  std::vector<uint8_t> bytes;
  if (!read_file(path, 64u << 20, &bytes, err)) return false;
  if (!m_->load_elf(bytes.data(), bytes.size(), err)) {
    *err = path + ": " + *err;
    return false;
  }
  return true;
}

bool Emulator::load_elf(const uint8_t* bytes, size_t size, std::string* err) {
  return m_->load_elf(bytes, size, err);
}

bool Emulator::load_raw(uint32_t addr, const std::vector<uint8_t>& bytes, std::string* err) {
  return m_->load_raw(addr, bytes.data(), bytes.size(), err);
}

void Emulator::set_entry(uint32_t pc) {
  m_->set_entry(pc);
}

RunResult Emulator::run() {
  return m_->run();
}

uint32_t Emulator::reg(int core, int r) const {
  if (core < 0 || core >= kNumCores || r < 0 || r >= 32) return 0;
  return m_->core(core).x[r];
}

void Emulator::set_reg(int core, int r, uint32_t v) {
  if (core < 0 || core >= kNumCores || r <= 0 || r >= 32) return;
  m_->core(core).x[r] = v;
}

bool Emulator::read_mem(uint32_t addr, void* out, size_t size) const {
  return m_->peek(addr, out, size);
}

RunResult run_elf(const std::string& path, const EmuConfig& config) {
  Emulator emu(config);
  std::string err;
  if (!emu.ok(&err) || !emu.load_elf_file(path, &err)) {
    RunResult r;
    r.reason = StopReason::kLoadError;
    r.exit_code = exit_code_of(r.reason, 0);
    r.message = err;
    return r;
  }
  return emu.run();
}

}  // namespace gap8emu
