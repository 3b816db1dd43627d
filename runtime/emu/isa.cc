#include "isa.h"

#include <cstdio>
#include <utility>

#include "insn.h"

namespace gap8emu {
namespace {

constexpr uint32_t kOpc = 0x0000007f;
constexpr uint32_t kF3 = 0x0000707f;
constexpr uint32_t kF7F3 = 0xfe00707f;
constexpr uint32_t kF7F3Rs2 = 0xfff0707f;
constexpr uint32_t kAll = 0xffffffff;
constexpr uint32_t kC3 = 0xe003;  // RVC funct3 + quadrant

// The Xpulp v2 SIMD operations (opcode 0x57): funct5 in [31:27], bit 26, and which operand
// modes exist. Expanded into table rows below, one per (operation, mode).
enum SimdModes : uint8_t { M_VV = 1, M_SC = 2, M_SCI = 4, M_ALL = 7, M_H_ONLY = 8 };
struct SimdOp {
  const char* name;
  uint32_t funct5, bit26;
  uint8_t modes;
  Op op_h, op_b;
  bool uimm;  // .sci immediate is unsigned
  uint8_t flags;
};
const SimdOp kSimd[] = {
    {"add", 0x00, 0, M_ALL, OP_PV_ADD_H, OP_PV_ADD_B, false, F_NONE},
    {"sub", 0x01, 0, M_ALL, OP_PV_SUB_H, OP_PV_SUB_B, false, F_NONE},
    {"avg", 0x02, 0, M_ALL, OP_PV_AVG_H, OP_PV_AVG_B, false, F_NONE},
    {"avgu", 0x03, 0, M_ALL, OP_PV_AVGU_H, OP_PV_AVGU_B, true, F_NONE},
    {"min", 0x04, 0, M_ALL, OP_PV_MIN_H, OP_PV_MIN_B, false, F_NONE},
    {"minu", 0x05, 0, M_ALL, OP_PV_MINU_H, OP_PV_MINU_B, true, F_NONE},
    {"max", 0x06, 0, M_ALL, OP_PV_MAX_H, OP_PV_MAX_B, false, F_NONE},
    {"maxu", 0x07, 0, M_ALL, OP_PV_MAXU_H, OP_PV_MAXU_B, true, F_NONE},
    {"srl", 0x08, 0, M_ALL, OP_PV_SRL_H, OP_PV_SRL_B, true, F_NONE},
    {"sra", 0x09, 0, M_ALL, OP_PV_SRA_H, OP_PV_SRA_B, true, F_NONE},
    {"sll", 0x0a, 0, M_ALL, OP_PV_SLL_H, OP_PV_SLL_B, true, F_NONE},
    {"or", 0x0b, 0, M_ALL, OP_PV_OR_H, OP_PV_OR_B, false, F_NONE},
    {"xor", 0x0c, 0, M_ALL, OP_PV_XOR_H, OP_PV_XOR_B, false, F_NONE},
    {"and", 0x0d, 0, M_ALL, OP_PV_AND_H, OP_PV_AND_B, false, F_NONE},
    {"abs", 0x0e, 0, M_VV, OP_PV_ABS_H, OP_PV_ABS_B, false, F_NONE},
    {"extract", 0x0f, 0, M_SCI, OP_PV_EXTRACT_H, OP_PV_EXTRACT_B, true, F_NONE},
    {"extractu", 0x12, 0, M_SCI, OP_PV_EXTRACTU_H, OP_PV_EXTRACTU_B, true, F_NONE},
    {"insert", 0x16, 0, M_SCI, OP_PV_INSERT_H, OP_PV_INSERT_B, true, F_READS_RD},
    {"dotup", 0x10, 0, M_ALL, OP_PV_DOTUP_H, OP_PV_DOTUP_B, true, F_NONE},
    {"dotusp", 0x11, 0, M_ALL, OP_PV_DOTUSP_H, OP_PV_DOTUSP_B, false, F_NONE},
    {"dotsp", 0x13, 0, M_ALL, OP_PV_DOTSP_H, OP_PV_DOTSP_B, false, F_NONE},
    {"sdotup", 0x14, 0, M_ALL, OP_PV_SDOTUP_H, OP_PV_SDOTUP_B, true, F_READS_RD},
    {"sdotusp", 0x15, 0, M_ALL, OP_PV_SDOTUSP_H, OP_PV_SDOTUSP_B, false, F_READS_RD},
    {"sdotsp", 0x17, 0, M_ALL, OP_PV_SDOTSP_H, OP_PV_SDOTSP_B, false, F_READS_RD},
    {"shuffle", 0x18, 0, M_VV, OP_PV_SHUFFLE_H, OP_PV_SHUFFLE_B, false, F_NONE},
    {"shuffle2", 0x19, 0, M_VV, OP_PV_SHUFFLE2_H, OP_PV_SHUFFLE2_B, false, F_READS_RD},
    {"pack", 0x1a, 0, M_VV | M_H_ONLY, OP_PV_PACK_H, OP_PV_PACK_H, false, F_NONE},
    {"cmpeq", 0x00, 1, M_ALL, OP_PV_CMPEQ_H, OP_PV_CMPEQ_B, false, F_NONE},
    {"cmpne", 0x01, 1, M_ALL, OP_PV_CMPNE_H, OP_PV_CMPNE_B, false, F_NONE},
    {"cmpgt", 0x02, 1, M_ALL, OP_PV_CMPGT_H, OP_PV_CMPGT_B, false, F_NONE},
    {"cmpge", 0x03, 1, M_ALL, OP_PV_CMPGE_H, OP_PV_CMPGE_B, false, F_NONE},
    {"cmplt", 0x04, 1, M_ALL, OP_PV_CMPLT_H, OP_PV_CMPLT_B, false, F_NONE},
    {"cmple", 0x05, 1, M_ALL, OP_PV_CMPLE_H, OP_PV_CMPLE_B, false, F_NONE},
    {"cmpgtu", 0x06, 1, M_ALL, OP_PV_CMPGTU_H, OP_PV_CMPGTU_B, true, F_NONE},
    {"cmpgeu", 0x07, 1, M_ALL, OP_PV_CMPGEU_H, OP_PV_CMPGEU_B, true, F_NONE},
    {"cmpltu", 0x08, 1, M_ALL, OP_PV_CMPLTU_H, OP_PV_CMPLTU_B, true, F_NONE},
    {"cmpleu", 0x09, 1, M_ALL, OP_PV_CMPLEU_H, OP_PV_CMPLEU_B, true, F_NONE},
};

// Names of SIMD rows are built at start-up; they live here for the program's lifetime.
std::vector<std::string>& simd_names() {
  static std::vector<std::string> names;
  return names;
}

std::vector<Encoding> build_table() {
  using F = Fmt;
  std::vector<Encoding> t = {
      // RV32I
      {"lui", 0x37, kOpc, 4, F::U, OP_LUI, Tc::ALU, F_NONE},
      {"auipc", 0x17, kOpc, 4, F::U, OP_AUIPC, Tc::ALU, F_NONE},
      {"jal", 0x6f, kOpc, 4, F::J, OP_JAL, Tc::JAL, F_NONE},
      {"jalr", 0x67, kF3, 4, F::JALR, OP_JALR, Tc::JALR, F_NONE},
      {"beq", 0x0063, kF3, 4, F::BRANCH, OP_BEQ, Tc::BRANCH, F_NONE},
      {"bne", 0x1063, kF3, 4, F::BRANCH, OP_BNE, Tc::BRANCH, F_NONE},
      {"p.beqimm", 0x2063, kF3, 4, F::BRANCH_IMM, OP_BEQIMM, Tc::BRANCH, F_NONE},
      {"p.bneimm", 0x3063, kF3, 4, F::BRANCH_IMM, OP_BNEIMM, Tc::BRANCH, F_NONE},
      {"blt", 0x4063, kF3, 4, F::BRANCH, OP_BLT, Tc::BRANCH, F_NONE},
      {"bge", 0x5063, kF3, 4, F::BRANCH, OP_BGE, Tc::BRANCH, F_NONE},
      {"bltu", 0x6063, kF3, 4, F::BRANCH, OP_BLTU, Tc::BRANCH, F_NONE},
      {"bgeu", 0x7063, kF3, 4, F::BRANCH, OP_BGEU, Tc::BRANCH, F_NONE},
      {"lb", 0x0003, kF3, 4, F::LOAD, OP_LB, Tc::LOAD, F_NONE},
      {"lh", 0x1003, kF3, 4, F::LOAD, OP_LH, Tc::LOAD, F_NONE},
      {"lw", 0x2003, kF3, 4, F::LOAD, OP_LW, Tc::LOAD, F_NONE},
      {"lbu", 0x4003, kF3, 4, F::LOAD, OP_LBU, Tc::LOAD, F_NONE},
      {"lhu", 0x5003, kF3, 4, F::LOAD, OP_LHU, Tc::LOAD, F_NONE},
      {"sb", 0x0023, kF3, 4, F::STORE, OP_SB, Tc::STORE, F_NONE},
      {"sh", 0x1023, kF3, 4, F::STORE, OP_SH, Tc::STORE, F_NONE},
      {"sw", 0x2023, kF3, 4, F::STORE, OP_SW, Tc::STORE, F_NONE},
      {"addi", 0x0013, kF3, 4, F::I, OP_ADDI, Tc::ALU, F_NONE},
      {"slti", 0x2013, kF3, 4, F::I, OP_SLTI, Tc::ALU, F_NONE},
      {"sltiu", 0x3013, kF3, 4, F::I, OP_SLTIU, Tc::ALU, F_NONE},
      {"xori", 0x4013, kF3, 4, F::I, OP_XORI, Tc::ALU, F_NONE},
      {"ori", 0x6013, kF3, 4, F::I, OP_ORI, Tc::ALU, F_NONE},
      {"andi", 0x7013, kF3, 4, F::I, OP_ANDI, Tc::ALU, F_NONE},
      {"slli", 0x1013, kF7F3, 4, F::ISH, OP_SLLI, Tc::ALU, F_NONE},
      {"srli", 0x5013, kF7F3, 4, F::ISH, OP_SRLI, Tc::ALU, F_NONE},
      {"srai", 0x40005013, kF7F3, 4, F::ISH, OP_SRAI, Tc::ALU, F_NONE},
      {"add", 0x0033, kF7F3, 4, F::R, OP_ADD, Tc::ALU, F_NONE},
      {"sub", 0x40000033, kF7F3, 4, F::R, OP_SUB, Tc::ALU, F_NONE},
      {"sll", 0x1033, kF7F3, 4, F::R, OP_SLL, Tc::ALU, F_NONE},
      {"slt", 0x2033, kF7F3, 4, F::R, OP_SLT, Tc::ALU, F_NONE},
      {"sltu", 0x3033, kF7F3, 4, F::R, OP_SLTU, Tc::ALU, F_NONE},
      {"xor", 0x4033, kF7F3, 4, F::R, OP_XOR, Tc::ALU, F_NONE},
      {"srl", 0x5033, kF7F3, 4, F::R, OP_SRL, Tc::ALU, F_NONE},
      {"sra", 0x40005033, kF7F3, 4, F::R, OP_SRA, Tc::ALU, F_NONE},
      {"or", 0x6033, kF7F3, 4, F::R, OP_OR, Tc::ALU, F_NONE},
      {"and", 0x7033, kF7F3, 4, F::R, OP_AND, Tc::ALU, F_NONE},
      {"fence", 0x000f, kF3, 4, F::NONE, OP_FENCE, Tc::ALU, F_NONE},
      {"fence.i", 0x100f, kF3, 4, F::NONE, OP_FENCE, Tc::ALU, F_NONE},
      {"ecall", 0x00000073, kAll, 4, F::NONE, OP_ECALL, Tc::SYS, F_NONE},
      {"ebreak", 0x00100073, kAll, 4, F::NONE, OP_EBREAK, Tc::SYS, F_NONE},
      {"mret", 0x30200073, kAll, 4, F::NONE, OP_MRET, Tc::JAL, F_NONE},
      {"wfi", 0x10500073, kAll, 4, F::NONE, OP_WFI, Tc::SYS, F_NONE},
      // Zicsr
      {"csrrw", 0x1073, kF3, 4, F::CSR, OP_CSRRW, Tc::CSR, F_NONE},
      {"csrrs", 0x2073, kF3, 4, F::CSR, OP_CSRRS, Tc::CSR, F_NONE},
      {"csrrc", 0x3073, kF3, 4, F::CSR, OP_CSRRC, Tc::CSR, F_NONE},
      {"csrrwi", 0x5073, kF3, 4, F::CSRI, OP_CSRRWI, Tc::CSR, F_NONE},
      {"csrrsi", 0x6073, kF3, 4, F::CSRI, OP_CSRRSI, Tc::CSR, F_NONE},
      {"csrrci", 0x7073, kF3, 4, F::CSRI, OP_CSRRCI, Tc::CSR, F_NONE},
      // M
      {"mul", 0x02000033, kF7F3, 4, F::R, OP_MUL, Tc::MUL, F_NONE},
      {"mulh", 0x02001033, kF7F3, 4, F::R, OP_MULH, Tc::MULH, F_NONE},
      {"mulhsu", 0x02002033, kF7F3, 4, F::R, OP_MULHSU, Tc::MULH, F_NONE},
      {"mulhu", 0x02003033, kF7F3, 4, F::R, OP_MULHU, Tc::MULH, F_NONE},
      {"div", 0x02004033, kF7F3, 4, F::R, OP_DIV, Tc::DIV, F_NONE},
      {"divu", 0x02005033, kF7F3, 4, F::R, OP_DIVU, Tc::DIV, F_NONE},
      {"rem", 0x02006033, kF7F3, 4, F::R, OP_REM, Tc::DIV, F_NONE},
      {"remu", 0x02007033, kF7F3, 4, F::R, OP_REMU, Tc::DIV, F_NONE},
      // Xpulp scalar ALU (opcode 0x33, funct7 0x02 / 0x08 / 0x0a / 0x21)
      {"p.abs", 0x04000033, kF7F3Rs2, 4, F::R1, OP_P_ABS, Tc::ALU, F_NONE},
      {"p.slet", 0x04002033, kF7F3, 4, F::R, OP_P_SLET, Tc::ALU, F_NONE},
      {"p.sletu", 0x04003033, kF7F3, 4, F::R, OP_P_SLETU, Tc::ALU, F_NONE},
      {"p.min", 0x04004033, kF7F3, 4, F::R, OP_P_MIN, Tc::ALU, F_NONE},
      {"p.minu", 0x04005033, kF7F3, 4, F::R, OP_P_MINU, Tc::ALU, F_NONE},
      {"p.max", 0x04006033, kF7F3, 4, F::R, OP_P_MAX, Tc::ALU, F_NONE},
      {"p.maxu", 0x04007033, kF7F3, 4, F::R, OP_P_MAXU, Tc::ALU, F_NONE},
      {"p.ff1", 0x10000033, kF7F3Rs2, 4, F::R1, OP_P_FF1, Tc::ALU, F_NONE},
      {"p.fl1", 0x10001033, kF7F3Rs2, 4, F::R1, OP_P_FL1, Tc::ALU, F_NONE},
      {"p.clb", 0x10002033, kF7F3Rs2, 4, F::R1, OP_P_CLB, Tc::ALU, F_NONE},
      {"p.cnt", 0x10003033, kF7F3Rs2, 4, F::R1, OP_P_CNT, Tc::ALU, F_NONE},
      {"p.exths", 0x10004033, kF7F3Rs2, 4, F::R1, OP_P_EXTHS, Tc::ALU, F_NONE},
      {"p.exthz", 0x10005033, kF7F3Rs2, 4, F::R1, OP_P_EXTHZ, Tc::ALU, F_NONE},
      {"p.extbs", 0x10006033, kF7F3Rs2, 4, F::R1, OP_P_EXTBS, Tc::ALU, F_NONE},
      {"p.extbz", 0x10007033, kF7F3Rs2, 4, F::R1, OP_P_EXTBZ, Tc::ALU, F_NONE},
      {"p.clip", 0x14001033, kF7F3, 4, F::CLIP, OP_P_CLIP, Tc::ALU, F_NONE},
      {"p.clipu", 0x14002033, kF7F3, 4, F::CLIP, OP_P_CLIPU, Tc::ALU, F_NONE},
      {"p.clipr", 0x14005033, kF7F3, 4, F::R, OP_P_CLIPR, Tc::ALU, F_NONE},
      {"p.clipur", 0x14006033, kF7F3, 4, F::R, OP_P_CLIPUR, Tc::ALU, F_NONE},
      // Bit manipulation: immediate forms (bits 31:30 = 11), register forms (funct7 0x40)
      // take Is3 from rs2[9:5] and Is2 from rs2[4:0].
      {"p.extract", 0xc0000033, 0xc000707f, 4, F::BITS, OP_P_EXTRACT, Tc::ALU, F_NONE},
      {"p.extractu", 0xc0001033, 0xc000707f, 4, F::BITS, OP_P_EXTRACTU, Tc::ALU, F_NONE},
      {"p.insert", 0xc0002033, 0xc000707f, 4, F::BITS, OP_P_INSERT, Tc::ALU, F_READS_RD},
      {"p.bclr", 0xc0003033, 0xc000707f, 4, F::BITS, OP_P_BCLR, Tc::ALU, F_NONE},
      {"p.bset", 0xc0004033, 0xc000707f, 4, F::BITS, OP_P_BSET, Tc::ALU, F_NONE},
      {"p.extractr", 0x80000033, kF7F3, 4, F::R, OP_P_EXTRACTR, Tc::ALU, F_NONE},
      {"p.extractur", 0x80001033, kF7F3, 4, F::R, OP_P_EXTRACTUR, Tc::ALU, F_NONE},
      {"p.insertr", 0x80002033, kF7F3, 4, F::R, OP_P_INSERTR, Tc::ALU, F_READS_RD},
      {"p.bclrr", 0x80003033, kF7F3, 4, F::R, OP_P_BCLRR, Tc::ALU, F_NONE},
      {"p.bsetr", 0x80004033, kF7F3, 4, F::R, OP_P_BSETR, Tc::ALU, F_NONE},
      {"p.mac", 0x42000033, kF7F3, 4, F::R, OP_P_MAC, Tc::MUL, F_READS_RD},
      {"p.msu", 0x42001033, kF7F3, 4, F::R, OP_P_MSU, Tc::MUL, F_READS_RD},
      // Xpulp loads and stores: event load, register-register, post-increment.
      {"p.elw", 0x6003, kF3, 4, F::LOAD, OP_P_ELW, Tc::LOAD, F_NONE},
      {"p.lb", 0x00007003, kF7F3, 4, F::LOAD_RR, OP_LB, Tc::LOAD, F_NONE},
      {"p.lh", 0x10007003, kF7F3, 4, F::LOAD_RR, OP_LH, Tc::LOAD, F_NONE},
      {"p.lw", 0x20007003, kF7F3, 4, F::LOAD_RR, OP_LW, Tc::LOAD, F_NONE},
      {"p.lbu", 0x40007003, kF7F3, 4, F::LOAD_RR, OP_LBU, Tc::LOAD, F_NONE},
      {"p.lhu", 0x50007003, kF7F3, 4, F::LOAD_RR, OP_LHU, Tc::LOAD, F_NONE},
      {"p.lb", 0x000b, kF3, 4, F::LOAD_PI, OP_LB, Tc::LOAD, F_NONE},
      {"p.lh", 0x100b, kF3, 4, F::LOAD_PI, OP_LH, Tc::LOAD, F_NONE},
      {"p.lw", 0x200b, kF3, 4, F::LOAD_PI, OP_LW, Tc::LOAD, F_NONE},
      {"p.lbu", 0x400b, kF3, 4, F::LOAD_PI, OP_LBU, Tc::LOAD, F_NONE},
      {"p.lhu", 0x500b, kF3, 4, F::LOAD_PI, OP_LHU, Tc::LOAD, F_NONE},
      {"p.lb", 0x0000700b, kF7F3, 4, F::LOAD_RPI, OP_LB, Tc::LOAD, F_NONE},
      {"p.lh", 0x1000700b, kF7F3, 4, F::LOAD_RPI, OP_LH, Tc::LOAD, F_NONE},
      {"p.lw", 0x2000700b, kF7F3, 4, F::LOAD_RPI, OP_LW, Tc::LOAD, F_NONE},
      {"p.lbu", 0x4000700b, kF7F3, 4, F::LOAD_RPI, OP_LBU, Tc::LOAD, F_NONE},
      {"p.lhu", 0x5000700b, kF7F3, 4, F::LOAD_RPI, OP_LHU, Tc::LOAD, F_NONE},
      {"p.sb", 0x4023, kF7F3, 4, F::STORE_RR, OP_SB, Tc::STORE, F_NONE},
      {"p.sh", 0x5023, kF7F3, 4, F::STORE_RR, OP_SH, Tc::STORE, F_NONE},
      {"p.sw", 0x6023, kF7F3, 4, F::STORE_RR, OP_SW, Tc::STORE, F_NONE},
      {"p.sb", 0x002b, kF3, 4, F::STORE_PI, OP_SB, Tc::STORE, F_NONE},
      {"p.sh", 0x102b, kF3, 4, F::STORE_PI, OP_SH, Tc::STORE, F_NONE},
      {"p.sw", 0x202b, kF3, 4, F::STORE_PI, OP_SW, Tc::STORE, F_NONE},
      {"p.sb", 0x402b, kF7F3, 4, F::STORE_RPI, OP_SB, Tc::STORE, F_NONE},
      {"p.sh", 0x502b, kF7F3, 4, F::STORE_RPI, OP_SH, Tc::STORE, F_NONE},
      {"p.sw", 0x602b, kF7F3, 4, F::STORE_RPI, OP_SW, Tc::STORE, F_NONE},
      // Xpulp hardware loops (opcode 0x7b); the loop number is bit 7, bits 11:8 are zero.
      {"lp.starti", 0x007b, 0x000fff7f, 4, F::LP_I, OP_LP_STARTI, Tc::ALU, F_NONE},
      {"lp.endi", 0x107b, 0x000fff7f, 4, F::LP_I, OP_LP_ENDI, Tc::ALU, F_NONE},
      {"lp.count", 0x207b, 0xfff07f7f, 4, F::LP_COUNT, OP_LP_COUNT, Tc::ALU, F_NONE},
      {"lp.counti", 0x307b, 0x000fff7f, 4, F::LP_COUNTI, OP_LP_COUNTI, Tc::ALU, F_NONE},
      {"lp.setup", 0x407b, 0x00007f7f, 4, F::LP_SETUP, OP_LP_SETUP, Tc::ALU, F_NONE},
      {"lp.setupi", 0x507b, 0x00007f7f, 4, F::LP_SETUPI, OP_LP_SETUPI, Tc::ALU, F_NONE},
      // RVC, quadrant 0
      {"c.addi4spn", 0x0000, kC3, 2, F::C_ADDI4SPN, OP_ADDI, Tc::ALU, F_NONE},
      {"c.lw", 0x4000, kC3, 2, F::C_LW, OP_LW, Tc::LOAD, F_NONE},
      {"c.sw", 0xc000, kC3, 2, F::C_SW, OP_SW, Tc::STORE, F_NONE},
      // quadrant 1
      {"c.addi", 0x0001, kC3, 2, F::C_ADDI, OP_ADDI, Tc::ALU, F_NONE},
      {"c.jal", 0x2001, kC3, 2, F::C_JAL, OP_JAL, Tc::JAL, F_NONE},
      {"c.li", 0x4001, kC3, 2, F::C_LI, OP_ADDI, Tc::ALU, F_NONE},
      {"c.lui", 0x6001, kC3, 2, F::C_LUI, OP_LUI, Tc::ALU, F_NONE},
      {"c.addi16sp", 0x6101, 0xef83, 2, F::C_ADDI16SP, OP_ADDI, Tc::ALU, F_REFINES},
      {"c.srli", 0x8001, 0xfc03, 2, F::C_SRLI, OP_SRLI, Tc::ALU, F_NONE},
      {"c.srai", 0x8401, 0xfc03, 2, F::C_SRAI, OP_SRAI, Tc::ALU, F_NONE},
      {"c.andi", 0x8801, 0xec03, 2, F::C_ANDI, OP_ANDI, Tc::ALU, F_NONE},
      {"c.sub", 0x8c01, 0xfc63, 2, F::C_ARITH, OP_SUB, Tc::ALU, F_NONE},
      {"c.xor", 0x8c21, 0xfc63, 2, F::C_ARITH, OP_XOR, Tc::ALU, F_NONE},
      {"c.or", 0x8c41, 0xfc63, 2, F::C_ARITH, OP_OR, Tc::ALU, F_NONE},
      {"c.and", 0x8c61, 0xfc63, 2, F::C_ARITH, OP_AND, Tc::ALU, F_NONE},
      {"c.j", 0xa001, kC3, 2, F::C_J, OP_JAL, Tc::JAL, F_NONE},
      {"c.beqz", 0xc001, kC3, 2, F::C_BEQZ, OP_BEQ, Tc::BRANCH, F_NONE},
      {"c.bnez", 0xe001, kC3, 2, F::C_BNEZ, OP_BNE, Tc::BRANCH, F_NONE},
      // quadrant 2
      {"c.slli", 0x0002, 0xf003, 2, F::C_SLLI, OP_SLLI, Tc::ALU, F_NONE},
      {"c.lwsp", 0x4002, kC3, 2, F::C_LWSP, OP_LW, Tc::LOAD, F_NONE},
      {"c.mv", 0x8002, 0xf003, 2, F::C_MV, OP_ADD, Tc::ALU, F_NONE},
      {"c.jr", 0x8002, 0xf07f, 2, F::C_JR, OP_JALR, Tc::JALR, F_REFINES},
      {"c.add", 0x9002, 0xf003, 2, F::C_ADD, OP_ADD, Tc::ALU, F_NONE},
      {"c.jalr", 0x9002, 0xf07f, 2, F::C_JALR, OP_JALR, Tc::JALR, F_REFINES},
      {"c.ebreak", 0x9002, 0xffff, 2, F::C_EBREAK, OP_EBREAK, Tc::SYS, F_REFINES},
      {"c.swsp", 0xc002, kC3, 2, F::C_SWSP, OP_SW, Tc::STORE, F_NONE},
  };
  // SIMD rows: funct3 000 .h, 001 .b, 100 .sc.h, 101 .sc.b, 110 .sci.h, 111 .sci.b.
  struct ModeRow {
    uint32_t funct3;
    uint8_t need;
    bool h;
    const char* suffix;
  };
  const ModeRow modes[] = {{0, M_VV, true, ".h"},      {1, M_VV, false, ".b"},
                           {4, M_SC, true, ".sc.h"},   {5, M_SC, false, ".sc.b"},
                           {6, M_SCI, true, ".sci.h"}, {7, M_SCI, false, ".sci.b"}};
  auto& names = simd_names();
  names.reserve(sizeof(kSimd) / sizeof(kSimd[0]) * 6);
  for (const SimdOp& s : kSimd) {
    for (const ModeRow& m : modes) {
      if (!(s.modes & m.need)) continue;
      if ((s.modes & M_H_ONLY) && !m.h) continue;
      names.push_back(std::string("pv.") + s.name + m.suffix);
      uint32_t match = (s.funct5 << 27) | (s.bit26 << 26) | (m.funct3 << 12) | 0x57;
      uint32_t mask = m.need == M_SCI ? 0xfc00707f : 0xfe00707f;
      Fmt fmt = m.need == M_SCI ? (s.uimm ? Fmt::SIMD_SCIU : Fmt::SIMD_SCI) : Fmt::SIMD;
      if (s.op_h == OP_PV_ABS_H) mask |= 0x01f00000;  // rs2 = 0
      t.push_back({nullptr, match, mask, 4, fmt, m.h ? s.op_h : s.op_b, Tc::ALU, s.flags});
    }
  }
  size_t k = 0;
  for (Encoding& e : t) {
    if (!e.name) e.name = names[k++].c_str();
  }
  return t;
}

const char* const kOpNames[] = {
#define GAP8EMU_OP_NAME(n) #n,
    GAP8EMU_OPS(GAP8EMU_OP_NAME)
#undef GAP8EMU_OP_NAME
};

const char* const kRegNames[32] = {"zero", "ra", "sp",  "gp",  "tp", "t0", "t1", "t2",
                                   "s0",   "s1", "a0",  "a1",  "a2", "a3", "a4", "a5",
                                   "a6",   "a7", "s2",  "s3",  "s4", "s5", "s6", "s7",
                                   "s8",   "s9", "s10", "s11", "t3", "t4", "t5", "t6"};

int popcount(uint32_t v) {
  return __builtin_popcount(v);
}

uint32_t bit(uint32_t r) {
  return r ? (1u << r) : 0u;
}

uint32_t replicate(uint32_t v, bool h) {
  if (h) return (v & 0xffff) * 0x00010001u;
  return (v & 0xff) * 0x01010101u;
}

bool is_simd_h(Op op) {
  // _H and _B ops alternate in the enum starting at OP_PV_ADD_H, except the lone PACK_H.
  if (op == OP_PV_PACK_H) return true;
  if (op < OP_PV_ADD_H) return false;
  int k = op - OP_PV_ADD_H;
  if (op > OP_PV_PACK_H) k = op - OP_PV_CMPEQ_H;
  return (k & 1) == 0;
}

}  // namespace

const std::vector<Encoding>& encodings() {
  static const std::vector<Encoding> table = build_table();
  return table;
}

const char* op_name(Op op) {
  return op < OP_COUNT ? kOpNames[op] : "?";
}

namespace {

// The table rows that can match a word, by the word's low 7 bits (the major opcode of a
// 32-bit word, op and part of the operands of an RVC one): a row is listed under every
// value its mask and match allow there, in table order. Only speeds up the search.
const std::vector<std::vector<uint16_t>>& candidates() {
  static const std::vector<std::vector<uint16_t>> index = [] {
    std::vector<std::vector<uint16_t>> ix(128);
    const auto& table = encodings();
    for (uint32_t lo = 0; lo < 128; ++lo) {
      for (size_t i = 0; i < table.size(); ++i) {
        if ((lo & table[i].mask & 0x7f) == (table[i].match & 0x7f))
          ix[lo].push_back(static_cast<uint16_t>(i));
      }
    }
    return ix;
  }();
  return index;
}

}  // namespace

bool decode(uint32_t word, Decoded* d) {
  const auto& table = encodings();
  *d = Decoded();
  const bool rvc = (word & 3) != 3;
  const uint32_t w = rvc ? (word & 0xffff) : word;
  int best = -1, best_bits = -1;
  for (uint16_t i : candidates()[w & 0x7f]) {
    const Encoding& e = table[i];
    if ((e.len == 2) != rvc) continue;
    if ((w & e.mask) != e.match) continue;
    int b = popcount(e.mask);
    if (b > best_bits) {
      best = static_cast<int>(i);
      best_bits = b;
    }
  }
  if (best < 0) return false;
  const Encoding& e = table[best];
  Insn in(w);
  Decoded r = Decoded();
  r.op = e.op;
  r.enc = static_cast<uint16_t>(best);
  r.len = e.len;
  r.tc = static_cast<uint8_t>(e.tc);
  r.raw = w;
  bool post_inc = false;
  bool ok = true;
  using F = Fmt;
  switch (e.fmt) {
    case F::R:
    case F::SIMD:
      r.rd = in.rd(), r.rs1 = in.rs1(), r.rs2 = in.rs2();
      r.reads = bit(r.rs1) | bit(r.rs2);
      if (e.fmt == F::SIMD && in.funct3() >= 4) r.mode = 1;
      break;
    case F::SIMD_SCI:
    case F::SIMD_SCIU: {
      r.rd = in.rd(), r.rs1 = in.rs1();
      r.reads = bit(r.rs1);
      r.mode = 2;
      uint32_t v = e.fmt == F::SIMD_SCI ? static_cast<uint32_t>(in.sci_imm()) : in.sci_uimm();
      r.imm = static_cast<int32_t>(v);
      r.imm2 = replicate(v, is_simd_h(e.op));
      break;
    }
    case F::R1:
      r.rd = in.rd(), r.rs1 = in.rs1();
      r.reads = bit(r.rs1);
      break;
    case F::I:
    case F::LOAD:
    case F::LOAD_PI:
    case F::JALR:
      r.rd = in.rd(), r.rs1 = in.rs1(), r.imm = in.i_imm();
      r.reads = bit(r.rs1);
      post_inc = e.fmt == F::LOAD_PI;
      break;
    case F::ISH:
    case F::CLIP:
      r.rd = in.rd(), r.rs1 = in.rs1(), r.imm = static_cast<int32_t>(in.rs2());
      r.reads = bit(r.rs1);
      break;
    case F::BITS:
      r.rd = in.rd(), r.rs1 = in.rs1(), r.imm = static_cast<int32_t>((w >> 25) & 31u);
      r.imm2 = in.rs2();
      r.reads = bit(r.rs1);
      break;
    case F::LOAD_RR:
    case F::LOAD_RPI:
      r.rd = in.rd(), r.rs1 = in.rs1(), r.rs2 = in.rs2();
      r.reads = bit(r.rs1) | bit(r.rs2);
      post_inc = e.fmt == F::LOAD_RPI;
      break;
    case F::STORE:
    case F::STORE_PI:
      r.rs1 = in.rs1(), r.rs2 = in.rs2(), r.imm = in.s_imm();
      r.reads = bit(r.rs1) | bit(r.rs2);
      post_inc = e.fmt == F::STORE_PI;
      break;
    case F::STORE_RR:
    case F::STORE_RPI:
      r.rs1 = in.rs1(), r.rs2 = in.rs2(), r.rs3 = in.rd();
      r.reads = bit(r.rs1) | bit(r.rs2) | bit(r.rs3);
      post_inc = e.fmt == F::STORE_RPI;
      break;
    case F::BRANCH:
      r.rs1 = in.rs1(), r.rs2 = in.rs2(), r.imm = in.b_imm();
      r.reads = bit(r.rs1) | bit(r.rs2);
      break;
    case F::BRANCH_IMM:
      r.rs1 = in.rs1(), r.imm = in.b_imm();
      r.imm2 = static_cast<uint32_t>(in.sx(20, 5));
      r.reads = bit(r.rs1);
      break;
    case F::U:
      r.rd = in.rd(), r.imm = in.u_imm();
      break;
    case F::J:
      r.rd = in.rd(), r.imm = in.j_imm();
      break;
    case F::CSR:
      r.rd = in.rd(), r.rs1 = in.rs1(), r.imm2 = in.csr();
      r.reads = bit(r.rs1);
      break;
    case F::CSRI:
      r.rd = in.rd(), r.imm = static_cast<int32_t>(in.rs1()), r.imm2 = in.csr();
      break;
    case F::NONE:
      break;
    case F::LP_I:  // the loop number goes to rs3: hardware-loop rows write no register
      r.rs3 = in.x(7, 1), r.imm = static_cast<int32_t>(in.i_uimm() << 1);
      break;
    case F::LP_COUNT:
      r.rs3 = in.x(7, 1), r.rs1 = in.rs1();
      r.reads = bit(r.rs1);
      break;
    case F::LP_COUNTI:
      r.rs3 = in.x(7, 1), r.imm = static_cast<int32_t>(in.i_uimm());
      break;
    case F::LP_SETUP:
      r.rs3 = in.x(7, 1), r.rs1 = in.rs1(), r.imm = static_cast<int32_t>(in.i_uimm() << 1);
      r.reads = bit(r.rs1);
      break;
    case F::LP_SETUPI:
      r.rs3 = in.x(7, 1), r.imm = static_cast<int32_t>(in.i_uimm()), r.imm2 = in.rs1() << 1;
      break;
    // RVC: expand to the fields of the 32-bit form.
    case F::C_ADDI4SPN:
      r.rd = in.c_rdp(), r.rs1 = 2, r.imm = static_cast<int32_t>(in.c_addi4spn_imm());
      ok = r.imm != 0;
      break;
    case F::C_LW:
      r.rd = in.c_rdp(), r.rs1 = in.c_rs1p(), r.imm = static_cast<int32_t>(in.c_lw_imm());
      break;
    case F::C_SW:
      r.rs1 = in.c_rs1p(), r.rs2 = in.c_rs2p(), r.imm = static_cast<int32_t>(in.c_lw_imm());
      break;
    case F::C_ADDI:
      r.rd = r.rs1 = in.c_rd(), r.imm = in.c_imm6();
      break;
    case F::C_JAL:
      r.rd = 1, r.imm = in.c_j_imm();
      break;
    case F::C_LI:
      r.rd = in.c_rd(), r.rs1 = 0, r.imm = in.c_imm6();
      break;
    case F::C_ADDI16SP:
      r.rd = r.rs1 = 2, r.imm = in.c_addi16sp_imm();
      ok = r.imm != 0;
      break;
    case F::C_LUI:
      r.rd = in.c_rd(), r.imm = in.c_lui_imm();
      ok = r.imm != 0;
      break;
    case F::C_SRLI:
    case F::C_SRAI:
      r.rd = r.rs1 = in.c_rs1p(), r.imm = static_cast<int32_t>(in.c_uimm6());
      break;
    case F::C_ANDI:
      r.rd = r.rs1 = in.c_rs1p(), r.imm = in.c_imm6();
      break;
    case F::C_ARITH:
      r.rd = r.rs1 = in.c_rs1p(), r.rs2 = in.c_rs2p();
      break;
    case F::C_J:
      r.rd = 0, r.imm = in.c_j_imm();
      break;
    case F::C_BEQZ:
    case F::C_BNEZ:
      r.rs1 = in.c_rs1p(), r.rs2 = 0, r.imm = in.c_b_imm();
      break;
    case F::C_SLLI:
      r.rd = r.rs1 = in.c_rd(), r.imm = static_cast<int32_t>(in.c_uimm6());
      break;
    case F::C_LWSP:
      r.rd = in.c_rd(), r.rs1 = 2, r.imm = static_cast<int32_t>(in.c_lwsp_imm());
      ok = r.rd != 0;
      break;
    case F::C_JR:
      r.rd = 0, r.rs1 = in.c_rd(), r.imm = 0;
      ok = r.rs1 != 0;
      break;
    case F::C_MV:
      r.rd = in.c_rd(), r.rs1 = 0, r.rs2 = in.c_rs2();
      break;
    case F::C_EBREAK:
      break;
    case F::C_JALR:
      r.rd = 1, r.rs1 = in.c_rd(), r.imm = 0;
      break;
    case F::C_ADD:
      r.rd = r.rs1 = in.c_rd(), r.rs2 = in.c_rs2();
      break;
    case F::C_SWSP:
      r.rs1 = 2, r.rs2 = in.c_rs2(), r.imm = static_cast<int32_t>(in.c_swsp_imm());
      break;
  }
  if (!ok) return false;
  if (e.fmt >= F::C_ADDI4SPN) r.reads = bit(r.rs1) | bit(r.rs2);
  if (e.flags & F_READS_RD) r.reads |= bit(r.rd);
  // Addressing mode of loads and stores: 0 imm, 1 imm post-increment, 2 reg, 3 reg post-inc.
  switch (e.fmt) {
    case F::LOAD_PI:
    case F::STORE_PI:
      r.mode = 1;
      break;
    case F::LOAD_RR:
    case F::STORE_RR:
      r.mode = 2;
      break;
    case F::LOAD_RPI:
    case F::STORE_RPI:
      r.mode = 3;
      break;
    default:
      break;
  }
  r.writes_sp = r.rd == 2 || (post_inc && r.rs1 == 2);
  *d = r;
  return true;
}

namespace {

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%x", v);
  return b;
}

std::string sdec(int32_t v) {
  return std::to_string(v);
}

}  // namespace

