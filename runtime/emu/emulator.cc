#include "emulator.h"

#include "host_file.h"
#include "machine.h"

namespace gap8emu {

namespace {

constexpr size_t kMaxElfBytes = 64u << 20;  // far above the 8.5 MB of memories it can fill

struct ReasonRow {
  StopReason reason;
  int exit_code;  // kExit: the guest's status instead
  const char* name;
};

const ReasonRow kReasons[] = {
    {StopReason::kExit, 0, "exit"},
    {StopReason::kLoadError, 1, "load-error"},
    {StopReason::kUsageError, 2, "usage-error"},
    {StopReason::kBadAddress, 100, "bad-address"},
    {StopReason::kMisaligned, 101, "misaligned"},
    {StopReason::kIllegalInstruction, 102, "illegal-instruction"},
    {StopReason::kStackOverflow, 103, "stack-overflow"},
    {StopReason::kMaxCycles, 104, "max-cycles"},
    {StopReason::kDeadlock, 105, "deadlock"},
    {StopReason::kBadSyscall, 106, "bad-syscall"},
    {StopReason::kDeviceError, 107, "device-error"},
};

const ReasonRow* reason_row(StopReason reason) {
  for (const ReasonRow& r : kReasons) {
    if (r.reason == reason) return &r;
  }
  return nullptr;
}

}  // namespace

int exit_code_of(StopReason reason, int guest_status) {
  if (reason == StopReason::kExit) return guest_status & 0xff;
  const ReasonRow* r = reason_row(reason);
  return r ? r->exit_code : 1;
}

const char* stop_reason_name(StopReason reason) {
  const ReasonRow* r = reason_row(reason);
  return r ? r->name : "?";
}

Emulator::Emulator(const EmuConfig& config) : m_(new Machine(config)) {}
Emulator::~Emulator() = default;

bool Emulator::ok(std::string* err) const {
  return m_->ok(err);
}

StopReason Emulator::error_reason() const {
  return m_->error_reason();
}

bool Emulator::load_elf_file(const std::string& path, std::string* err) {
  std::vector<uint8_t> bytes;
  if (!read_input_file(path, kMaxElfBytes, &bytes, err)) return false;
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
  const bool configured = emu.ok(&err);
  if (!configured || !emu.load_elf_file(path, &err)) {
    RunResult r;
    r.reason = configured ? StopReason::kLoadError : emu.error_reason();
    r.exit_code = exit_code_of(r.reason, 0);
    r.message = err;
    return r;
  }
  return emu.run();
}

std::string stop_line(const RunResult& r) {
  if (r.reason == StopReason::kLoadError || r.reason == StopReason::kUsageError)
    return "gap8-emu: error: " + r.message;
  if (r.message.empty()) return "";
  return std::string("gap8-emu: ") + stop_reason_name(r.reason) + ": " + r.message;
}

}  // namespace gap8emu
