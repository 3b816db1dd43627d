// A typed RISC-V instruction word: field accessors instead of shifts scattered around the
// decoder and the disassembler. Covers the 32-bit formats and the RVC (16-bit) fields.
#ifndef GAP8EMU_INSN_H
#define GAP8EMU_INSN_H

#include <cstdint>

namespace gap8emu {

class Insn {
 public:
  explicit Insn(uint32_t w) : w_(w) {}
  uint32_t bits() const { return w_; }
  bool compressed() const { return (w_ & 3) != 3; }
  uint32_t x(int lo, int len) const { return (w_ >> lo) & ((1u << len) - 1); }
  int32_t sx(int lo, int len) const {
    return static_cast<int32_t>(x(lo, len) << (32 - len)) >> (32 - len);
  }

  // 32-bit formats.
  uint32_t opcode() const { return x(0, 7); }
  uint32_t rd() const { return x(7, 5); }
  uint32_t rs1() const { return x(15, 5); }
  uint32_t rs2() const { return x(20, 5); }
  uint32_t funct3() const { return x(12, 3); }
  uint32_t funct7() const { return x(25, 7); }
  uint32_t csr() const { return x(20, 12); }
  int32_t i_imm() const { return static_cast<int32_t>(w_) >> 20; }
  uint32_t i_uimm() const { return x(20, 12); }
  int32_t s_imm() const {  // shifts on unsigned: a negative left operand is undefined
    return static_cast<int32_t>((static_cast<uint32_t>(sx(25, 7)) << 5) | x(7, 5));
  }
  int32_t b_imm() const {
    return static_cast<int32_t>((static_cast<uint32_t>(sx(31, 1)) << 12) | (x(7, 1) << 11) |
                                (x(25, 6) << 5) | (x(8, 4) << 1));
  }
  int32_t u_imm() const { return static_cast<int32_t>(w_ & 0xfffff000u); }
  int32_t j_imm() const {
    return static_cast<int32_t>((static_cast<uint32_t>(sx(31, 1)) << 20) | (x(12, 8) << 12) |
                                (x(20, 1) << 11) | (x(21, 10) << 1));
  }
  // Xpulp SIMD .sci immediate: {instr[24:20], instr[25]}, 6 bits.
  uint32_t sci_uimm() const { return (x(20, 5) << 1) | x(25, 1); }
  int32_t sci_imm() const { return static_cast<int32_t>(sci_uimm() << 26) >> 26; }

  // RVC fields.
  uint32_t c_op() const { return x(0, 2); }
  uint32_t c_funct3() const { return x(13, 3); }
  uint32_t c_rd() const { return x(7, 5); }        // full register, bits 11:7
  uint32_t c_rs2() const { return x(2, 5); }       // full register, bits 6:2
  uint32_t c_rdp() const { return x(2, 3) + 8; }   // rd' in bits 4:2
  uint32_t c_rs1p() const { return x(7, 3) + 8; }  // rs1' in bits 9:7
  uint32_t c_rs2p() const { return x(2, 3) + 8; }  // rs2' in bits 4:2
  int32_t c_imm6() const {                         // CI immediate, sign-extended: {12, 6:2}
    return static_cast<int32_t>((static_cast<uint32_t>(sx(12, 1)) << 5) | x(2, 5));
  }
  uint32_t c_uimm6() const { return (x(12, 1) << 5) | x(2, 5); }
  uint32_t c_lw_imm() const { return (x(5, 1) << 6) | (x(10, 3) << 3) | (x(6, 1) << 2); }
  uint32_t c_lwsp_imm() const { return (x(2, 2) << 6) | (x(12, 1) << 5) | (x(4, 3) << 2); }
  uint32_t c_swsp_imm() const { return (x(7, 2) << 6) | (x(9, 4) << 2); }
  uint32_t c_addi4spn_imm() const {
    return (x(7, 4) << 6) | (x(11, 2) << 4) | (x(5, 1) << 3) | (x(6, 1) << 2);
  }
  int32_t c_addi16sp_imm() const {
    return static_cast<int32_t>((static_cast<uint32_t>(sx(12, 1)) << 9) | (x(3, 2) << 7) |
                                (x(5, 1) << 6) | (x(2, 1) << 5) | (x(6, 1) << 4));
  }
  int32_t c_lui_imm() const { return static_cast<int32_t>(static_cast<uint32_t>(c_imm6()) << 12); }
  int32_t c_j_imm() const {
    return static_cast<int32_t>((static_cast<uint32_t>(sx(12, 1)) << 11) | (x(8, 1) << 10) |
                                (x(9, 2) << 8) | (x(6, 1) << 7) | (x(7, 1) << 6) | (x(2, 1) << 5) |
                                (x(11, 1) << 4) | (x(3, 3) << 1));
  }
  int32_t c_b_imm() const {
    return static_cast<int32_t>((static_cast<uint32_t>(sx(12, 1)) << 8) | (x(5, 2) << 6) |
                                (x(2, 1) << 5) | (x(10, 2) << 3) | (x(3, 2) << 1));
  }

 private:
  uint32_t w_;
};

}  // namespace gap8emu

#endif  // GAP8EMU_INSN_H
