// The instruction set of the GAP8 cores (RV32IMC + Zicsr + the Xpulp v2 subset) as ONE table
// of encodings. The decoder, the disassembler, the tracer and the overlap test all read
// encodings(); nothing else lists instructions.
#ifndef GAP8EMU_ISA_H
#define GAP8EMU_ISA_H

#include <cstdint>
#include <string>
#include <vector>

namespace gap8emu {

// Semantic operations. A compressed encoding maps onto the operation of its 32-bit form.
// One op per line: clang-format would re-pack this list differently on every run.
// clang-format off
#define GAP8EMU_OPS(X) \
  X(INVALID)           \
  X(LUI)               \
  X(AUIPC)             \
  X(JAL)               \
  X(JALR)              \
  X(BEQ)               \
  X(BNE)               \
  X(BLT)               \
  X(BGE)               \
  X(BLTU)              \
  X(BGEU)              \
  X(BEQIMM)            \
  X(BNEIMM)            \
  X(LB)                \
  X(LH)                \
  X(LW)                \
  X(LBU)               \
  X(LHU)               \
  X(SB)                \
  X(SH)                \
  X(SW)                \
  X(ADDI)              \
  X(SLTI)              \
  X(SLTIU)             \
  X(XORI)              \
  X(ORI)               \
  X(ANDI)              \
  X(SLLI)              \
  X(SRLI)              \
  X(SRAI)              \
  X(ADD)               \
  X(SUB)               \
  X(SLL)               \
  X(SLT)               \
  X(SLTU)              \
  X(XOR)               \
  X(SRL)               \
  X(SRA)               \
  X(OR)                \
  X(AND)               \
  X(FENCE)             \
  X(ECALL)             \
  X(EBREAK)            \
  X(MRET)              \
  X(WFI)               \
  X(CSRRW)             \
  X(CSRRS)             \
  X(CSRRC)             \
  X(CSRRWI)            \
  X(CSRRSI)            \
  X(CSRRCI)            \
  X(MUL)               \
  X(MULH)              \
  X(MULHSU)            \
  X(MULHU)             \
  X(DIV)               \
  X(DIVU)              \
  X(REM)               \
  X(REMU)              \
  X(P_ABS)             \
  X(P_SLET)            \
  X(P_SLETU)           \
  X(P_MIN)             \
  X(P_MINU)            \
  X(P_MAX)             \
  X(P_MAXU)            \
  X(P_FF1)             \
  X(P_FL1)             \
  X(P_CLB)             \
  X(P_CNT)             \
  X(P_EXTHS)           \
  X(P_EXTHZ)           \
  X(P_EXTBS)           \
  X(P_EXTBZ)           \
  X(P_CLIP)            \
  X(P_CLIPU)           \
  X(P_CLIPR)           \
  X(P_CLIPUR)          \
  X(P_EXTRACT)         \
  X(P_EXTRACTU)        \
  X(P_INSERT)          \
  X(P_BCLR)            \
  X(P_BSET)            \
  X(P_EXTRACTR)        \
  X(P_EXTRACTUR)       \
  X(P_INSERTR)         \
  X(P_BCLRR)           \
  X(P_BSETR)           \
  X(P_MAC)             \
  X(P_MSU)             \
  X(P_ELW)             \
  X(LP_STARTI)         \
  X(LP_ENDI)           \
  X(LP_COUNT)          \
  X(LP_COUNTI)         \
  X(LP_SETUP)          \
  X(LP_SETUPI)         \
  X(PV_ADD_H)          \
  X(PV_ADD_B)          \
  X(PV_SUB_H)          \
  X(PV_SUB_B)          \
  X(PV_AVG_H)          \
  X(PV_AVG_B)          \
  X(PV_AVGU_H)         \
  X(PV_AVGU_B)         \
  X(PV_MIN_H)          \
  X(PV_MIN_B)          \
  X(PV_MINU_H)         \
  X(PV_MINU_B)         \
  X(PV_MAX_H)          \
  X(PV_MAX_B)          \
  X(PV_MAXU_H)         \
  X(PV_MAXU_B)         \
  X(PV_SRL_H)          \
  X(PV_SRL_B)          \
  X(PV_SRA_H)          \
  X(PV_SRA_B)          \
  X(PV_SLL_H)          \
  X(PV_SLL_B)          \
  X(PV_OR_H)           \
  X(PV_OR_B)           \
  X(PV_XOR_H)          \
  X(PV_XOR_B)          \
  X(PV_AND_H)          \
  X(PV_AND_B)          \
  X(PV_ABS_H)          \
  X(PV_ABS_B)          \
  X(PV_EXTRACT_H)      \
  X(PV_EXTRACT_B)      \
  X(PV_EXTRACTU_H)     \
  X(PV_EXTRACTU_B)     \
  X(PV_INSERT_H)       \
  X(PV_INSERT_B)       \
  X(PV_DOTUP_H)        \
  X(PV_DOTUP_B)        \
  X(PV_DOTUSP_H)       \
  X(PV_DOTUSP_B)       \
  X(PV_DOTSP_H)        \
  X(PV_DOTSP_B)        \
  X(PV_SDOTUP_H)       \
  X(PV_SDOTUP_B)       \
  X(PV_SDOTUSP_H)      \
  X(PV_SDOTUSP_B)      \
  X(PV_SDOTSP_H)       \
  X(PV_SDOTSP_B)       \
  X(PV_SHUFFLE_H)      \
  X(PV_SHUFFLE_B)      \
  X(PV_SHUFFLE2_H)     \
  X(PV_SHUFFLE2_B)     \
  X(PV_PACK_H)         \
  X(PV_CMPEQ_H)        \
  X(PV_CMPEQ_B)        \
  X(PV_CMPNE_H)        \
  X(PV_CMPNE_B)        \
  X(PV_CMPGT_H)        \
  X(PV_CMPGT_B)        \
  X(PV_CMPGE_H)        \
  X(PV_CMPGE_B)        \
  X(PV_CMPLT_H)        \
  X(PV_CMPLT_B)        \
  X(PV_CMPLE_H)        \
  X(PV_CMPLE_B)        \
  X(PV_CMPGTU_H)       \
  X(PV_CMPGTU_B)       \
  X(PV_CMPGEU_H)       \
  X(PV_CMPGEU_B)       \
  X(PV_CMPLTU_H)       \
  X(PV_CMPLTU_B)       \
  X(PV_CMPLEU_H)       \
  X(PV_CMPLEU_B)
// clang-format on

enum Op : uint16_t {
#define GAP8EMU_OP_ENUM(n) OP_##n,
  GAP8EMU_OPS(GAP8EMU_OP_ENUM)
#undef GAP8EMU_OP_ENUM
      OP_COUNT
};

// How fields are extracted (and printed). C* are the RVC formats.
enum class Fmt : uint8_t {
  R,           // rd, rs1, rs2
  R1,          // rd, rs1
  I,           // rd, rs1, imm
  ISH,         // rd, rs1, shamt
  CLIP,        // rd, rs1, N (rs2 field)
  BITS,        // rd, rs1, Is3, Is2 (bit-field width - 1 in [29:25], position in [24:20])
  LOAD,        // rd, imm(rs1)
  LOAD_PI,     // rd, imm(rs1!)
  LOAD_RR,     // rd, rs2(rs1)
  LOAD_RPI,    // rd, rs2(rs1!)
  STORE,       // rs2, imm(rs1)
  STORE_PI,    // rs2, imm(rs1!)
  STORE_RR,    // rs2, rs3(rs1)   rs3 in the rd field
  STORE_RPI,   // rs2, rs3(rs1!)
  BRANCH,      // rs1, rs2, target
  BRANCH_IMM,  // rs1, imm5, target
  U,           // rd, imm20
  J,           // rd, target
  JALR,        // rd, imm(rs1)
  CSR,         // rd, csr, rs1
  CSRI,        // rd, csr, uimm5
  NONE,
  SIMD,       // rd, rs1, rs2 (.vv and .sc)
  SIMD_SCI,   // rd, rs1, simm6
  SIMD_SCIU,  // rd, rs1, uimm6
  LP_I,       // L, target (starti/endi)
  LP_COUNT,   // L, rs1
  LP_COUNTI,  // L, n
  LP_SETUP,   // L, rs1, target
  LP_SETUPI,  // L, n, target
  // RVC
  C_ADDI4SPN,
  C_LW,
  C_SW,
  C_ADDI,
  C_JAL,
  C_LI,
  C_ADDI16SP,
  C_LUI,
  C_SRLI,
  C_SRAI,
  C_ANDI,
  C_ARITH,
  C_J,
  C_BEQZ,
  C_BNEZ,
  C_SLLI,
  C_LWSP,
  C_JR,
  C_MV,
  C_EBREAK,
  C_JALR,
  C_ADD,
  C_SWSP,
};

// Timing classes of the RI5CY pipeline (see the timing table in docs/emulator.md).
enum class Tc : uint8_t { ALU, LOAD, STORE, BRANCH, JAL, JALR, MUL, MULH, DIV, CSR, SYS };

enum EncFlags : uint8_t {
  F_NONE = 0,
  F_REFINES = 1,   // a special case of a wider encoding of the table; wins over it
  F_READS_RD = 2,  // accumulating forms read rd as well
};

struct Encoding {
  const char* name;
  uint32_t match;
  uint32_t mask;
  uint8_t len;  // 2 or 4 bytes
  Fmt fmt;
  Op op;
  Tc tc;
  uint8_t flags;
};

// The table, built once.
const std::vector<Encoding>& encodings();

// A pre-decoded instruction, as cached per address. Trivial, so that the per-address caches
// can come zeroed from calloc; all-zero (op = OP_INVALID) means "not decoded yet".
struct Decoded {
  uint16_t op;   // Op
  uint16_t enc;  // index into encodings()
  uint8_t rd, rs1, rs2, rs3;
  uint8_t len;
  uint8_t tc;
  uint8_t mode;       // SIMD operand: 0 vector, 1 scalar (.sc), 2 immediate (.sci);
                      // loads/stores: 0 imm, 1 imm post-inc, 2 reg, 3 reg post-inc
  uint8_t writes_sp;  // rd or post-increment base is x2 (stack guard check)
  uint32_t reads;     // mask of registers read (x0 excluded): load-use and jalr deps
  int32_t imm;
  uint32_t imm2;  // csr number, loop end offset, replicated .sci operand ...
  uint32_t raw;
  uint32_t pad;  // 32-byte entries: the hot loop indexes the cache with a shift
};

// Decodes the instruction whose first bytes are in `word` (low half only for RVC).
// Returns false (and d->op = OP_INVALID) when no encoding matches or a reserved form is used.
bool decode(uint32_t word, Decoded* d);
// "name operands" with targets resolved against pc.
std::string disasm(const Decoded& d, uint32_t pc);
// Disassembles a raw word, "illegal 0x...." when it does not decode.
std::string disasm_word(uint32_t word, uint32_t pc);
const char* op_name(Op op);

}  // namespace gap8emu

#endif  // GAP8EMU_ISA_H
