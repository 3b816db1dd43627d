// The instruction interpreter and the RI5CY pipeline timing (one cycle per instruction plus
// the stalls of the timing table). run_core() is the hot loop of the emulator.
#include <cstring>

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

inline uint32_t simd_b(const Decoded* d, const uint32_t* x, bool h) {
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

}  // namespace

void Machine::run_core(Core& c, uint64_t limit) {
  uint32_t* const x = c.x;
  while (c.cycle < limit) {
    const uint32_t pc = c.pc;
    uint32_t off = pc - c.fbase;
    if (off >= c.fsize) {
      if (!enter_code(c)) return;
      off = pc - c.fbase;
    }
    Decoded* d = &c.freg->dec[off >> 1];
    if (d->op == OP_INVALID && !decode_at(c, d, off)) return;
    uint64_t cyc = 1;
    if (d->reads & c.load_mask) {
      cyc = 2;
      c.stall[kStallLoadUse]++;
    }
    uint32_t load_mask = 0;
    uint32_t npc = pc + d->len;
    if (itrace_) itrace(c, *d);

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
#define DO_LOAD(SIZE, EXT, ELW)               \
  {                                           \
    EA_LOAD();                                \
    uint32_t v = 0;                           \
    Acc r = load(c, ea, SIZE, &v, &cyc, ELW); \
    if (r == Acc::kFault) return;             \
    if (d->mode & 1) x[d->rs1] = base + inc;  \
    if (r == Acc::kOk) {                      \
      x[d->rd] = EXT;                         \
      load_mask = bit(d->rd);                 \
    } else {                                  \
      c.wait_rd = d->rd;                      \
    }                                         \
    break;                                    \
  }
#define DO_STORE(SIZE)                                              \
  {                                                                 \
    EA_STORE();                                                     \
    if (store(c, ea, SIZE, x[d->rs2], &cyc) == Acc::kFault) return; \
    if (d->mode & 1) x[d->rs1] = base + inc;                        \
    break;                                                          \
  }
#define TAKEN()                                                                       \
  {                                                                                   \
    npc = pc + static_cast<uint32_t>(d->imm);                                         \
    c.taken++;                                                                        \
    uint32_t extra = ((npc & 3) ? tm_.branch_taken_unaligned : tm_.branch_taken) - 1; \
    cyc += extra;                                                                     \
    c.stall[kStallBranch] += extra;                                                   \
  }
#define BR(COND)     \
  c.branches++;      \
  if (COND) TAKEN(); \
  break;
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
    break;                                                     \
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
    break;                                                  \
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
    break;                                          \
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
    break;                                           \
  }
#define CMP(E) ((E) ? 0xffffffffu : 0u)

    const uint32_t rs1v = x[d->rs1], rs2v = x[d->rs2];
    const uint32_t imm = static_cast<uint32_t>(d->imm);
    switch (d->op) {
      case OP_LUI:
        x[d->rd] = imm;
        break;
      case OP_AUIPC:
        x[d->rd] = pc + imm;
        break;
      case OP_JAL:
        x[d->rd] = pc + d->len;
        npc = pc + imm;
        c.jumps++;
        cyc += tm_.jal - 1;
        c.stall[kStallBranch] += tm_.jal - 1;
        break;
      case OP_JALR: {
        uint32_t t = (rs1v + imm) & ~1u;
        x[d->rd] = pc + d->len;
        npc = t;
        c.jumps++;
        uint64_t extra = tm_.jalr - 1 + ((d->reads & c.last_wr) ? tm_.jalr_dep : 0);
        cyc += extra;
        c.stall[kStallBranch] += extra;
        break;
      }
      case OP_BEQ:
        BR(rs1v == rs2v)
      case OP_BNE:
        BR(rs1v != rs2v)
      case OP_BLT:
        BR(static_cast<int32_t>(rs1v) < static_cast<int32_t>(rs2v))
      case OP_BGE:
        BR(static_cast<int32_t>(rs1v) >= static_cast<int32_t>(rs2v))
      case OP_BLTU:
        BR(rs1v < rs2v)
      case OP_BGEU:
        BR(rs1v >= rs2v)
      case OP_BEQIMM:
        BR(rs1v == d->imm2)
      case OP_BNEIMM:
        BR(rs1v != d->imm2)
      case OP_LB:
        DO_LOAD(1, static_cast<uint32_t>(static_cast<int8_t>(v)), false)
      case OP_LH:
        DO_LOAD(2, static_cast<uint32_t>(static_cast<int16_t>(v)), false)
      case OP_LW:
        DO_LOAD(4, v, false)
      case OP_LBU:
        DO_LOAD(1, v, false)
      case OP_LHU:
        DO_LOAD(2, v, false)
      case OP_P_ELW:
        c.elw++;
        DO_LOAD(4, v, true)
      case OP_SB:
        DO_STORE(1)
      case OP_SH:
        DO_STORE(2)
      case OP_SW:
        DO_STORE(4)
      case OP_ADDI:
        x[d->rd] = rs1v + imm;
        break;
      case OP_SLTI:
        x[d->rd] = static_cast<int32_t>(rs1v) < d->imm;
        break;
      case OP_SLTIU:
        x[d->rd] = rs1v < imm;
        break;
      case OP_XORI:
        x[d->rd] = rs1v ^ imm;
        break;
      case OP_ORI:
        x[d->rd] = rs1v | imm;
        break;
      case OP_ANDI:
        x[d->rd] = rs1v & imm;
        break;
      case OP_SLLI:
        x[d->rd] = rs1v << (imm & 31);
        break;
      case OP_SRLI:
        x[d->rd] = rs1v >> (imm & 31);
        break;
      case OP_SRAI:
        x[d->rd] = static_cast<uint32_t>(static_cast<int32_t>(rs1v) >> (imm & 31));
        break;
      case OP_ADD:
        x[d->rd] = rs1v + rs2v;
        break;
      case OP_SUB:
        x[d->rd] = rs1v - rs2v;
        break;
      case OP_SLL:
        x[d->rd] = rs1v << (rs2v & 31);
        break;
      case OP_SLT:
        x[d->rd] = static_cast<int32_t>(rs1v) < static_cast<int32_t>(rs2v);
        break;
      case OP_SLTU:
        x[d->rd] = rs1v < rs2v;
        break;
      case OP_XOR:
        x[d->rd] = rs1v ^ rs2v;
        break;
      case OP_SRL:
        x[d->rd] = rs1v >> (rs2v & 31);
        break;
      case OP_SRA:
        x[d->rd] = static_cast<uint32_t>(static_cast<int32_t>(rs1v) >> (rs2v & 31));
        break;
      case OP_OR:
        x[d->rd] = rs1v | rs2v;
        break;
      case OP_AND:
        x[d->rd] = rs1v & rs2v;
        break;
      case OP_FENCE:
        break;
      case OP_ECALL:
        if (!ecall(c)) return;
        break;
      case OP_EBREAK:
        fault(c, StopReason::kBadSyscall, "ebreak");
        return;
      case OP_MRET:
        npc = c.mepc;
        cyc += tm_.jal - 1;
        c.stall[kStallBranch] += tm_.jal - 1;
        break;
      case OP_WFI:
        if (!c.fc) sleep(c, Wait::kEvent, 0, kStallEventWait, 0, cyc);
        break;
      case OP_CSRRW:
      case OP_CSRRS:
      case OP_CSRRC:
      case OP_CSRRWI:
      case OP_CSRRSI:
      case OP_CSRRCI: {
        bool imm_form = d->op >= OP_CSRRWI;
        uint32_t src = imm_form ? imm : rs1v;
        uint32_t kind = (d->op - (imm_form ? OP_CSRRWI : OP_CSRRW));
        bool write = kind == 0 || (imm_form ? imm != 0 : d->rs1 != 0);
        uint32_t old = 0;
        if (!csr_access(c, d->imm2, kind, src, write, &old)) return;
        x[d->rd] = old;
        cyc += tm_.csr - 1;
        c.stall[kStallCsr] += tm_.csr - 1;
        break;
      }
      case OP_MUL:
        x[d->rd] = rs1v * rs2v;
        break;
      case OP_MULH:
        x[d->rd] = static_cast<uint32_t>(
            (static_cast<int64_t>(static_cast<int32_t>(rs1v)) * static_cast<int32_t>(rs2v)) >> 32);
        cyc += tm_.mulh - 1, c.stall[kStallMulDiv] += tm_.mulh - 1;
        break;
      case OP_MULHSU:
        x[d->rd] = static_cast<uint32_t>(
            (static_cast<int64_t>(static_cast<int32_t>(rs1v)) * static_cast<int64_t>(rs2v)) >> 32);
        cyc += tm_.mulh - 1, c.stall[kStallMulDiv] += tm_.mulh - 1;
        break;
      case OP_MULHU:
        x[d->rd] = static_cast<uint32_t>((static_cast<uint64_t>(rs1v) * rs2v) >> 32);
        cyc += tm_.mulh - 1, c.stall[kStallMulDiv] += tm_.mulh - 1;
        break;
      case OP_DIV:
      case OP_REM:
      case OP_DIVU:
      case OP_REMU: {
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
        break;
      }
      // Xpulp scalar
      case OP_P_ABS:
        x[d->rd] = static_cast<int32_t>(rs1v) < 0 ? 0u - rs1v : rs1v;
        break;
      case OP_P_SLET:
        x[d->rd] = static_cast<int32_t>(rs1v) <= static_cast<int32_t>(rs2v);
        break;
      case OP_P_SLETU:
        x[d->rd] = rs1v <= rs2v;
        break;
      case OP_P_MIN:
        x[d->rd] = static_cast<int32_t>(rs1v) < static_cast<int32_t>(rs2v) ? rs1v : rs2v;
        break;
      case OP_P_MINU:
        x[d->rd] = rs1v < rs2v ? rs1v : rs2v;
        break;
      case OP_P_MAX:
        x[d->rd] = static_cast<int32_t>(rs1v) > static_cast<int32_t>(rs2v) ? rs1v : rs2v;
        break;
      case OP_P_MAXU:
        x[d->rd] = rs1v > rs2v ? rs1v : rs2v;
        break;
      case OP_P_FF1:
        x[d->rd] = rs1v ? static_cast<uint32_t>(__builtin_ctz(rs1v)) : 32;
        break;
      case OP_P_FL1:
        x[d->rd] = rs1v ? 31 - static_cast<uint32_t>(__builtin_clz(rs1v)) : 32;
        break;
      case OP_P_CLB:
        x[d->rd] = rs1v ? static_cast<uint32_t>(__builtin_clrsb(static_cast<int32_t>(rs1v))) : 0;
        break;
      case OP_P_CNT:
        x[d->rd] = static_cast<uint32_t>(__builtin_popcount(rs1v));
        break;
      case OP_P_EXTHS:
        x[d->rd] = static_cast<uint32_t>(static_cast<int16_t>(rs1v));
        break;
      case OP_P_EXTHZ:
        x[d->rd] = rs1v & 0xffff;
        break;
      case OP_P_EXTBS:
        x[d->rd] = static_cast<uint32_t>(static_cast<int8_t>(rs1v));
        break;
      case OP_P_EXTBZ:
        x[d->rd] = rs1v & 0xff;
        break;
      case OP_P_CLIP:
      case OP_P_CLIPU: {
        int32_t hi = imm ? static_cast<int32_t>((1u << (imm - 1)) - 1) : 0;
        int32_t lo = d->op == OP_P_CLIP ? (imm ? -hi - 1 : 0) : 0;
        x[d->rd] = static_cast<uint32_t>(clip(static_cast<int32_t>(rs1v), lo, hi));
        break;
      }
      case OP_P_CLIPR: {
        int32_t hi = static_cast<int32_t>(rs2v);
        x[d->rd] = static_cast<uint32_t>(clip(static_cast<int32_t>(rs1v), -hi - 1, hi));
        break;
      }
      case OP_P_CLIPUR:
        x[d->rd] =
            static_cast<uint32_t>(clip(static_cast<int32_t>(rs1v), 0, static_cast<int32_t>(rs2v)));
        break;
      case OP_P_MAC:
        x[d->rd] += rs1v * rs2v;
        break;
      case OP_P_MSU:
        x[d->rd] -= rs1v * rs2v;
        break;
      // Hardware loops
      case OP_LP_STARTI:
        c.lp_start[d->rs3] = pc + imm;
        break;
      case OP_LP_ENDI:
        c.lp_end[d->rs3] = pc + imm;
        break;
      case OP_LP_COUNT:
        c.lp_count[d->rs3] = rs1v;
        c.hwl = c.lp_count[0] | c.lp_count[1];
        break;
      case OP_LP_COUNTI:
        c.lp_count[d->rs3] = imm;
        c.hwl = c.lp_count[0] | c.lp_count[1];
        break;
      case OP_LP_SETUP:
        c.lp_start[d->rs3] = pc + 4, c.lp_end[d->rs3] = pc + imm, c.lp_count[d->rs3] = rs1v;
        c.hwl = c.lp_count[0] | c.lp_count[1];
        break;
      case OP_LP_SETUPI:
        c.lp_start[d->rs3] = pc + 4, c.lp_end[d->rs3] = pc + d->imm2, c.lp_count[d->rs3] = imm;
        c.hwl = c.lp_count[0] | c.lp_count[1];
        break;
      // SIMD
      case OP_PV_ADD_H:
        SIMD_H(a + b)
      case OP_PV_ADD_B:
        SIMD_B(a + b)
      case OP_PV_SUB_H:
        SIMD_H(a - b)
      case OP_PV_SUB_B:
        SIMD_B(a - b)
      case OP_PV_AVG_H:
        SIMD_H((a + b) >> 1)
      case OP_PV_AVG_B:
        SIMD_B((a + b) >> 1)
      case OP_PV_AVGU_H:
        SIMD_H((ua + uB) >> 1)
      case OP_PV_AVGU_B:
        SIMD_B((ua + uB) >> 1)
      case OP_PV_MIN_H:
        SIMD_H(a < b ? a : b)
      case OP_PV_MIN_B:
        SIMD_B(a < b ? a : b)
      case OP_PV_MINU_H:
        SIMD_H(ua < uB ? ua : uB)
      case OP_PV_MINU_B:
        SIMD_B(ua < uB ? ua : uB)
      case OP_PV_MAX_H:
        SIMD_H(a > b ? a : b)
      case OP_PV_MAX_B:
        SIMD_B(a > b ? a : b)
      case OP_PV_MAXU_H:
        SIMD_H(ua > uB ? ua : uB)
      case OP_PV_MAXU_B:
        SIMD_B(ua > uB ? ua : uB)
      case OP_PV_SRL_H:
        SIMD_H(ua >> (uB & 15))
      case OP_PV_SRL_B:
        SIMD_B(ua >> (uB & 7))
      case OP_PV_SRA_H:
        SIMD_H(a >> (uB & 15))
      case OP_PV_SRA_B:
        SIMD_B(a >> (uB & 7))
      case OP_PV_SLL_H:
        SIMD_H(ua << (uB & 15))
      case OP_PV_SLL_B:
        SIMD_B(ua << (uB & 7))
      case OP_PV_OR_H:
      case OP_PV_OR_B:
        x[d->rd] = rs1v | simd_b(d, x, d->op == OP_PV_OR_H);
        break;
      case OP_PV_XOR_H:
      case OP_PV_XOR_B:
        x[d->rd] = rs1v ^ simd_b(d, x, d->op == OP_PV_XOR_H);
        break;
      case OP_PV_AND_H:
      case OP_PV_AND_B:
        x[d->rd] = rs1v & simd_b(d, x, d->op == OP_PV_AND_H);
        break;
      case OP_PV_ABS_H:
        SIMD_H(a < 0 ? -a : a)
      case OP_PV_ABS_B:
        SIMD_B(a < 0 ? -a : a)
      case OP_PV_EXTRACT_H:
        x[d->rd] = static_cast<uint32_t>(sh(rs1v, imm & 1));
        break;
      case OP_PV_EXTRACT_B:
        x[d->rd] = static_cast<uint32_t>(sb(rs1v, imm & 3));
        break;
      case OP_PV_EXTRACTU_H:
        x[d->rd] = uh(rs1v, imm & 1);
        break;
      case OP_PV_EXTRACTU_B:
        x[d->rd] = ub(rs1v, imm & 3);
        break;
      case OP_PV_INSERT_H: {
        uint32_t s = 16 * (imm & 1);
        x[d->rd] = (x[d->rd] & ~(0xffffu << s)) | ((rs1v & 0xffff) << s);
        break;
      }
      case OP_PV_INSERT_B: {
        uint32_t s = 8 * (imm & 3);
        x[d->rd] = (x[d->rd] & ~(0xffu << s)) | ((rs1v & 0xff) << s);
        break;
      }
      case OP_PV_DOTUP_H:
        DOT_H(false, ua * uB)
      case OP_PV_DOTUP_B:
        DOT_B(false, ua * uB)
      case OP_PV_DOTUSP_H:
        DOT_H(false, static_cast<int32_t>(ua) * b)
      case OP_PV_DOTUSP_B:
        DOT_B(false, static_cast<int32_t>(ua) * b)
      case OP_PV_DOTSP_H:
        DOT_H(false, a * b)
      case OP_PV_DOTSP_B:
        DOT_B(false, a * b)
      case OP_PV_SDOTUP_H:
        DOT_H(true, ua * uB)
      case OP_PV_SDOTUP_B:
        DOT_B(true, ua * uB)
      case OP_PV_SDOTUSP_H:
        DOT_H(true, static_cast<int32_t>(ua) * b)
      case OP_PV_SDOTUSP_B:
        DOT_B(true, static_cast<int32_t>(ua) * b)
      case OP_PV_SDOTSP_H:
        DOT_H(true, a * b)
      case OP_PV_SDOTSP_B:
        DOT_B(true, a * b)
      case OP_PV_SHUFFLE_H: {
        uint32_t B = simd_b(d, x, true);
        x[d->rd] = uh(rs1v, (B >> 0) & 1) | (uh(rs1v, (B >> 16) & 1) << 16);
        break;
      }
      case OP_PV_SHUFFLE_B: {
        uint32_t B = simd_b(d, x, false), R = 0;
        for (int i = 0; i < 4; ++i) R |= ub(rs1v, (B >> (8 * i)) & 3) << (8 * i);
        x[d->rd] = R;
        break;
      }
      case OP_PV_SHUFFLE2_H: {
        uint32_t B = simd_b(d, x, true), old = x[d->rd], R = 0;
        for (int i = 0; i < 2; ++i) {
          uint32_t sel = B >> (16 * i);
          R |= uh((sel & 2) ? rs1v : old, sel & 1) << (16 * i);
        }
        x[d->rd] = R;
        break;
      }
      case OP_PV_SHUFFLE2_B: {
        uint32_t B = simd_b(d, x, false), old = x[d->rd], R = 0;
        for (int i = 0; i < 4; ++i) {
          uint32_t sel = B >> (8 * i);
          R |= ub((sel & 4) ? rs1v : old, sel & 3) << (8 * i);
        }
        x[d->rd] = R;
        break;
      }
      case OP_PV_PACK_H:
        x[d->rd] = (rs1v << 16) | (rs2v & 0xffff);
        break;
      case OP_PV_CMPEQ_H:
        SIMD_H(CMP(a == b))
      case OP_PV_CMPEQ_B:
        SIMD_B(CMP(a == b))
      case OP_PV_CMPNE_H:
        SIMD_H(CMP(a != b))
      case OP_PV_CMPNE_B:
        SIMD_B(CMP(a != b))
      case OP_PV_CMPGT_H:
        SIMD_H(CMP(a > b))
      case OP_PV_CMPGT_B:
        SIMD_B(CMP(a > b))
      case OP_PV_CMPGE_H:
        SIMD_H(CMP(a >= b))
      case OP_PV_CMPGE_B:
        SIMD_B(CMP(a >= b))
      case OP_PV_CMPLT_H:
        SIMD_H(CMP(a < b))
      case OP_PV_CMPLT_B:
        SIMD_B(CMP(a < b))
      case OP_PV_CMPLE_H:
        SIMD_H(CMP(a <= b))
      case OP_PV_CMPLE_B:
        SIMD_B(CMP(a <= b))
      case OP_PV_CMPGTU_H:
        SIMD_H(CMP(ua > uB))
      case OP_PV_CMPGTU_B:
        SIMD_B(CMP(ua > uB))
      case OP_PV_CMPGEU_H:
        SIMD_H(CMP(ua >= uB))
      case OP_PV_CMPGEU_B:
        SIMD_B(CMP(ua >= uB))
      case OP_PV_CMPLTU_H:
        SIMD_H(CMP(ua < uB))
      case OP_PV_CMPLTU_B:
        SIMD_B(CMP(ua < uB))
      case OP_PV_CMPLEU_H:
        SIMD_H(CMP(ua <= uB))
      case OP_PV_CMPLEU_B:
        SIMD_B(CMP(ua <= uB))
      default:
        fault(c, StopReason::kIllegalInstruction, "instruction not implemented");
        return;
    }
    x[0] = 0;
    // Zero-overhead hardware loops: after the last instruction of a body, branch back.
    if (c.hwl && npc == pc + d->len) {
      bool jumped = false;
      if (pc == c.lp_end[0] && c.lp_count[0]) {
        if (--c.lp_count[0]) npc = c.lp_start[0], jumped = true;
      }
      if (!jumped && pc == c.lp_end[1] && c.lp_count[1]) {
        if (--c.lp_count[1]) npc = c.lp_start[1];
      }
      c.hwl = c.lp_count[0] | c.lp_count[1];
    }
    if (d->writes_sp && x[2] < c.stack_limit) {
      char b[96];
      std::snprintf(b, sizeof b, "stack overflow: sp=0x%08x below the stack limit 0x%08x", x[2],
                    c.stack_limit);
      fault(c, StopReason::kStackOverflow, b);
      return;
    }
    c.pc = npc;
    c.cycle += cyc;
    c.instret++;
    c.compressed += d->len == 2;
    c.load_mask = load_mask;
    c.last_wr = bit(d->rd);
    if (c.yield) {
      c.yield = false;
      return;
    }
  }
}

}  // namespace gap8emu
