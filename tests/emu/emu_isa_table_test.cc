// The encoding table against itself: no overlaps except declared refinements, every
// operation reachable, GAP8.md's hex words decode to the right rows, random words are safe.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "insn.h"
#include "isa.h"

using namespace gap8emu;

TEST(IsaTable, NoTwoEncodingsOverlapExceptDeclaredRefinements) {
  const auto& t = encodings();
  for (size_t i = 0; i < t.size(); ++i) {
    for (size_t j = i + 1; j < t.size(); ++j) {
      const Encoding &a = t[i], &b = t[j];
      if (a.len != b.len) continue;
      uint32_t common = a.mask & b.mask;
      if ((a.match ^ b.match) & common) continue;  // disjoint
      // They overlap: one must refine the other (strictly more fixed bits, inside it).
      const Encoding* narrow = (a.mask & b.mask) == b.mask ? &a : &b;
      const Encoding* wide = narrow == &a ? &b : &a;
      EXPECT_EQ(narrow->mask & wide->mask, wide->mask) << a.name << " overlaps " << b.name;
      EXPECT_NE(narrow->mask, wide->mask) << a.name << " overlaps " << b.name;
      EXPECT_TRUE(narrow->flags & F_REFINES) << a.name << " overlaps " << b.name;
    }
  }
}

TEST(IsaTable, MatchBitsLieInsideTheMask) {
  for (const Encoding& e : encodings()) {
    EXPECT_EQ(e.match & ~e.mask, 0u) << e.name;
    EXPECT_EQ((e.match & 3) == 3, e.len == 4) << e.name;
  }
}

TEST(IsaTable, EveryOperationHasAnEncoding) {
  std::set<int> ops;
  for (const Encoding& e : encodings()) ops.insert(e.op);
  for (int op = 1; op < OP_COUNT; ++op) {
    EXPECT_TRUE(ops.count(op)) << op_name(static_cast<Op>(op));
  }
}

TEST(IsaTable, Gap8DocumentHexWords) {
  struct {
    uint32_t w;
    const char* text;
  } cases[] = {
      {0x00c58557, "pv.add.h a0, a1, a2"},      {0x98c58557, "pv.dotsp.h a0, a1, a2"},
      {0xb8c58557, "pv.sdotsp.h a0, a1, a2"},   {0x80c59557, "pv.dotup.b a0, a1, a2"},
      {0xb8c59557, "pv.sdotsp.b a0, a1, a2"},   {0xd0c58557, "pv.pack.h a0, a1, a2"},
      {0xc8c58557, "pv.shuffle2.h a0, a1, a2"}, {0x42c58533, "p.mac a0, a1, a2"},
      {0x04c5e533, "p.max a0, a1, a2"},         {0x04c5c533, "p.min a0, a1, a2"},
      {0x14859533, "p.clip a0, a1, 8"},         {0x1485a533, "p.clipu a0, a1, 8"},
      {0x0045a50b, "p.lw a0, 4(a1!)"},          {0x00c5a22b, "p.sw a2, 4(a1!)"},
      {0x20c5f50b, "p.lw a0, a2(a1!)"},
  };
  for (const auto& c : cases) EXPECT_EQ(disasm_word(c.w, 0x1000), c.text);
  // lp.setup 0, a1, pc+12 and lp.setupi 1, 100, pc+12 at pc 0x1000
  EXPECT_EQ(disasm_word(0x0065c07b, 0x1000), "lp.setup 0, a1, 0x100c");
  EXPECT_EQ(disasm_word(0x064350fb, 0x1000), "lp.setupi 1, 100, 0x100c");
}

TEST(IsaTable, CompressedFormsExpand) {
  Decoded d;
  ASSERT_TRUE(decode(0x4505, &d));  // c.li a0, 1
  EXPECT_EQ(d.op, OP_ADDI);
  EXPECT_EQ(d.rd, 10);
  EXPECT_EQ(d.imm, 1);
  EXPECT_EQ(d.len, 2);
  ASSERT_TRUE(decode(0x8082, &d));  // c.jr ra (ret)
  EXPECT_EQ(d.op, OP_JALR);
  EXPECT_EQ(d.rs1, 1);
  EXPECT_EQ(d.rd, 0);
  ASSERT_TRUE(decode(0x9002, &d));  // c.ebreak
  EXPECT_EQ(d.op, OP_EBREAK);
  ASSERT_TRUE(decode(0x7139, &d));  // c.addi16sp sp, -64
  EXPECT_EQ(d.op, OP_ADDI);
  EXPECT_EQ(d.imm, -64);
  EXPECT_FALSE(decode(0x0000, &d));  // the all-zero halfword is illegal
  EXPECT_FALSE(decode(0x6101, &d));  // c.addi16sp with 0 is reserved
  EXPECT_FALSE(decode(0x2000, &d));  // c.fld: no F/D
}

TEST(IsaTable, TypedWordFields) {
  Insn i(0xfe010113);  // addi sp, sp, -32
  EXPECT_EQ(i.opcode(), 0x13u);
  EXPECT_EQ(i.rd(), 2u);
  EXPECT_EQ(i.rs1(), 2u);
  EXPECT_EQ(i.i_imm(), -32);
  Insn b(0xfe000ee3);  // beq x0, x0, -4
  EXPECT_EQ(b.b_imm(), -4);
  Insn j(0xffdff06f);  // jal x0, -4
  EXPECT_EQ(j.j_imm(), -4);
}

TEST(IsaTable, RandomWordsDecodeConsistently) {
  std::mt19937 rng(1);
  const auto& t = encodings();
  for (int k = 0; k < 200000; ++k) {
    uint32_t w = rng();
    Decoded d;
    if (!decode(w, &d)) continue;
    const Encoding& e = t[d.enc];
    uint32_t ww = e.len == 2 ? (w & 0xffff) : w;
    EXPECT_EQ(ww & e.mask, e.match);
    EXPECT_FALSE(disasm(d, 0).empty());
  }
}
