// The instruction interpreter and the RI5CY pipeline timing (one cycle per instruction plus
// the stalls of the timing table). run_core() is the hot loop of the emulator: threaded
// dispatch (one computed goto per handler, GCC/Clang labels-as-values) over the per-address
// pre-decoded instructions, with the aligned L1/L2 accesses inline and devices out of line.
#include <cstring>

#include "icache.h"
#include "machine.h"

namespace gap8emu {
namespace {

inline uint32_t bit(uint32_t r) {
  return r ? (1u << r) : 0u;
}
inline int32_t sh(uint32_t v, int i) {
  return static_cast<int16_t>(v >> (16 * i));
}
inline uint32_t uh(uint32_t v, int i) {
  return (v >> (16 * i)) & 0xffff;
}
inline int32_t sb(uint32_t v, int i) {
  return static_cast<int8_t>(v >> (8 * i));
}
inline uint32_t ub(uint32_t v, int i) {
  return (v >> (8 * i)) & 0xff;
}

__attribute__((always_inline)) inline uint32_t simd_b(const Decoded* d, const uint32_t* x, bool h) {
  if (d->mode == 0) return x[d->rs2];
  if (d->mode == 1)
    return h ? (x[d->rs2] & 0xffff) * 0x00010001u : (x[d->rs2] & 0xff) * 0x01010101u;
  return d->imm2;
}

inline uint32_t clz32(uint32_t v) {
  return v ? static_cast<uint32_t>(__builtin_clz(v)) : 32;
}

inline int32_t clip(int32_t v, int32_t lo, int32_t hi) {
  return v < lo ? lo : v > hi ? hi : v;
}

// Bit fields of the p.extract / p.insert / p.bclr / p.bset family: w1 = width - 1, pos =
// lowest bit; a field that would pass bit 31 ends there.
inline uint32_t bits_mask(uint32_t w1, uint32_t pos) {
  const uint32_t low = w1 >= 31 ? 0xffffffffu : (2u << w1) - 1u;
  return low << pos;
}
inline uint32_t bits_extract(uint32_t v, uint32_t w1, uint32_t pos, bool sign) {
  uint32_t top = w1 + pos > 31 ? 31 - pos : w1;  // the field's last bit, relative to pos
  uint32_t f = (v >> pos) & bits_mask(top, 0);
  if (sign && top < 31 && ((f >> top) & 1u)) f |= ~bits_mask(top, 0);
  return f;
}
inline uint32_t bits_insert(uint32_t rd, uint32_t v, uint32_t w1, uint32_t pos) {
  const uint32_t m = bits_mask(w1, pos);
  return (rd & ~m) | ((v << pos) & m);
}

// Fixed-size memory words (a constant size, so no library call).
template <unsigned N>
inline uint32_t rd_mem(const uint8_t* p) {
  if (N == 1) return *p;
  if (N == 2) {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
template <unsigned N>
inline void wr_mem(uint8_t* p, uint32_t v) {
  if (N == 1) {
    *p = static_cast<uint8_t>(v);
  } else if (N == 2) {
    uint16_t h = static_cast<uint16_t>(v);
    std::memcpy(p, &h, 2);
  } else {
    std::memcpy(p, &v, 4);
  }
}

}  // namespace

// Instructions that touch what other cores or devices see (memory, devices, CSRs, system
// calls, sleeping) or that always fault: a core running ahead stops before them.
constexpr bool op_shared(Op op) {
  switch (op) {
    case OP_INVALID:
    case OP_LB:
    case OP_LH:
    case OP_LW:
    case OP_LBU:
    case OP_LHU:
    case OP_SB:
    case OP_SH:
    case OP_SW:
    case OP_P_ELW:
    case OP_ECALL:
    case OP_EBREAK:
    case OP_WFI:
    case OP_CSRRW:
    case OP_CSRRS:
    case OP_CSRRC:
    case OP_CSRRWI:
    case OP_CSRRSI:
    case OP_CSRRCI:
      return true;
    default:
      return false;
  }
}

void Machine::run_core(Core& c, uint64_t limit, uint64_t ahead_limit) {
#define GAP8EMU_OP_LABEL(n) &&L_##n,
  static const void* const kHandlers[OP_COUNT] = {GAP8EMU_OPS(GAP8EMU_OP_LABEL)};
#undef GAP8EMU_OP_LABEL
  // Past the safe limit, the same handlers except that a shared instruction ends the run
  // before it executes.
#define GAP8EMU_AHEAD_LABEL(n) op_shared(OP_##n) ? &&ahead_stop : &&L_##n,
  static const void* const kAhead[OP_COUNT] = {GAP8EMU_OPS(GAP8EMU_AHEAD_LABEL)};
#undef GAP8EMU_AHEAD_LABEL
  const void* const* tbl = kHandlers;
  // The core's hot state lives in locals while it runs; SYNC() writes it back before every
  // out-of-line call (devices, CSRs, faults read it) and on the way out. During an
  // instruction c.pc, c.cycle ... describe the state before it, as the devices expect.
  uint32_t* const x = c.x;
  const Decoded* d = nullptr;
  const Decoded* dec = nullptr;  // decode cache of the fetch window, indexed by (pc-fbase)/2
  uint32_t fbase = 0, fsize = 0;
  uint32_t pc = c.pc, off = 0, npc = 0;
  // Registers loaded by the previous instruction until the load-use check of the current
  // one, then those loaded by the current one.
  uint32_t lm = c.load_mask;
  // Instructions that start before lim run as in lockstep (every other core is past them);
  // then, up to ahead_limit, only private ones (run-ahead, after a checkpoint).
  uint64_t cycle = c.cycle, cyc = 0, lim = limit;
  uint64_t icount = c.instret, ccount = c.compressed;  // retired, compressed
  const bool itr = itrace_ != nullptr;                 // trace: every instruction through fetch
  // The instruction cache of the fetch window when the code there is cached (else null),
  // and the bytes [fl, fl + fsp) an instruction may come from without a fetch that matters:
  // the core's fetch buffer (Core::fline), or, while the cache is unchanged (its epoch), the
  // run of lines around it that were seen to hit (Core::wlo): a fetch there would hit and
  // change nothing. fext: every line of the run is in the cache (the buffer's line need not
  // be: another core's refill may have evicted it), so the run may grow. Core::fline is
  // brought up to date on the way out.
  const Icache* fic = c.fcache;
  uint32_t fl = c.fline, fsp = c.fspan;
  bool fext = false;
  if (fic && c.wep == fic->epoch()) {
    fl = c.wlo, fsp = c.wsize, fext = c.wext;
  } else if (fic) {
    fext = fic->hit(fl, cycle);
  }
  // Operands, read when the handler uses them (fewer live registers in the hot loop).
#define rs1v (x[d->rs1])
#define rs2v (x[d->rs2])
#define IMM (static_cast<uint32_t>(d->imm))

#define LAST_WR() bit(c.last_rd)
#define SYNC()             \
  {                        \
    c.pc = pc;             \
    c.cycle = cycle;       \
    c.load_mask = lm;      \
    c.instret = icount;    \
    c.compressed = ccount; \
  }
  // A device access, sleep or exit asks to leave after this instruction.
#define AFTER_CALL() \
  if (c.yield) lim = 0;

  // One bank access of a cluster core at the current cycle (see L1Tcdm::bank_wait).
#define L1_BANK(EA)                                                      \
  {                                                                      \
    const uint64_t w_ = l1_bank_wait(((EA) >> 2) & 15, cycle + cyc - 1); \
    if (w_) {                                                            \
      cyc += w_;                                                         \
      c.stall[kStallBankConflict] += w_;                                 \
      c.tcdm_cont += w_;                                                 \
    }                                                                    \
  }
  // Aligned L1 (cluster cores) and L2 accesses inline, the rest in slow_load/slow_store.
#define MEM_LOAD(SIZE, EA, V, R)                                  \
  {                                                               \
    c.loads++;                                                    \
    const uint32_t o1_ = (EA)-kL1Base, o2_ = (EA)-kL2Base;        \
    if (!((EA) & (SIZE - 1)) && o1_ < kL1Size && !c.fc) {         \
      L1_BANK(EA);                                                \
      V = rd_mem<SIZE>(l1r_->mem.data() + o1_);                   \
      R = Acc::kOk;                                               \
    } else if (!((EA) & (SIZE - 1)) && o2_ < kL2Size) {           \
      const uint32_t lat_ = c.fc ? tm_.fc_l2 : tm_.cl_l2;         \
      cyc += lat_ - 1;                                            \
      c.stall[kStallL2Access] += lat_ - 1;                        \
      c.ext_loads++;                                              \
      c.ext_load_cyc += lat_;                                     \
      V = rd_mem<SIZE>(l2r_->mem.data() + o2_);                   \
      R = Acc::kOk;                                               \
    } else {                                                      \
      SYNC();                                                     \
      uint64_t cy_ = cyc; /* copies: no address of a hot local */ \
      uint32_t v_ = 0;                                            \
      R = slow_load(c, EA, SIZE, &v_, &cy_, false);               \
      V = v_, cyc = cy_;                                          \
      AFTER_CALL();                                               \
    }                                                             \
  }
#define MEM_STORE(SIZE, EA, V, R)                          \
  {                                                        \
    c.stores++;                                            \
    const uint32_t o1_ = (EA)-kL1Base, o2_ = (EA)-kL2Base; \
    if (!((EA) & (SIZE - 1)) && o1_ < kL1Size && !c.fc) {  \
      L1_BANK(EA);                                         \
      wr_mem<SIZE>(l1r_->mem.data() + o1_, V);             \
      if (l1r_->in_code(o1_, SIZE)) {                      \
        SYNC();                                            \
        l1r_->invalidate(o1_, SIZE);                       \
        AFTER_CALL();                                      \
      }                                                    \
      R = Acc::kOk;                                        \
    } else if (!((EA) & (SIZE - 1)) && o2_ < kL2Size) {    \
      const uint32_t lat_ = c.fc ? tm_.fc_l2 : tm_.cl_l2;  \
      cyc += lat_ - 1;                                     \
      c.stall[kStallL2Access] += lat_ - 1;                 \
      c.ext_stores++;                                      \
      c.ext_store_cyc += lat_;                             \
      wr_mem<SIZE>(l2r_->mem.data() + o2_, V);             \
      if (l2r_->in_code(o2_, SIZE)) {                      \
        SYNC();                                            \
        l2r_->invalidate(o2_, SIZE);                       \
        AFTER_CALL();                                      \
      }                                                    \
      R = Acc::kOk;                                        \
    } else {                                               \
      SYNC();                                              \
      uint64_t cy_ = cyc;                                  \
      R = slow_store(c, EA, SIZE, V, &cy_);                \
      cyc = cy_;                                           \
      AFTER_CALL();                                        \
    }                                                      \
  }

  // Effective address of loads and stores (mode: 0 imm, 1 imm post-inc, 2 reg, 3 reg
  // post-inc; the register offset is rs2 for loads, rs3 for stores).
#define EA_LOAD()                                                           \
  uint32_t base = x[d->rs1];                                                \
  uint32_t inc = (d->mode & 2) ? x[d->rs2] : static_cast<uint32_t>(d->imm); \
  uint32_t ea = (d->mode & 1) ? base : base + inc;
#define EA_STORE()                                                          \
  uint32_t base = x[d->rs1];                                                \
  uint32_t inc = (d->mode & 2) ? x[d->rs3] : static_cast<uint32_t>(d->imm); \
  uint32_t ea = (d->mode & 1) ? base : base + inc;
#define DO_LOAD(SIZE, EXT, ELW)                    \
  {                                                \
    EA_LOAD();                                     \
    uint32_t v = 0;                                \
    Acc r;                                         \
    if (ELW) {                                     \
      c.loads++;                                   \
      SYNC();                                      \
      uint64_t cy_ = cyc;                          \
      uint32_t v_ = 0;                             \
      r = slow_load(c, ea, SIZE, &v_, &cy_, true); \
      v = v_, cyc = cy_;                           \
      AFTER_CALL();                                \
    } else {                                       \
      MEM_LOAD(SIZE, ea, v, r);                    \
    }                                              \
    if (r == Acc::kFault) return;                  \
    if (d->mode & 1) x[d->rs1] = base + inc;       \
    if (r == Acc::kOk) {                           \
      x[d->rd] = EXT;                              \
      lm = bit(d->rd);                             \
    } else {                                       \
      c.wait_rd = d->rd;                           \
    }                                              \
    NEXT;                                          \
  }
#define DO_STORE(SIZE)                       \
  {                                          \
    EA_STORE();                              \
    Acc r;                                   \
    MEM_STORE(SIZE, ea, x[d->rs2], r);       \
    if (r == Acc::kFault) return;            \
    if (d->mode & 1) x[d->rs1] = base + inc; \
    NEXT;                                    \
  }
  // A taken branch or jump to a 32-bit instruction that straddles two words costs a cycle
  // more; a compressed target never does.
  // A target already decoded says its length (its bytes cannot have changed since: a write
  // would have dropped the entry); running ahead, reading the bytes of one not decoded yet
  // could see them before a write that comes first in order, so the run-ahead is undone
  // when the core reaches it (it is not decoded: `fetch`).
  bool unsure = false;
  auto wide_at = [&](uint32_t t) {
    const uint32_t o = t - fbase;
    if (o < fsize && dec[o >> 1].op != OP_INVALID) return dec[o >> 1].len == 4;
    if (tbl == kAhead) unsure = true;
    return wide_insn_at(c, t);
  };
#define STRADDLE(T) (((T)&2) && wide_at(T) ? tm_.straddle : 0)
#define TAKEN()                                                  \
  {                                                              \
    npc = pc + static_cast<uint32_t>(d->imm);                    \
    c.taken++;                                                   \
    const uint32_t extra = tm_.branch_taken - 1 + STRADDLE(npc); \
    cyc += extra;                                                \
    c.stall[kStallBranch] += extra;                              \
  }
#define BR(COND)     \
  c.branches++;      \
  if (COND) TAKEN(); \
  NEXT;
#define SIMD_H(EXPR)                                           \
  {                                                            \
    uint32_t A = x[d->rs1], B = simd_b(d, x, true), R = 0;     \
    for (int i = 0; i < 2; ++i) {                              \
      int32_t a = sh(A, i), b = sh(B, i);                      \
      uint32_t ua = uh(A, i), uB = uh(B, i);                   \
      (void)a, (void)b, (void)ua, (void)uB;                    \
      R |= (static_cast<uint32_t>(EXPR) & 0xffff) << (16 * i); \
    }                                                          \
    x[d->rd] = R;                                              \
    NEXT;                                                      \
  }
#define SIMD_B(EXPR)                                        \
  {                                                         \
    uint32_t A = x[d->rs1], B = simd_b(d, x, false), R = 0; \
    for (int i = 0; i < 4; ++i) {                           \
      int32_t a = sb(A, i), b = sb(B, i);                   \
      uint32_t ua = ub(A, i), uB = ub(B, i);                \
      (void)a, (void)b, (void)ua, (void)uB;                 \
      R |= (static_cast<uint32_t>(EXPR) & 0xff) << (8 * i); \
    }                                                       \
    x[d->rd] = R;                                           \
    NEXT;                                                   \
  }
#define DOT_H(ACC, EXPR)                            \
  {                                                 \
    uint32_t A = x[d->rs1], B = simd_b(d, x, true); \
    uint32_t R = ACC ? x[d->rd] : 0;                \
    for (int i = 0; i < 2; ++i) {                   \
      int32_t a = sh(A, i), b = sh(B, i);           \
      uint32_t ua = uh(A, i), uB = uh(B, i);        \
      (void)a, (void)b, (void)ua, (void)uB;         \
      R += static_cast<uint32_t>(EXPR);             \
    }                                               \
    x[d->rd] = R;                                   \
    NEXT;                                           \
  }
#define DOT_B(ACC, EXPR)                             \
  {                                                  \
    uint32_t A = x[d->rs1], B = simd_b(d, x, false); \
    uint32_t R = ACC ? x[d->rd] : 0;                 \
    for (int i = 0; i < 4; ++i) {                    \
      int32_t a = sb(A, i), b = sb(B, i);            \
      uint32_t ua = ub(A, i), uB = ub(B, i);         \
      (void)a, (void)b, (void)ua, (void)uB;          \
      R += static_cast<uint32_t>(EXPR);              \
    }                                                \
    x[d->rd] = R;                                    \
    NEXT;                                            \
  }
#define CMP(E) ((E) ? 0xffffffffu : 0u)

  // Decode of the instruction at pc: operands, load-use stall, then its handler.
#define DISPATCH()            \
  cyc = 1;                    \
  if (d->reads & lm) {        \
    cyc = 2;                  \
    c.stall[kStallLoadUse]++; \
  }                           \
  lm = 0;                     \
  npc = pc + d->len;          \
  goto* tbl[d->op];

  // The end of every instruction, replicated into each handler so that each has its own
  // indirect jump: zero-overhead hardware loops (after the last instruction of a body,
  // branch back), the stack guard, retirement, the fetch of the next instruction.
#define NEXT                                                                       \
  {                                                                                \
    x[0] = 0;                                                                      \
    if (c.hwl && (pc == c.lp_end[0] || pc == c.lp_end[1]) && npc == pc + d->len) { \
      bool jumped = false;                                                         \
      if (pc == c.lp_end[0] && c.lp_count[0]) {                                    \
        if (--c.lp_count[0]) npc = c.lp_start[0], jumped = true;                   \
      }                                                                            \
      if (!jumped && pc == c.lp_end[1] && c.lp_count[1]) {                         \
        if (--c.lp_count[1]) npc = c.lp_start[1];                                  \
      }                                                                            \
      c.hwl = c.lp_count[0] | c.lp_count[1];                                       \
    }                                                                              \
    if (d->writes_sp && x[2] < c.stack_limit) goto stack_overflow;                 \
    cycle += cyc;                                                                  \
    icount++;                                                                      \
    ccount += d->len == 2;                                                         \
    c.last_rd = d->rd;                                                             \
    if (cycle >= lim) goto leave_next;                                             \
    pc = npc;                                                                      \
    off = pc - fbase;                                                              \
    if (off >= fsize) goto fetch;                                                  \
    d = &dec[off >> 1];                                                            \
    if (d->op == OP_INVALID) goto fetch;                                           \
    if (pc - fl > fsp - d->len) goto ifetch;                                       \
    DISPATCH();                                                                    \
  }

  if (cycle >= lim) return;
  if (c.freg && !itr) {  // entry fast path: the window and the decode cache are known
    fbase = c.fbase, fsize = c.fsize, dec = c.freg->dec.data();
    off = pc - fbase;
    if (off < fsize) {
      d = &dec[off >> 1];
      if (d->op != OP_INVALID) {
        if (pc - fl > fsp - d->len) goto ifetch;
        DISPATCH();
      }
    }
  }
fetch:
  if (tbl == kAhead) goto leave;  // a new window or an undecoded instruction: in order
  SYNC();
  if (pc - c.fbase >= c.fsize) {  // another memory: nothing of the buffer counts there
    if (!enter_code(c)) return;
    fic = c.fcache;
    fl = kNoFetchLine, fsp = kIcacheLine, fext = false;
  }
  fbase = c.fbase, fsize = itr ? 0 : c.fsize, dec = c.freg->dec.data();
  off = pc - fbase;
  {
    Decoded* dd = &c.freg->dec[off >> 1];
    if (dd->op == OP_INVALID && !decode_at(c, dd, off)) return;
    d = dd;
  }
  if (pc - fl > fsp - d->len) goto ifetch;
fetched:
  if (itr) itrace(c, *d);
  DISPATCH();

boundary:
  // The safe limit: go on ahead (private instructions only) from a checkpoint, unless a
  // device access asked to leave or there is no room.
  if (tbl == kAhead || c.yield || cycle >= ahead_limit) goto leave;
  off = pc - fbase;
  if (off >= fsize) goto leave;
  d = &dec[off >> 1];
  if (kAhead[d->op] == &&ahead_stop) goto leave;  // shared, or not decoded (OP_INVALID)
  SYNC();
  if (fic) c.wlo = fl, c.wsize = fsp, c.wext = fext, c.wep = fic->epoch();
  c.save_checkpoint();
  tbl = kAhead;
  lim = ahead_limit;
  if (pc - fl > fsp - d->len) goto ifetch;
  DISPATCH();

ahead_stop:
  // A shared instruction while ahead: leave before it (the load-use stall DISPATCH counted
  // is counted again when it runs; lm keeps what makes it count).
  if (cyc == 2) c.stall[kStallLoadUse]--;
  lm = cyc == 2 ? d->reads : 0;
  goto leave;

  // The instruction is not in the fetch buffer: fetch it (instruction cache, fetch.cc). A
  // stall delays its start, which may pass the limit: then the others run first. The
  // stall also covers a load-use or jalr dependency on the previous instruction.
  // Running ahead, a fetch only looks at the cache: one that changes it (a refill) is met
  // in order.
ifetch : {
  // A hit inside one line changes nothing in the cache: the run of such lines grows by it,
  // or starts again from it.
  if (fic && (pc & (kIcacheLine - 1)) + d->len <= kIcacheLine && fic->hit(pc, cycle)) {
    const uint32_t line = pc & ~(kIcacheLine - 1);
    if (fext && line == fl + fsp) {
      fsp += kIcacheLine;
    } else if (fext && line + kIcacheLine == fl) {
      fl = line, fsp += kIcacheLine;
    } else {
      fl = line, fsp = kIcacheLine, fext = true;
    }
    goto fetched;
  }
  SYNC();
  uint64_t s = 0;
  if (tbl == kAhead) {
    if (!fetch_ahead(c, pc, d->len, fl, fsp, &s)) goto leave;
  } else {
    s = fetch_stall(c, pc, d->len, fl, fsp);
    AFTER_CALL();
  }
  fl = c.fline, fsp = c.fspan;
  fext = fic && fic->hit(fl, cycle + s);  // not kept when the cache is off
  if (s) {
    cycle += s;
    lm = 0;
    c.last_rd = 0;
    if (cycle >= lim) goto leave;
  }
  goto fetched;
}

  // Leaving after an instruction: the fetch buffer holds the line of its last byte.
leave_next:
  if (fic) c.fline = (pc + d->len - 1) & ~(kIcacheLine - 1), c.fspan = kIcacheLine;
  pc = npc;
  goto boundary;

leave:
  if (unsure) {  // see wide_at
    c.restore_checkpoint();
    return;
  }
  if (fic) c.wlo = fl, c.wsize = fsp, c.wext = fext, c.wep = fic->epoch();
  SYNC();
  c.yield = false;
  if (c.perf_pending) perf_commit(c);
  return;

L_INVALID:  // decode_at() never leaves OP_INVALID behind; kept for the table
  SYNC();
  fault(c, StopReason::kIllegalInstruction, "instruction not implemented");
  return;

stack_overflow : {
  if (tbl == kAhead) {  // faults happen in order: undo the run-ahead, meet it again in order
    c.restore_checkpoint();
    return;
  }
  SYNC();
  char b[96];
  std::snprintf(b, sizeof b, "stack overflow: sp=0x%08x below the stack limit 0x%08x", x[2],
                c.stack_limit);
  fault(c, StopReason::kStackOverflow, b);
  return;
}

L_LUI:
  x[d->rd] = IMM;
  NEXT;
L_AUIPC:
  x[d->rd] = pc + IMM;
  NEXT;
L_JAL : {
  x[d->rd] = pc + d->len;
  npc = pc + IMM;
  c.jumps++;
  const uint32_t extra = tm_.jal - 1 + STRADDLE(npc);
  cyc += extra;
  c.stall[kStallBranch] += extra;
  NEXT;
}
L_JALR : {
  uint32_t t = (rs1v + IMM) & ~1u;
  x[d->rd] = pc + d->len;
  npc = t;
  c.jumps++;
  uint64_t extra = tm_.jalr - 1 + ((d->reads & LAST_WR()) ? tm_.jalr_dep : 0) + STRADDLE(t);
  cyc += extra;
  c.stall[kStallBranch] += extra;
  NEXT;
}
L_BEQ:
  BR(rs1v == rs2v)
L_BNE:
  BR(rs1v != rs2v)
L_BLT:
  BR(static_cast<int32_t>(rs1v) < static_cast<int32_t>(rs2v))
L_BGE:
  BR(static_cast<int32_t>(rs1v) >= static_cast<int32_t>(rs2v))
L_BLTU:
  BR(rs1v < rs2v)
L_BGEU:
  BR(rs1v >= rs2v)
L_BEQIMM:
  BR(rs1v == d->imm2)
L_BNEIMM:
  BR(rs1v != d->imm2)
L_LB:
  DO_LOAD(1, static_cast<uint32_t>(static_cast<int8_t>(v)), false)
L_LH:
  DO_LOAD(2, static_cast<uint32_t>(static_cast<int16_t>(v)), false)
L_LW:
  DO_LOAD(4, v, false)
L_LBU:
  DO_LOAD(1, v, false)
L_LHU:
  DO_LOAD(2, v, false)
L_P_ELW:
  c.elw++;
  DO_LOAD(4, v, true)
L_SB:
  DO_STORE(1)
L_SH:
  DO_STORE(2)
L_SW:
  DO_STORE(4)
L_ADDI:
  x[d->rd] = rs1v + IMM;
  NEXT;
L_SLTI:
  x[d->rd] = static_cast<int32_t>(rs1v) < d->imm;
  NEXT;
L_SLTIU:
  x[d->rd] = rs1v < IMM;
  NEXT;
L_XORI:
  x[d->rd] = rs1v ^ IMM;
  NEXT;
L_ORI:
  x[d->rd] = rs1v | IMM;
  NEXT;
L_ANDI:
  x[d->rd] = rs1v & IMM;
  NEXT;
L_SLLI:
  x[d->rd] = rs1v << (IMM & 31);
  NEXT;
L_SRLI:
  x[d->rd] = rs1v >> (IMM & 31);
  NEXT;
L_SRAI:
  x[d->rd] = static_cast<uint32_t>(static_cast<int32_t>(rs1v) >> (IMM & 31));
  NEXT;
L_ADD:
  x[d->rd] = rs1v + rs2v;
  NEXT;
L_SUB:
  x[d->rd] = rs1v - rs2v;
  NEXT;
L_SLL:
  x[d->rd] = rs1v << (rs2v & 31);
  NEXT;
L_SLT:
  x[d->rd] = static_cast<int32_t>(rs1v) < static_cast<int32_t>(rs2v);
  NEXT;
L_SLTU:
  x[d->rd] = rs1v < rs2v;
  NEXT;
L_XOR:
  x[d->rd] = rs1v ^ rs2v;
  NEXT;
L_SRL:
  x[d->rd] = rs1v >> (rs2v & 31);
  NEXT;
L_SRA:
  x[d->rd] = static_cast<uint32_t>(static_cast<int32_t>(rs1v) >> (rs2v & 31));
  NEXT;
L_OR:
  x[d->rd] = rs1v | rs2v;
  NEXT;
L_AND:
  x[d->rd] = rs1v & rs2v;
  NEXT;
L_FENCE:
  NEXT;
L_ECALL:
  SYNC();
  if (!ecall(c)) return;
  AFTER_CALL();
  NEXT;
L_EBREAK:
  SYNC();
  fault(c, StopReason::kBadSyscall, "ebreak");
  return;
L_MRET:
  npc = c.mepc;
  cyc += tm_.jal - 1;
  c.stall[kStallBranch] += tm_.jal - 1;
  NEXT;
L_WFI:
  SYNC();
  if (c.fc)
    fc_wfi(c, cyc);
  else
    sleep(c, Wait::kEvent, kStallEventWait, 0, cyc);
  AFTER_CALL();
  NEXT;
L_CSRRW:
L_CSRRS:
L_CSRRC:
L_CSRRWI:
L_CSRRSI:
L_CSRRCI : {
  bool imm_form = d->op >= OP_CSRRWI;
  uint32_t src = imm_form ? IMM : rs1v;
  uint32_t kind = (d->op - (imm_form ? OP_CSRRWI : OP_CSRRW));
  bool write = kind == 0 || (imm_form ? IMM != 0 : d->rs1 != 0);
  uint32_t old = 0;
  SYNC();
  if (!csr_access(c, d->imm2, kind, src, write, &old)) return;
  AFTER_CALL();
  x[d->rd] = old;
  cyc += tm_.csr - 1;
  c.stall[kStallCsr] += tm_.csr - 1;
  NEXT;
}
L_MUL:
  x[d->rd] = rs1v * rs2v;
  NEXT;
L_MULH:
  x[d->rd] = static_cast<uint32_t>(
      (static_cast<int64_t>(static_cast<int32_t>(rs1v)) * static_cast<int32_t>(rs2v)) >> 32);
  cyc += tm_.mulh - 1, c.stall[kStallMulDiv] += tm_.mulh - 1;
  NEXT;
L_MULHSU:
  x[d->rd] = static_cast<uint32_t>(
      (static_cast<int64_t>(static_cast<int32_t>(rs1v)) * static_cast<int64_t>(rs2v)) >> 32);
  cyc += tm_.mulh - 1, c.stall[kStallMulDiv] += tm_.mulh - 1;
  NEXT;
L_MULHU:
  x[d->rd] = static_cast<uint32_t>((static_cast<uint64_t>(rs1v) * rs2v) >> 32);
  cyc += tm_.mulh - 1, c.stall[kStallMulDiv] += tm_.mulh - 1;
  NEXT;
L_DIV:
L_REM:
L_DIVU:
L_REMU : {
  bool sgn = d->op == OP_DIV || d->op == OP_REM;
  int32_t a = static_cast<int32_t>(rs1v), b = static_cast<int32_t>(rs2v);
  uint32_t r;
  if (sgn) {
    if (b == 0)
      r = d->op == OP_DIV ? 0xffffffffu : rs1v;
    else if (a == INT32_MIN && b == -1)
      r = d->op == OP_DIV ? rs1v : 0;
    else
      r = static_cast<uint32_t>(d->op == OP_DIV ? a / b : a % b);
  } else {
    if (rs2v == 0)
      r = d->op == OP_DIVU ? 0xffffffffu : rs1v;
    else
      r = d->op == OP_DIVU ? rs1v / rs2v : rs1v % rs2v;
  }
  uint32_t mag = sgn ? (b < 0 ? 0u - rs2v : rs2v) : rs2v;
  uint64_t extra = tm_.div_base + clz32(mag) - 1;
  cyc += extra, c.stall[kStallMulDiv] += extra;
  x[d->rd] = r;
  NEXT;
}
// Xpulp scalar
L_P_ABS:
  x[d->rd] = static_cast<int32_t>(rs1v) < 0 ? 0u - rs1v : rs1v;
  NEXT;
L_P_SLET:
  x[d->rd] = static_cast<int32_t>(rs1v) <= static_cast<int32_t>(rs2v);
  NEXT;
L_P_SLETU:
  x[d->rd] = rs1v <= rs2v;
  NEXT;
L_P_MIN:
  x[d->rd] = static_cast<int32_t>(rs1v) < static_cast<int32_t>(rs2v) ? rs1v : rs2v;
  NEXT;
L_P_MINU:
  x[d->rd] = rs1v < rs2v ? rs1v : rs2v;
  NEXT;
L_P_MAX:
  x[d->rd] = static_cast<int32_t>(rs1v) > static_cast<int32_t>(rs2v) ? rs1v : rs2v;
  NEXT;
L_P_MAXU:
  x[d->rd] = rs1v > rs2v ? rs1v : rs2v;
  NEXT;
L_P_FF1:
  x[d->rd] = rs1v ? static_cast<uint32_t>(__builtin_ctz(rs1v)) : 32;
  NEXT;
L_P_FL1:
  x[d->rd] = rs1v ? 31 - static_cast<uint32_t>(__builtin_clz(rs1v)) : 32;
  NEXT;
L_P_CLB:
  x[d->rd] = rs1v ? static_cast<uint32_t>(__builtin_clrsb(static_cast<int32_t>(rs1v))) : 0;
  NEXT;
L_P_CNT:
  x[d->rd] = static_cast<uint32_t>(__builtin_popcount(rs1v));
  NEXT;
L_P_EXTHS:
  x[d->rd] = static_cast<uint32_t>(static_cast<int16_t>(rs1v));
  NEXT;
L_P_EXTHZ:
  x[d->rd] = rs1v & 0xffff;
  NEXT;
L_P_EXTBS:
  x[d->rd] = static_cast<uint32_t>(static_cast<int8_t>(rs1v));
  NEXT;
L_P_EXTBZ:
  x[d->rd] = rs1v & 0xff;
  NEXT;
L_P_CLIP:
L_P_CLIPU : {
  int32_t hi = IMM ? static_cast<int32_t>((1u << (IMM - 1)) - 1) : 0;
  int32_t lo = d->op == OP_P_CLIP ? (IMM ? -hi - 1 : 0) : 0;
  x[d->rd] = static_cast<uint32_t>(clip(static_cast<int32_t>(rs1v), lo, hi));
  NEXT;
}
L_P_CLIPR : {
  int32_t hi = static_cast<int32_t>(rs2v);
  x[d->rd] = static_cast<uint32_t>(clip(static_cast<int32_t>(rs1v), -hi - 1, hi));
  NEXT;
}
L_P_CLIPUR:
  x[d->rd] = static_cast<uint32_t>(clip(static_cast<int32_t>(rs1v), 0, static_cast<int32_t>(rs2v)));
  NEXT;
L_P_EXTRACT:
  x[d->rd] = bits_extract(rs1v, IMM, d->imm2, true);
  NEXT;
L_P_EXTRACTU:
  x[d->rd] = bits_extract(rs1v, IMM, d->imm2, false);
  NEXT;
L_P_INSERT:
  x[d->rd] = bits_insert(x[d->rd], rs1v, IMM, d->imm2);
  NEXT;
L_P_BCLR:
  x[d->rd] = rs1v & ~bits_mask(IMM, d->imm2);
  NEXT;
L_P_BSET:
  x[d->rd] = rs1v | bits_mask(IMM, d->imm2);
  NEXT;
L_P_EXTRACTR:
  x[d->rd] = bits_extract(rs1v, (rs2v >> 5) & 31u, rs2v & 31u, true);
  NEXT;
L_P_EXTRACTUR:
  x[d->rd] = bits_extract(rs1v, (rs2v >> 5) & 31u, rs2v & 31u, false);
  NEXT;
L_P_INSERTR:
  x[d->rd] = bits_insert(x[d->rd], rs1v, (rs2v >> 5) & 31u, rs2v & 31u);
  NEXT;
L_P_BCLRR:
  x[d->rd] = rs1v & ~bits_mask((rs2v >> 5) & 31u, rs2v & 31u);
  NEXT;
L_P_BSETR:
  x[d->rd] = rs1v | bits_mask((rs2v >> 5) & 31u, rs2v & 31u);
  NEXT;
L_P_MAC:
  x[d->rd] += rs1v * rs2v;
  NEXT;
L_P_MSU:
  x[d->rd] -= rs1v * rs2v;
  NEXT;
// Hardware loops
L_LP_STARTI:
  c.lp_start[d->rs3] = pc + IMM;
  NEXT;
L_LP_ENDI:
  c.lp_end[d->rs3] = pc + IMM;
  NEXT;
L_LP_COUNT:
  c.lp_count[d->rs3] = rs1v;
  c.hwl = c.lp_count[0] | c.lp_count[1];
  NEXT;
L_LP_COUNTI:
  c.lp_count[d->rs3] = IMM;
  c.hwl = c.lp_count[0] | c.lp_count[1];
  NEXT;
L_LP_SETUP:
  c.lp_start[d->rs3] = pc + 4, c.lp_end[d->rs3] = pc + IMM, c.lp_count[d->rs3] = rs1v;
  c.hwl = c.lp_count[0] | c.lp_count[1];
  NEXT;
L_LP_SETUPI:
  c.lp_start[d->rs3] = pc + 4, c.lp_end[d->rs3] = pc + d->imm2, c.lp_count[d->rs3] = IMM;
  c.hwl = c.lp_count[0] | c.lp_count[1];
  NEXT;
// SIMD
L_PV_ADD_H:
  SIMD_H(a + b)
L_PV_ADD_B:
  SIMD_B(a + b)
L_PV_SUB_H:
  SIMD_H(a - b)
L_PV_SUB_B:
  SIMD_B(a - b)
L_PV_AVG_H:
  SIMD_H((a + b) >> 1)
L_PV_AVG_B:
  SIMD_B((a + b) >> 1)
L_PV_AVGU_H:
  SIMD_H((ua + uB) >> 1)
L_PV_AVGU_B:
  SIMD_B((ua + uB) >> 1)
L_PV_MIN_H:
  SIMD_H(a < b ? a : b)
L_PV_MIN_B:
  SIMD_B(a < b ? a : b)
L_PV_MINU_H:
  SIMD_H(ua < uB ? ua : uB)
L_PV_MINU_B:
  SIMD_B(ua < uB ? ua : uB)
L_PV_MAX_H:
  SIMD_H(a > b ? a : b)
L_PV_MAX_B:
  SIMD_B(a > b ? a : b)
L_PV_MAXU_H:
  SIMD_H(ua > uB ? ua : uB)
L_PV_MAXU_B:
  SIMD_B(ua > uB ? ua : uB)
L_PV_SRL_H:
  SIMD_H(ua >> (uB & 15))
L_PV_SRL_B:
  SIMD_B(ua >> (uB & 7))
L_PV_SRA_H:
  SIMD_H(a >> (uB & 15))
L_PV_SRA_B:
  SIMD_B(a >> (uB & 7))
L_PV_SLL_H:
  SIMD_H(ua << (uB & 15))
L_PV_SLL_B:
  SIMD_B(ua << (uB & 7))
L_PV_OR_H:
L_PV_OR_B:
  x[d->rd] = rs1v | simd_b(d, x, d->op == OP_PV_OR_H);
  NEXT;
L_PV_XOR_H:
L_PV_XOR_B:
  x[d->rd] = rs1v ^ simd_b(d, x, d->op == OP_PV_XOR_H);
  NEXT;
L_PV_AND_H:
L_PV_AND_B:
  x[d->rd] = rs1v & simd_b(d, x, d->op == OP_PV_AND_H);
  NEXT;
L_PV_ABS_H:
  SIMD_H(a < 0 ? -a : a)
L_PV_ABS_B:
  SIMD_B(a < 0 ? -a : a)
L_PV_EXTRACT_H:
  x[d->rd] = static_cast<uint32_t>(sh(rs1v, IMM & 1));
  NEXT;
L_PV_EXTRACT_B:
  x[d->rd] = static_cast<uint32_t>(sb(rs1v, IMM & 3));
  NEXT;
L_PV_EXTRACTU_H:
  x[d->rd] = uh(rs1v, IMM & 1);
  NEXT;
L_PV_EXTRACTU_B:
  x[d->rd] = ub(rs1v, IMM & 3);
  NEXT;
L_PV_INSERT_H : {
  uint32_t s = 16 * (IMM & 1);
  x[d->rd] = (x[d->rd] & ~(0xffffu << s)) | ((rs1v & 0xffff) << s);
  NEXT;
}
L_PV_INSERT_B : {
  uint32_t s = 8 * (IMM & 3);
  x[d->rd] = (x[d->rd] & ~(0xffu << s)) | ((rs1v & 0xff) << s);
  NEXT;
}
L_PV_DOTUP_H:
  DOT_H(false, ua * uB)
L_PV_DOTUP_B:
  DOT_B(false, ua * uB)
L_PV_DOTUSP_H:
  DOT_H(false, static_cast<int32_t>(ua) * b)
L_PV_DOTUSP_B:
  DOT_B(false, static_cast<int32_t>(ua) * b)
L_PV_DOTSP_H:
  DOT_H(false, a * b)
L_PV_DOTSP_B:
  DOT_B(false, a * b)
L_PV_SDOTUP_H:
  DOT_H(true, ua * uB)
L_PV_SDOTUP_B:
  DOT_B(true, ua * uB)
L_PV_SDOTUSP_H:
  DOT_H(true, static_cast<int32_t>(ua) * b)
L_PV_SDOTUSP_B:
  DOT_B(true, static_cast<int32_t>(ua) * b)
L_PV_SDOTSP_H:
  DOT_H(true, a * b)
L_PV_SDOTSP_B:
  DOT_B(true, a * b)
L_PV_SHUFFLE_H : {
  uint32_t B = simd_b(d, x, true);
  x[d->rd] = uh(rs1v, (B >> 0) & 1) | (uh(rs1v, (B >> 16) & 1) << 16);
  NEXT;
}
L_PV_SHUFFLE_B : {
  uint32_t B = simd_b(d, x, false), R = 0;
  for (int i = 0; i < 4; ++i) R |= ub(rs1v, (B >> (8 * i)) & 3) << (8 * i);
  x[d->rd] = R;
  NEXT;
}
L_PV_SHUFFLE2_H : {
  uint32_t B = simd_b(d, x, true), old = x[d->rd], R = 0;
  for (int i = 0; i < 2; ++i) {
    uint32_t sel = B >> (16 * i);
    R |= uh((sel & 2) ? rs1v : old, sel & 1) << (16 * i);
  }
  x[d->rd] = R;
  NEXT;
}
L_PV_SHUFFLE2_B : {
  uint32_t B = simd_b(d, x, false), old = x[d->rd], R = 0;
  for (int i = 0; i < 4; ++i) {
    uint32_t sel = B >> (8 * i);
    R |= ub((sel & 4) ? rs1v : old, sel & 3) << (8 * i);
  }
  x[d->rd] = R;
  NEXT;
}
L_PV_PACK_H:
  x[d->rd] = (rs1v << 16) | (rs2v & 0xffff);
  NEXT;
L_PV_CMPEQ_H:
  SIMD_H(CMP(a == b))
L_PV_CMPEQ_B:
  SIMD_B(CMP(a == b))
L_PV_CMPNE_H:
  SIMD_H(CMP(a != b))
L_PV_CMPNE_B:
  SIMD_B(CMP(a != b))
L_PV_CMPGT_H:
  SIMD_H(CMP(a > b))
L_PV_CMPGT_B:
  SIMD_B(CMP(a > b))
L_PV_CMPGE_H:
  SIMD_H(CMP(a >= b))
L_PV_CMPGE_B:
  SIMD_B(CMP(a >= b))
L_PV_CMPLT_H:
  SIMD_H(CMP(a < b))
L_PV_CMPLT_B:
  SIMD_B(CMP(a < b))
L_PV_CMPLE_H:
  SIMD_H(CMP(a <= b))
L_PV_CMPLE_B:
  SIMD_B(CMP(a <= b))
L_PV_CMPGTU_H:
  SIMD_H(CMP(ua > uB))
L_PV_CMPGTU_B:
  SIMD_B(CMP(ua > uB))
L_PV_CMPGEU_H:
  SIMD_H(CMP(ua >= uB))
L_PV_CMPGEU_B:
  SIMD_B(CMP(ua >= uB))
L_PV_CMPLTU_H:
  SIMD_H(CMP(ua < uB))
L_PV_CMPLTU_B:
  SIMD_B(CMP(ua < uB))
L_PV_CMPLEU_H:
  SIMD_H(CMP(ua <= uB))
L_PV_CMPLEU_B:
  SIMD_B(CMP(ua <= uB))
#undef rs1v
#undef rs2v
#undef IMM
}

}  // namespace gap8emu
