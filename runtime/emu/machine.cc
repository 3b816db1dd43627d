#include "machine.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstring>

#include "console_exit.h"
#include "elf_loader.h"
#include "event_unit.h"
#include "icache.h"

namespace gap8emu {
namespace {

constexpr uint64_t kNever = UINT64_MAX;

const char* const kStallNames[kNumStallCauses] = {
    "load_use",  "branch",  "bank_conflict", "dma_wait", "barrier_wait", "event_wait",
    "l2_access", "mul_div", "csr",           "periph",   "misaligned",   "icache"};

}  // namespace

const char* stall_cause_name(int cause) {
  return cause >= 0 && cause < kNumStallCauses ? kStallNames[cause] : "?";
}

Machine::Machine(const EmuConfig& cfg) : cfg_(cfg) {
  plat_ = find_platform(cfg.platform);
  if (!plat_) {
    set_error(StopReason::kUsageError,
              "unknown platform '" + cfg.platform + "' (expected " + platform_names() + ")");
    plat_ = find_platform("gap8");
  }
  auto khz = [&](double mhz, const char* what) -> uint64_t {
    if (!(mhz >= 0.001 && mhz <= 10000.0)) {
      set_error(StopReason::kUsageError,
                std::string(what) + " must be between 0.001 and 10000 MHz");
      return 1000;
    }
    return static_cast<uint64_t>(std::llround(mhz * 1000.0));
  };
  uint64_t fc_khz = khz(cfg.fc_mhz, "--fc-mhz"), cl_khz = khz(cfg.cl_mhz, "--cl-mhz");
  if (!(cfg.hyper_mbps >= 0.001 && cfg.hyper_mbps <= 100000.0)) {
    set_error(StopReason::kUsageError, "--hyper-mbps must be between 0.001 and 100000");
  }
  clk_.fc_period = cl_khz;
  clk_.cl_period = fc_khz;
  clk_.ticks_per_sec = fc_khz * cl_khz * 1000;

  bus_.build(DeviceEnv{this, &cfg_, plat_, &tm_, clk_}, plat_->mask);
  l1_ = bus_.get<L1Tcdm>(DeviceId::kL1);
  l1r_ = &l1_->region();
  l2r_ = &bus_.get<Memory>(DeviceId::kL2)->region();
  eu_ = bus_.get<EventUnit>(DeviceId::kEventUnit);
  ic_ = bus_.get<IcacheCtrl>(DeviceId::kIcacheCtrl);
  if (ic_) ic_->cluster().on_change = &Machine::on_code_write, ic_->cluster().owner = this;
  Memory* const fc_tcdm = bus_.get<Memory>(DeviceId::kFcTcdm);  // gap8 only
  for (Region* r : {l1r_, l2r_, fc_tcdm ? &fc_tcdm->region() : nullptr}) {
    if (r) r->on_code_write = &Machine::on_code_write, r->owner = this;
  }
  console_ = bus_.get<ConsoleExit>(DeviceId::kConsoleExit);
  for (int i = 0; i < kNumCores; ++i) {
    Core& c = cores_[i];
    c.id = i;
    c.fc = i == kFc;
    c.period = c.fc ? clk_.fc_period : clk_.cl_period;
    c.hartid = c.fc ? (plat_->fc_cluster_id << 5) : static_cast<uint32_t>(i);
  }
  cores_[kFc].x[2] = kL2Base + kL2Size;  // a usable stack for programs that do not set one

  // Every option is checked before any file is touched: the devices' options in table
  // order, then their input and output files, then the machine's outputs. The first error
  // stops the rest.
  if (!cfg_error_.empty()) return;
  std::string err;
  for (const auto& d : bus_.devices()) {
    if (d && !d->configure(&err)) {
      set_error(StopReason::kUsageError, err);
      return;
    }
  }
  for (const auto& d : bus_.devices()) {
    if (d && !d->open(&err)) {
      set_error(StopReason::kLoadError, err);
      return;
    }
  }
  if (!open_outputs(&err)) set_error(StopReason::kLoadError, err);
}

void Machine::set_error(StopReason why, const std::string& err) {
  if (cfg_error_.empty()) cfg_error_ = err, cfg_reason_ = why;
}

bool Machine::open_outputs(std::string* err) {
  const struct {
    const std::string& path;
    const char* option;
    File* file;
  } outputs[] = {{cfg_.device_log_file, "--device-log", &dev_log_},
                 {cfg_.trace_file, "--trace", &trace_},
                 {cfg_.itrace_file, "--itrace", &itrace_},
                 {cfg_.stats_file, "--stats", &stats_}};
  for (const auto& o : outputs) {
    if (!o.path.empty() && !open_output_file(o.path, o.option, o.file, err)) return false;
  }
  return true;
}

bool Machine::ok(std::string* err) const {
  if (cfg_error_.empty()) return true;
  *err = cfg_error_;
  return false;
}

// ---- memory map ------------------------------------------------------------------------

Region* Machine::region_of(uint32_t addr, uint32_t* off, const Core* c) const {
  const Segment* s = bus_.find(addr);
  if (!s || !s->mem || !s->serves(c) || s->row->view != 0) return nullptr;
  *off = s->off(addr);
  return &s->mem->region();
}

Region* Machine::ext_memory(uint32_t addr, uint32_t* off) {
  Region* r = region_of(addr, off, nullptr);
  return r == l1r_ ? nullptr : r;
}

bool Machine::peek(uint32_t addr, void* out, size_t size) const {
  uint32_t off;
  const Region* r = region_of(addr, &off, nullptr);
  if (!r || size > r->size - off) return false;
  std::memcpy(out, r->mem.data() + off, size);
  return true;
}

bool Machine::load_raw(uint32_t addr, const uint8_t* bytes, size_t size, std::string* err) {
  uint32_t off;
  Region* r = region_of(addr, &off, nullptr);
  char b[128];
  if (!r || size > r->size - off) {
    std::snprintf(b, sizeof b, "0x%08x..+%zu is not inside L2, L1 or FC memory", addr, size);
    *err = b;
    return false;
  }
  if (size) std::memcpy(r->mem.data() + off, bytes, size);  // bytes may be null when empty
  r->invalidate(off, static_cast<uint32_t>(size));
  return true;
}

bool Machine::load_elf(const uint8_t* bytes, size_t size, std::string* err) {
  ElfImage img;
  if (!parse_elf(bytes, size, &img, err)) return false;
  if (img.entry & 1) {  // instructions are 2-byte aligned (C extension)
    char b[80];
    std::snprintf(b, sizeof b, "entry point 0x%08x is not 2-byte aligned", img.entry);
    *err = b;
    return false;
  }
  for (size_t i = 0; i < img.segments.size(); ++i) {
    const ElfSegment& s = img.segments[i];
    uint32_t off;
    Region* r = region_of(s.addr, &off, nullptr);
    if (!r || s.memsz > r->size - off) {
      char b[160];
      std::snprintf(b, sizeof b, "segment at 0x%08x (%u bytes) is not inside L2, L1 or FC memory",
                    s.addr, s.memsz);
      *err = b;
      return false;
    }
    if (!s.data.empty()) std::memcpy(r->mem.data() + off, s.data.data(), s.data.size());
    std::memset(r->mem.data() + off + s.data.size(), 0, s.memsz - s.data.size());
  }
  cores_[kFc].pc = img.entry;
  return true;
}

bool Machine::enter_code(Core& c) {
  uint32_t off;
  Region* r = region_of(c.pc, &off, &c);
  if (c.pc & 1) {
    fault(c, StopReason::kMisaligned, "instruction fetch from an odd address");
    return false;
  }
  if (!r) {
    fault(c, StopReason::kBadAddress, "instruction fetch outside L2, L1 or FC memory");
    return false;
  }
  c.freg = r;
  c.fbase = c.pc - off;
  c.fsize = r->size;
  c.fcache = fetch_cache(c);
  return true;
}

bool Machine::decode_at(Core& c, Decoded* d, uint32_t off) {
  Region* r = c.freg;
  uint32_t w = 0;
  uint32_t avail = r->size - off;
  std::memcpy(&w, r->mem.data() + off, avail >= 4 ? 4 : 2);
  if ((w & 3) == 3 && avail < 4) {
    fault(c, StopReason::kBadAddress, "instruction fetch past the end of memory");
    return false;
  }
  if (!decode(w, d)) {
    d->op = OP_INVALID;
    char b[64];
    std::snprintf(b, sizeof b, "illegal instruction 0x%0*x", (w & 3) == 3 ? 8 : 4,
                  (w & 3) == 3 ? w : (w & 0xffff));
    fault(c, StopReason::kIllegalInstruction, b);
    return false;
  }
  r->code_lo = std::min(r->code_lo, off);
  r->code_hi = std::max(r->code_hi, off + d->len);
  return true;
}

// ---- loads and stores -----------------------------------------------------------------

namespace {
std::string addr_msg(const char* what, uint32_t addr, uint32_t size) {
  char b[96];
  std::snprintf(b, sizeof b, "%s of %u byte%s at 0x%08x", what, size, size == 1 ? "" : "s", addr);
  return b;
}
}  // namespace

Acc Machine::slow_load(Core& c, uint32_t addr, uint32_t size, uint32_t* val, uint64_t* cyc,
                       bool elw) {
  (void)elw;  // p.elw sleeps only through the event unit's sleeping registers
  return slow_access(c, addr, size, val, false, cyc);
}

Acc Machine::slow_store(Core& c, uint32_t addr, uint32_t size, uint32_t val, uint64_t* cyc) {
  return slow_access(c, addr, size, &val, true, cyc);
}

// Any access the cores' fast paths do not take: a memory through its latency or banks
// (misaligned: two transactions), else a device register through the bus.
Acc Machine::slow_access(Core& c, uint32_t addr, uint32_t size, uint32_t* val, bool store,
                         uint64_t* cyc) {
  const char* what = store ? "store" : "load";
  const uint32_t orig = addr;  // messages name the address the core used
  const Segment* s = bus_.find(addr);
  if (s && s->row && s->row->kind == RowKind::kAlias && s->serves(&c)) {
    addr = addr - s->row->base + s->row->view;
    s = bus_.find(addr);
  }
  if (s && s->mem && s->serves(&c)) {
    Memory& m = *s->mem;
    Region& r = m.region();
    const uint32_t off = s->off(addr);
    if (size > r.size - off) {
      fault(c, StopReason::kBadAddress,
            addr_msg(what, orig, size) + " runs past the end of memory");
      return Acc::kFault;
    }
    const bool mis = (addr & (size - 1)) != 0;
    const uint32_t n = mis ? 2 : 1;  // a misaligned access takes two memory transactions
    if (m.banked(c.fc)) {
      for (uint32_t k = 0; k < n; ++k) {
        const uint64_t w = l1_bank_wait(L1Tcdm::bank_of(addr + 4 * k), c.cycle + *cyc - 1);
        *cyc += w;
        c.stall[kStallBankConflict] += w;
        c.tcdm_cont += w;
        if (k) add_stall(c, cyc, 1, kStallMisaligned);
      }
    } else {
      const uint32_t lat = m.latency(c.fc);
      add_stall(c, cyc, lat - 1, kStallL2Access);
      if (mis) add_stall(c, cyc, lat, kStallMisaligned);
      if (lat > 1 && store) c.ext_stores++, c.ext_store_cyc += lat * n;
      if (lat > 1 && !store) c.ext_loads++, c.ext_load_cyc += lat * n;
    }
    if (store) {
      std::memcpy(r.mem.data() + off, val, size);
      r.invalidate(off, size);
      return Acc::kOk;
    }
    uint32_t v = 0;
    std::memcpy(&v, r.mem.data() + off, size);
    if (s->row->view == kL1ViewTestAndSet) {
      std::memset(r.mem.data() + off, 0xff, size);
      r.invalidate(off, size);
    }
    *val = v;
    return Acc::kOk;
  }
  if (addr & (size - 1)) {
    fault(c, StopReason::kMisaligned,
          addr_msg(store ? "misaligned device store" : "misaligned device load", orig, size));
    return Acc::kFault;
  }
  const uint32_t sh = 8 * (addr & 3);
  const uint32_t mask = size == 4 ? 0xffffffffu : (1u << (8 * size)) - 1;
  uint32_t v = store ? (*val & mask) << sh : 0;
  const Acc a = device_access(c, s, addr & ~3u, &v, store, cyc);
  if (a == Acc::kNoReg) {
    fault(c, StopReason::kBadAddress, addr_msg(what, orig, size) + " outside any memory or device");
    return Acc::kFault;
  }
  if (a == Acc::kOk && !store) *val = (v >> sh) & mask;
  return a;
}

// A register access: the window's latency, then the device of the row.
Acc Machine::device_access(Core& c, const Segment* s, uint32_t addr, uint32_t* val, bool store,
                           uint64_t* cyc) {
  c.yield = true;
  if (!s) return Acc::kNoReg;
  Access a{c, cyc, 0};
  if (s->window) {
    const uint32_t view = s->window->view;
    const uint32_t lat = view == kSocPeriphLatency  ? (c.fc ? tm_.fc_soc_periph : tm_.cl_soc_periph)
                         : view == kFcPeriphLatency ? (c.fc ? tm_.fc_fc_periph : tm_.cl_fc_periph)
                                                    : (c.fc ? tm_.fc_cl_periph : tm_.cl_periph);
    a.latency_stall = lat - 1;
    add_stall(c, cyc, lat - 1, kStallPeriph);
  }
  if (!s->dev || s->mem || !s->serves(&c)) return Acc::kNoReg;
  const uint32_t off = s->off(addr);
  return store ? s->dev->write(a, s->row->view, off, *val)
               : s->dev->read(a, s->row->view, off, val);
}

void Machine::raise(uint32_t core_mask, uint32_t bits, uint64_t tick) {
  eu_->raise(core_mask, bits, tick);
}

void Machine::raise_fc(uint32_t bits, uint64_t tick) {
  Core& fc = cores_[kFc];
  if (fc.state == CoreState::kSleeping && fc.wait == Wait::kFcEvent) {
    wake(fc, tick, 0);
    return;
  }
  fc_events_ |= bits;
}

void Machine::fc_wfi(Core& c, uint64_t cyc) {
  if (fc_events_) {  // an event came since the last wfi: it ends this one at once
    fc_events_ = 0;
    return;
  }
  sleep(c, Wait::kFcEvent, kStallEventWait, 0, cyc);
}

bool Machine::ecall(Core& c) {
  uint32_t nr = c.x[17];
  if (nr == 64) {
    uint32_t fd = c.x[10], buf = c.x[11], len = c.x[12];
    if (fd != 1 && fd != 2) {
      fault(c, StopReason::kBadSyscall, "write to fd " + std::to_string(fd) + " (only 1 and 2)");
      return false;
    }
    if (len > (1u << 20)) {
      fault(c, StopReason::kBadSyscall, "write of more than 1 MB");
      return false;
    }
    std::vector<char> tmp(len);
    if (len && !peek(buf, tmp.data(), len)) {
      fault(c, StopReason::kBadAddress, addr_msg("write() buffer", buf, len) + " outside memory");
      return false;
    }
    uint32_t stream = c.fc ? (plat_->fc_cluster_id << 4) : static_cast<uint32_t>(c.id);
    for (char ch : tmp) console_->put(stream, ch);
    c.x[10] = len;
    return true;
  }
  if (nr == 93 || nr == 94) {
    exit(c, static_cast<int>(c.x[10]));
    return true;
  }
  fault(c, StopReason::kBadSyscall,
        "ecall with a7=" + std::to_string(nr) + " (only write 64, exit 93/94)");
  return false;
}

// ---- CSRs -------------------------------------------------------------------------------

uint32_t Machine::perf_event(const Core& c, int n) const {
  switch (n) {
    case 0:
      return static_cast<uint32_t>(c.cycle - c.sleep_cycles);
    case 1:
      return static_cast<uint32_t>(c.instret);
    case 2:
      return static_cast<uint32_t>(c.stall[kStallLoadUse]);
    case 3:
      return static_cast<uint32_t>(c.stall[kStallBranch]);
    case 4:
      return static_cast<uint32_t>(c.icache_misses);
    case 5:
      return static_cast<uint32_t>(c.loads);
    case 6:
      return static_cast<uint32_t>(c.stores);
    case 7:
      return static_cast<uint32_t>(c.jumps);
    case 8:
      return static_cast<uint32_t>(c.branches);
    case 9:
      return static_cast<uint32_t>(c.taken);
    case 10:
      return static_cast<uint32_t>(c.compressed);
    case 11:
      return static_cast<uint32_t>(c.elw);
    case 12:
      return static_cast<uint32_t>(c.ext_loads);
    case 13:
      return static_cast<uint32_t>(c.ext_stores);
    case 14:
      return static_cast<uint32_t>(c.ext_load_cyc);
    case 15:
      return static_cast<uint32_t>(c.ext_store_cyc);
    case 16:
      return static_cast<uint32_t>(c.tcdm_cont);
    default:
      return 0;
  }
}

void Machine::perf_commit(Core& c) {
  perf_fold(c);
  c.pcer = c.perf_next[0], c.pcmr = c.perf_next[1];
  c.perf_pending = false;
}

void Machine::perf_fold(Core& c) {
  for (int n = 0; n < 17; ++n) {
    uint32_t ev = perf_event(c, n);
    if ((c.pcmr & 1) && ((c.pcer >> n) & 1)) c.pc_base[n] += ev - c.pc_snap[n];
    c.pc_snap[n] = ev;
  }
}

bool Machine::csr_access(Core& c, uint32_t csr, uint32_t kind, uint32_t src, bool write,
                         uint32_t* old) {
  auto apply = [&](uint32_t cur) {
    return kind == 0 ? src : kind == 1 ? (cur | src) : (cur & ~src);
  };
  auto rw = [&](uint32_t& reg) {
    *old = reg;
    if (write) reg = apply(reg);
    return true;
  };
  auto ro = [&](uint32_t v) {
    *old = v;
    if (write) {
      char b[64];
      std::snprintf(b, sizeof b, "write to read-only CSR 0x%03x", csr);
      fault(c, StopReason::kIllegalInstruction, b);
      return false;
    }
    return true;
  };
  switch (csr) {
    case 0x300:
      return rw(c.mstatus);
    case 0x301:
      return ro(0x40801104);  // RV32 IMC + X
    case 0x304:
      return rw(c.mie);
    case 0x305:
      return rw(c.mtvec);
    case 0x340:
      return rw(c.mscratch);
    case 0x341:
      return rw(c.mepc);
    case 0x342:
      return rw(c.mcause);
    case 0x343:
      return rw(c.mtval);
    case 0x344:
      return ro(0);
    case 0xF11:
    case 0xF12:
    case 0xF13:
      return ro(0);
    case 0xF14:
    case 0x014:
      return ro(c.hartid);
    case 0xC10:
      return ro(3);
    default:
      break;
  }
  if (csr >= 0x7B0 && csr <= 0x7B6 && (csr & 3) != 3) {  // hardware loops 0 (0x7B0..) and 1
    const int l = (csr >> 2) & 1;
    uint32_t* const regs[3] = {&c.lp_start[l], &c.lp_end[l], &c.lp_count[l]};
    const bool r = rw(*regs[csr & 3]);
    c.hwl = c.lp_count[0] | c.lp_count[1];
    return r;
  }
  if (csr == plat_->csr_pcer || csr == plat_->csr_pcmr) {
    // The new configuration counts from the next instruction: this one is counted as the
    // old one says (an enabling write is not counted, a disabling one is); perf_commit().
    const int k = csr == plat_->csr_pcer ? 0 : 1;
    uint32_t& next = c.perf_next[k];
    if (!c.perf_pending) c.perf_next[0] = c.pcer, c.perf_next[1] = c.pcmr;
    *old = k ? c.pcmr : c.pcer;
    if (write) next = apply(next), c.perf_pending = true, c.yield = true;
    return true;
  }
  if (csr >= 0x780 && csr <= 0x79F) {
    perf_fold(c);
    if (csr == 0x79F) {
      *old = 0;
      if (write) {
        for (int n = 0; n < 32; ++n) c.pc_base[n] = apply(0);
      }
      return true;
    }
    int n = static_cast<int>(csr - 0x780);
    *old = static_cast<uint32_t>(c.pc_base[n]);
    if (write) c.pc_base[n] = apply(*old);
    return true;
  }
  // The standard counters (machine 0xB00.., user 0xC00.., events 0x320..): GAP8's cores have
  // none of them and read 0; pulp-open counts mcycle and reads 0 for the others (GAP8.md).
  // The user views are read-only.
  const bool counter =
      (csr & 0xF60) == 0xB00 || (csr & 0xF60) == 0xC00 || (csr >= 0x320 && csr <= 0x33F);
  if (counter) {
    const uint32_t n = csr & 0x1F, hi = (csr >> 7) & 1;
    const uint32_t v = plat_->has_mcycle && n == 0 && csr >= 0xB00
                           ? static_cast<uint32_t>(hi ? c.cycle >> 32 : c.cycle)
                           : 0;
    if (csr >= 0xC00) return ro(v);
    *old = v;  // writes are ignored
    return true;
  }
  char b[64];
  std::snprintf(b, sizeof b, "unknown CSR 0x%03x on platform %s", csr, plat_->name);
  fault(c, StopReason::kIllegalInstruction, b);
  return false;
}

// ---- stopping ---------------------------------------------------------------------------

void Machine::fault(Core& c, StopReason r, const std::string& why) {
  if (stop_) return;
  stop_ = true;
  if (r != StopReason::kDeadlock && r != StopReason::kMaxCycles) {
    if (running_)
      settle(c.cycle * c.period, c.id);
    else
      settle(event_tick_, -1);
  }
  c.yield = true;
  end_tick_ = c.cycle * c.period;
  std::string insn = "?";
  uint32_t off;
  const Region* reg = region_of(c.pc, &off, &c);
  if (reg && off + 2 <= reg->size) {
    uint32_t w = 0;
    std::memcpy(&w, reg->mem.data() + off, reg->size - off >= 4 ? 4 : 2);
    insn = disasm_word(w, c.pc);
  }
  char b[64];
  std::snprintf(b, sizeof b, " pc=0x%08x ", c.pc);
  result_.reason = r;
  result_.message = core_name(c.id) + b + "`" + insn + "`: " + why;
}

void Machine::exit(Core& c, int status) {
  if (stop_) return;
  stop_ = true;
  settle(c.cycle * c.period, c.id);
  c.yield = true;
  end_tick_ = (c.cycle + 1) * c.period;
  result_.reason = StopReason::kExit;
  result_.guest_status = status;
}

// ---- scheduling -------------------------------------------------------------------------

void Machine::start_core(int i, uint32_t boot, uint64_t tick) {
  Core& c = cores_[i];
  if (c.state != CoreState::kOff) return;
  c.pc = plat_->boot_low_0x80 ? ((boot & ~0xffu) | 0x80) : boot;
  c.cycle = cycle_at(c, tick);
  c.state = CoreState::kRunning;
  c.started = true;
  c.seg_start = c.cycle * c.period;
  pos_[i] = c.cycle * c.period;
  reorder_ = true;
}

void Machine::sleep(Core& c, Wait w, int cause, uint32_t arg, uint64_t cyc) {
  c.state = CoreState::kSleeping;
  c.wait = w;
  c.wait_rd = 0;
  c.wait_cause = static_cast<uint8_t>(cause);
  c.wait_arg = arg;
  c.wait_pc = c.pc;
  c.sleep_start = c.cycle + cyc;
  c.yield = true;
  pos_[c.id] = kNever;
  reorder_ = true;
  if (trace_) trace_busy_end(c, c.sleep_start * c.period);
}

void Machine::wake(Core& c, uint64_t tick, uint32_t value) {
  uint64_t resume = std::max(c.sleep_start, cycle_at(c, tick) + 1) + tm_.wake;
  uint64_t slept = resume - c.sleep_start;
  c.sleep_cycles += slept;
  c.stall[c.wait_cause] += slept;
  if (c.wait_rd) c.x[c.wait_rd] = value;
  c.cycle = resume;
  c.state = CoreState::kRunning;
  c.wait = Wait::kNone;
  c.load_mask = 0;
  pos_[c.id] = c.cycle * c.period;
  reorder_ = true;
  if (trace_) {
    trace(c.id, stall_cause_name(c.wait_cause), c.sleep_start * c.period, resume * c.period, "");
    c.seg_start = resume * c.period;
  }
}

RunResult Machine::run() {
  Core& fc = cores_[kFc];
  fc.state = CoreState::kRunning;
  fc.started = true;
  for (int i = 0; i < kNumCores; ++i) {
    const Core& c = cores_[i];
    pos_[i] = c.state == CoreState::kRunning ? c.cycle * c.period : kNever;
  }
  if (trace_) {
    std::fputs("{\"displayTimeUnit\":\"ns\",\"traceEvents\":[\n", trace_.get());
    const char* extra[] = {"dma", "udma", "regions"};
    for (int i = 0; i < kNumCores + 3; ++i) {
      int tid = i < kNumCores ? i : (i == kNumCores ? 20 : i == kNumCores + 1 ? 21 : 30);
      std::string n = i < kNumCores ? core_name(i) : extra[i - kNumCores];
      std::fprintf(trace_.get(),
                   "%s{\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":0,\"tid\":%d,\"args\":{"
                   "\"name\":\"%s\"}}\n",
                   trace_first_ ? "" : ",", tid, n.c_str());
      trace_first_ = false;
    }
  }
  // A limit past what the ticks can count is no limit.
  const uint64_t time_limit = cfg_.max_cycles && cfg_.max_cycles < kNever / clk_.fc_period
                                  ? cfg_.max_cycles * clk_.fc_period
                                  : kNever;
  // Running ahead packs a tick and a core index in one word (run_ahead): ticks below 2^58.
  if (cfg_.lockstep || itrace_ || time_limit >= (uint64_t{1} << 58))
    run_lockstep(time_limit);
  else
    run_ahead(time_limit);
  if (end_tick_ == 0) {
    for (const Core& c : cores_) end_tick_ = std::max(end_tick_, c.cycle * c.period);
  }
  console_->flush();
  RunResult r = result_;
  collect_stats(&r);
  if (trace_) {
    for (Core& c : cores_) {
      if (c.state == CoreState::kRunning) trace_busy_end(c, std::max(end_tick_, c.seg_start));
      if (c.state == CoreState::kSleeping && end_tick_ > c.sleep_start * c.period) {
        trace(c.id, stall_cause_name(c.wait_cause), c.sleep_start * c.period, end_tick_, "");
      }
    }
    std::fputs("]}\n", trace_.get());
    trace_.reset();
  }
  itrace_.reset();
  if (stats_) {
    const std::string j = stats_json(r);
    std::fwrite(j.data(), 1, j.size(), stats_.get());
    stats_.reset();
  }
  return r;
}

// The sleeping cores, each with the PC of the instruction it waits in.
std::string Machine::asleep_list() const {
  std::string who;
  for (int i = 0; i < kNumCores; ++i) {
    const Core& c = cores_[i];
    if (c.state != CoreState::kSleeping) continue;
    char b[32];
    std::snprintf(b, sizeof b, " pc=0x%08x", c.wait_pc);
    who += (who.empty() ? " " : ", ") + core_name(i) + b;
  }
  return who;
}

// The end of the run when no core can go on (every core asleep, nothing pending) or the
// next instruction starts at --max-cycles; true when the run stops.
bool Machine::deadlock_or_limit(int best, uint64_t bt, uint64_t te, uint64_t time_limit) {
  if (best < 0 && te == kNever) {
    int first = 0;
    while (first < kNumCores && cores_[first].state != CoreState::kSleeping) ++first;
    Core& c = cores_[first < kNumCores ? first : kFc];
    c.pc = c.wait_pc;  // the message names the instruction that waits
    fault(c, StopReason::kDeadlock,
          "deadlock: every core is asleep and no event is pending (asleep:" + asleep_list() + ")");
    return true;
  }
  if (te > bt && bt >= time_limit) {
    const std::string asleep = asleep_list();
    fault(cores_[best], StopReason::kMaxCycles,
          "simulated time passed --max-cycles=" + std::to_string(cfg_.max_cycles) + " FC cycles" +
              (asleep.empty() ? "" : " (asleep:" + asleep + ")"));
    return true;
  }
  return false;
}

// The reference order: the core whose next instruction starts first runs it (ties in core
// index order, the order of bank arbitration), device events before the instructions that
// start at or after them.
void Machine::run_lockstep(uint64_t time_limit) {
  while (!stop_) {
    int best = -1;
    uint64_t bt = kNever, second = kNever;
    for (int i = 0; i < kNumCores; ++i) {
      const uint64_t t = pos_[i];
      if (t < bt) {
        second = bt, bt = t, best = i;
      } else if (t < second) {
        second = t;
      }
    }
    uint64_t te = events_.empty() ? kNever : events_.top().tick;
    if (deadlock_or_limit(best, bt, te, time_limit)) break;
    if (te <= bt) {
      Ev e = events_.top();
      events_.pop();
      running_ = nullptr, event_tick_ = e.tick;
      e.dev->complete(e.tag);
      continue;
    }
    if (second == bt) {
      // Several cores at the same time: one instruction each, in index order (the order
      // of arbitration), without rescanning between them.
      for (int i = best; i < kNumCores && !stop_; ++i) {
        if (pos_[i] != bt) continue;
        Core& c = cores_[i];
        running_ = &c;
        run_core(c, c.cycle + 1, 0);
        if (c.state == CoreState::kRunning) pos_[i] = c.cycle * c.period;
      }
      continue;
    }
    Core& c = cores_[best];
    uint64_t lim = std::min(std::min(second, te), time_limit);
    uint64_t lc = lim == kNever ? kNever : (lim + c.period - 1) / c.period;
    if (lc <= c.cycle) lc = c.cycle + 1;
    running_ = &c;
    run_core(c, lc, 0);
    if (c.state == CoreState::kRunning) pos_[best] = c.cycle * c.period;
  }
}

// The same order for everything shared, fewer decisions: the first core (by next
// instruction, then index) runs what the reference order would run before any other core
// or event (the safe limit: the second core's position, the next event, --max-cycles),
// then goes on through its private instructions up to its next shared one or a quantum,
// from a checkpoint. The others meet its shared instruction in order; if one of them, or
// an event, stops the run earlier, settle() takes it back to where the reference order
// leaves it. Same-period limits need no division; sleeping cores are never chosen.
void Machine::run_ahead(uint64_t time_limit) {
  constexpr uint64_t kQuantum = 4096;  // cycles a core may run ahead of the safe limit
  const uint64_t limit_cycle[2] = {
      time_limit == kNever ? kNever : (time_limit + clk_.cl_period - 1) / clk_.cl_period,
      time_limit == kNever ? kNever : (time_limit + clk_.fc_period - 1) / clk_.fc_period};
  // The cores by (next instruction's tick, index), as sorted keys tick << 4 | index (the
  // ticks stay below 2^58, run(); a sleeping core's kNever sorts last): the first runs, the
  // second bounds it. After a run only the first moves (replace_first_key);
  // sleeping, waking and starting cores and settle() ask for a full sort.
  uint64_t key[kNumCores];
  auto key_of = [&](int i) { return (pos_[i] << 4) | static_cast<uint64_t>(i); };
  reorder_ = true;
  while (!stop_) {
    if (reorder_) {
      reorder_ = false;
      for (int i = 0; i < kNumCores; ++i) {
        const uint64_t v = key_of(i);
        int j = i;
        for (; j > 0 && v < key[j - 1]; --j) key[j] = key[j - 1];
        key[j] = v;
      }
    }
    int best = static_cast<int>(key[0] & 15), sec = static_cast<int>(key[1] & 15);
    const uint64_t bt = pos_[best], st = pos_[sec];
    if (bt == kNever) best = -1;
    if (st == kNever) sec = -1;
    const uint64_t te = events_.empty() ? kNever : events_.top().tick;
    if ((best < 0 || bt >= time_limit) && deadlock_or_limit(best, bt, te, time_limit)) break;
    if (te <= bt) {
      Ev e = events_.top();
      events_.pop();
      running_ = nullptr, event_tick_ = e.tick;
      e.dev->complete(e.tag);
      continue;
    }
    Core& c = cores_[best];
    c.ahead = false;  // what it ran ahead is now before every other core
    // Safe: start tick t < cap, and before the second core (at its tick too if its index
    // is higher).
    const uint64_t cap = std::min(te, time_limit);
    const uint64_t tie = static_cast<uint64_t>(best < sec);
    uint64_t lc;
    if (sec >= 0 && st + tie <= cap) {
      const Core& o = cores_[sec];
      lc = o.period == c.period ? o.cycle + tie : (st + tie + c.period - 1) / c.period;
    } else {
      lc = cap == kNever ? kNever : (cap + c.period - 1) / c.period;
    }
    const uint64_t lim_c = limit_cycle[c.fc ? 1 : 0];
    const uint64_t ahead = lc >= lim_c || lim_c - lc < kQuantum ? lim_c : lc + kQuantum;
    running_ = &c;
    run_core(c, lc, ahead);
    const uint64_t np = c.cycle * c.period;
    pos_[best] = c.state == CoreState::kRunning ? np : pos_[best];
    if (!reorder_) replace_first_key(key, kNumCores, key_of(best));
  }
}

void Machine::settle(uint64_t tick, int who) {
  if (cfg_.lockstep || itrace_) return;
  Core* const actor = running_;
  for (int k = 0; k < kNumCores; ++k) {
    Core& c = cores_[k];
    if (!c.ahead || c.state != CoreState::kRunning) continue;
    // The reference order has run c's instructions that start before (tick, who).
    const uint64_t until = tick + (who >= 0 && k < who ? 1 : 0);
    if (pos_[k] < until) continue;
    c.restore_checkpoint();
    const uint64_t lc = (until + c.period - 1) / c.period;
    running_ = &c;
    run_core(c, lc, 0);
    pos_[k] = c.cycle * c.period;
    reorder_ = true;
  }
  running_ = actor;
}

// A write is about to destroy decoded instructions, or the cluster's instruction cache is
// about to change: the cores ahead of the actor may have run those instructions or looked
// at the cache; they go back to the actor's position first (seeing what they saw).
void Machine::code_write() {
  if (!running_) {
    settle(event_tick_, -1);
    return;
  }
  settle(running_->cycle * running_->period, running_->id);
  running_->yield = true;  // its safe limit came from positions that may have moved back
}

// ---- statistics and traces ---------------------------------------------------------------

CoreStats Machine::core_stats(const Core& c) const {
  CoreStats s;
  s.name = core_name(c.id);
  s.hartid = c.hartid;
  s.started = c.started;
  s.cycles = c.started ? c.cycle : 0;
  s.instructions = c.instret;
  std::memcpy(s.stalls, c.stall, sizeof s.stalls);
  if (c.state == CoreState::kSleeping) {  // count the sleep up to the end of the run
    uint64_t end = std::max(c.sleep_start, cycle_at(c, end_tick_));
    s.stalls[c.wait_cause] += end - c.sleep_start;
    s.cycles = end;
  }
  s.loads = c.loads, s.stores = c.stores, s.branches = c.branches, s.taken_branches = c.taken;
  s.jumps = c.jumps, s.compressed = c.compressed;
  s.icache_misses = c.icache_misses;
  return s;
}

void Machine::collect_stats(RunResult* r) {
  r->exit_code = exit_code_of(r->reason, r->guest_status);
  r->console = console_->text();
  RunStats& s = r->stats;
  s.platform = plat_->name;
  s.fc_mhz = cfg_.fc_mhz, s.cl_mhz = cfg_.cl_mhz;
  s.fc_cycles = end_tick_ / clk_.fc_period;
  s.cl_cycles = end_tick_ / clk_.cl_period;
  s.seconds = static_cast<double>(end_tick_) / static_cast<double>(clk_.ticks_per_sec);
  for (const Core& c : cores_) {
    s.cores.push_back(core_stats(c));
    s.instructions += c.instret;
  }
  for (const auto& d : bus_.devices()) {
    if (d) d->add_stats(&s);
  }
}

void Machine::trace(int tid, const char* name, uint64_t t0, uint64_t t1, const std::string& args) {
  if (!trace_ || t1 <= t0) return;
  if (++trace_events_ > 4000000) return;  // keep files openable
  double us = static_cast<double>(clk_.ticks_per_sec) / 1e6;
  std::fprintf(
      trace_.get(),
      ",{\"name\":\"%s\",\"ph\":\"X\",\"pid\":0,\"tid\":%d,\"ts\":%.6f,\"dur\":%.6f%s%s%s}\n", name,
      tid, static_cast<double>(t0) / us, static_cast<double>(t1 - t0) / us,
      args.empty() ? "" : ",\"args\":{", args.c_str(), args.empty() ? "" : "}");
}

void Machine::trace_busy_end(Core& c, uint64_t tick) {
  trace(c.id, "busy", c.seg_start, tick, "");
  c.seg_start = tick;
}

void Machine::itrace(const Core& c, const Decoded& d) {
  std::fprintf(itrace_.get(), "%-4s %12" PRIu64 " %08x %08x %s\n", core_name(c.id).c_str(), c.cycle,
               c.pc, d.len == 2 ? (d.raw & 0xffff) : d.raw, disasm(d, c.pc).c_str());
}

}  // namespace gap8emu