std::string disasm(const Decoded& d, uint32_t pc) {
  if (d.op == OP_INVALID) return "illegal";
  const Encoding& e = encodings()[d.enc];
  const char* const* R = kRegNames;
  std::string s = e.name;
  auto target = [&](int32_t off) { return hex(pc + static_cast<uint32_t>(off)); };
  using F = Fmt;
  F f = e.fmt;
  // RVC rows print in the style of their 32-bit form.
  static const std::pair<F, F> kRvcAs[] = {
      {F::C_ADDI4SPN, F::I},  {F::C_ADDI, F::I},  {F::C_LI, F::I},       {F::C_ADDI16SP, F::I},
      {F::C_ANDI, F::I},      {F::C_LUI, F::U},   {F::C_SRLI, F::ISH},   {F::C_SRAI, F::ISH},
      {F::C_SLLI, F::ISH},    {F::C_LW, F::LOAD}, {F::C_LWSP, F::LOAD},  {F::C_SW, F::STORE},
      {F::C_SWSP, F::STORE},  {F::C_JAL, F::J},   {F::C_J, F::J},        {F::C_BEQZ, F::BRANCH},
      {F::C_BNEZ, F::BRANCH}, {F::C_JR, F::JALR}, {F::C_JALR, F::JALR},  {F::C_MV, F::R},
      {F::C_ADD, F::R},       {F::C_ARITH, F::R}, {F::C_EBREAK, F::NONE}};
  for (const auto& p : kRvcAs) {
    if (f == p.first) f = p.second;
  }
  s += ' ';
  switch (f) {
    case F::R:
    case F::SIMD:
      s += std::string(R[d.rd]) + ", " + R[d.rs1] + ", " + R[d.rs2];
      break;
    case F::R1:
      s += std::string(R[d.rd]) + ", " + R[d.rs1];
      break;
    case F::I:
    case F::ISH:
    case F::CLIP:
    case F::SIMD_SCI:
    case F::SIMD_SCIU:
      s += std::string(R[d.rd]) + ", " + R[d.rs1] + ", " + sdec(d.imm);
      break;
    case F::BITS:
      s += std::string(R[d.rd]) + ", " + R[d.rs1] + ", " + sdec(d.imm) + ", " +
           sdec(static_cast<int32_t>(d.imm2));
      break;
    case F::LOAD:
    case F::JALR:
      s += std::string(R[d.rd]) + ", " + sdec(d.imm) + "(" + R[d.rs1] + ")";
      break;
    case F::LOAD_PI:
      s += std::string(R[d.rd]) + ", " + sdec(d.imm) + "(" + R[d.rs1] + "!)";
      break;
    case F::LOAD_RR:
      s += std::string(R[d.rd]) + ", " + R[d.rs2] + "(" + R[d.rs1] + ")";
      break;
    case F::LOAD_RPI:
      s += std::string(R[d.rd]) + ", " + R[d.rs2] + "(" + R[d.rs1] + "!)";
      break;
    case F::STORE:
      s += std::string(R[d.rs2]) + ", " + sdec(d.imm) + "(" + R[d.rs1] + ")";
      break;
    case F::STORE_PI:
      s += std::string(R[d.rs2]) + ", " + sdec(d.imm) + "(" + R[d.rs1] + "!)";
      break;
    case F::STORE_RR:
      s += std::string(R[d.rs2]) + ", " + R[d.rs3] + "(" + R[d.rs1] + ")";
      break;
    case F::STORE_RPI:
      s += std::string(R[d.rs2]) + ", " + R[d.rs3] + "(" + R[d.rs1] + "!)";
      break;
    case F::BRANCH:
      s += std::string(R[d.rs1]) + ", " + R[d.rs2] + ", " + target(d.imm);
      break;
    case F::BRANCH_IMM:
      s += std::string(R[d.rs1]) + ", " + sdec(static_cast<int32_t>(d.imm2)) + ", " + target(d.imm);
      break;
    case F::U:
      s += std::string(R[d.rd]) + ", " + hex(static_cast<uint32_t>(d.imm) >> 12);
      break;
    case F::J:
      s += std::string(R[d.rd]) + ", " + target(d.imm);
      break;
    case F::CSR:
      s += std::string(R[d.rd]) + ", " + hex(d.imm2) + ", " + R[d.rs1];
      break;
    case F::CSRI:
      s += std::string(R[d.rd]) + ", " + hex(d.imm2) + ", " + sdec(d.imm);
      break;
    case F::NONE:
      s.pop_back();
      break;
    case F::LP_I:
      s += std::to_string(d.rs3) + ", " + target(d.imm);
      break;
    case F::LP_COUNT:
      s += std::to_string(d.rs3) + ", " + R[d.rs1];
      break;
    case F::LP_COUNTI:
      s += std::to_string(d.rs3) + ", " + sdec(d.imm);
      break;
    case F::LP_SETUP:
      s += std::to_string(d.rs3) + ", " + R[d.rs1] + ", " + target(d.imm);
      break;
    case F::LP_SETUPI:
      s += std::to_string(d.rs3) + ", " + sdec(d.imm) + ", " + target(static_cast<int32_t>(d.imm2));
      break;
    default:
      break;
  }
  return s;
}

std::string disasm_word(uint32_t word, uint32_t pc) {
  Decoded d;
  if (!decode(word, &d)) {
    char b[32];
    if ((word & 3) != 3) {
      std::snprintf(b, sizeof b, "illegal 0x%04x", word & 0xffff);
    } else {
      std::snprintf(b, sizeof b, "illegal 0x%08x", word);
    }
    return b;
  }
  return disasm(d, pc);
}

}  // namespace gap8emu
