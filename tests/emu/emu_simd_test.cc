// Every SIMD encoding of the ALU, comparison and dot-product families (.h and .b; vector,
// .sc and .sci operands) executed on the FC against a lane-by-lane model written here from
// the Xpulp definitions, on operand values with signed/unsigned edge lanes. The guest ISA
// programs cover the forms the kernels use; this covers the rest of the table.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "emulator.h"
#include "isa.h"

namespace {

using gap8emu::Encoding;

bool starts(const std::string& s, const std::string& p) {
  return s.compare(0, p.size(), p) == 0;
}

// Lane i of v, w bits wide, signed or not.
int64_t lane(uint32_t v, int w, int i, bool sgn) {
  uint32_t u = (v >> (w * i)) & ((1u << w) - 1);
  if (sgn && (u >> (w - 1))) return static_cast<int64_t>(u) - (int64_t{1} << w);
  return u;
}

// The expected rd, or false when the family is not modelled here.
bool model(const std::string& fam, int w, uint32_t a, uint32_t b, uint32_t acc, uint32_t* out) {
  const int n = 32 / w;
  const uint32_t m = (1u << w) - 1;
  if (fam.find("dot") != std::string::npos) {
    bool s = fam[0] == 's';
    std::string k = fam.substr(s ? 4 : 3);  // up, usp, sp
    int64_t sum = s ? static_cast<int64_t>(acc) : 0;
    for (int i = 0; i < n; ++i) {
      int64_t x = lane(a, w, i, k == "sp"), y = lane(b, w, i, k != "up");
      sum += x * y;
    }
    *out = static_cast<uint32_t>(sum);
    return true;
  }
  uint32_t r = 0;
  for (int i = 0; i < n; ++i) {
    int64_t sa = lane(a, w, i, true), sb = lane(b, w, i, true);
    int64_t ua = lane(a, w, i, false), ub = lane(b, w, i, false);
    int sh = static_cast<int>(ub & (w - 1));
    int64_t v;
    if (fam == "add")
      v = sa + sb;
    else if (fam == "sub")
      v = sa - sb;
    else if (fam == "avg")
      v = (sa + sb) >> 1;
    else if (fam == "avgu")
      v = (ua + ub) >> 1;
    else if (fam == "min")
      v = sa < sb ? sa : sb;
    else if (fam == "minu")
      v = ua < ub ? ua : ub;
    else if (fam == "max")
      v = sa > sb ? sa : sb;
    else if (fam == "maxu")
      v = ua > ub ? ua : ub;
    else if (fam == "srl")
      v = ua >> sh;
    else if (fam == "sra")
      v = sa >> sh;
    else if (fam == "sll")
      v = ua << sh;
    else if (fam == "or")
      v = ua | ub;
    else if (fam == "xor")
      v = ua ^ ub;
    else if (fam == "and")
      v = ua & ub;
    else if (starts(fam, "cmp")) {
      std::string c = fam.substr(3);
      bool t = c == "eq"    ? sa == sb
               : c == "ne"  ? sa != sb
               : c == "gt"  ? sa > sb
               : c == "ge"  ? sa >= sb
               : c == "lt"  ? sa < sb
               : c == "le"  ? sa <= sb
               : c == "gtu" ? ua > ub
               : c == "geu" ? ua >= ub
               : c == "ltu" ? ua < ub
                            : ua <= ub;
      v = t ? -1 : 0;
    } else {
      return false;
    }
    r |= (static_cast<uint32_t>(v) & m) << (w * i);
  }
  *out = r;
  return true;
}

uint32_t run_one(uint32_t word, uint32_t a, uint32_t b, uint32_t acc) {
  gap8emu::Emulator emu{gap8emu::EmuConfig()};
  std::vector<uint8_t> code;
  for (uint32_t w : {word, 0x00000073u}) {  // the instruction, then ecall exit (a7 = 93)
    for (int k = 0; k < 4; ++k) code.push_back(static_cast<uint8_t>(w >> (8 * k)));
  }
  std::string err;
  EXPECT_TRUE(emu.load_raw(0x1C000000u, code, &err)) << err;
  emu.set_entry(0x1C000000u);
  emu.set_reg(8, 11, a);
  emu.set_reg(8, 12, b);
  emu.set_reg(8, 13, acc);
  emu.set_reg(8, 17, 93);
  gap8emu::RunResult r = emu.run();
  EXPECT_EQ(r.reason, gap8emu::StopReason::kExit) << r.message;
  return emu.reg(8, 13);
}

TEST(EmuSimd, EveryAluCompareAndDotEncodingMatchesTheLaneModel) {
  const uint32_t vals[][3] = {{0x7fff8000u, 0x00017fffu, 0x12345678u},
                              {0x80ff017fu, 0x7f80ff01u, 0xffffffffu},
                              {0xfffe0003u, 0x0005fff9u, 0x00000000u},
                              {0x01020304u, 0x0f0e8001u, 0x80000000u}};
  const int scis[] = {-32, -1, 0, 5, 31};
  int checked = 0;
  const auto& table = gap8emu::encodings();
  for (size_t e = 0; e < table.size(); ++e) {
    const Encoding& enc = table[e];
    std::string name = enc.name;
    if (!starts(name, "pv.")) continue;
    const bool sc = name.find(".sc.") != std::string::npos;
    const bool sci = name.find(".sci.") != std::string::npos;
    const int w = name.back() == 'h' ? 16 : 8;
    std::string fam = name.substr(3, name.find('.', 3) - 3);
    uint32_t probe;
    if (!model(fam, w, 0, 0, 0, &probe)) continue;
    for (const auto& v : vals) {
      for (int imm : sci ? std::vector<int>(scis, scis + 5) : std::vector<int>{0}) {
        uint32_t word = enc.match | (13u << 7) | (11u << 15);
        uint32_t b = v[1];
        if (sci) {
          const bool uimm = enc.fmt == gap8emu::Fmt::SIMD_SCIU;
          uint32_t i6 = static_cast<uint32_t>(imm) & 63;
          word |= ((i6 >> 1) << 20) | ((i6 & 1) << 25);
          uint32_t lanev = uimm ? i6 : static_cast<uint32_t>(imm);
          b = w == 16 ? (lanev & 0xffff) * 0x00010001u : (lanev & 0xff) * 0x01010101u;
        } else {
          word |= 12u << 20;
          if (sc) b = w == 16 ? (v[1] & 0xffff) * 0x00010001u : (v[1] & 0xff) * 0x01010101u;
        }
        gap8emu::Decoded d;
        ASSERT_TRUE(gap8emu::decode(word, &d)) << name;
        ASSERT_EQ(d.enc, e) << name << ": the constructed word decodes as another row";
        uint32_t want = 0;
        ASSERT_TRUE(model(fam, w, v[0], b, v[2], &want));
        uint32_t got = run_one(word, v[0], v[1], v[2]);
        EXPECT_EQ(got, want) << name << " a=" << std::hex << v[0] << " b=" << v[1]
                             << " acc=" << v[2] << " imm=" << std::dec << imm;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 4 * 150);  // the families above: ~190 encodings
}

}  // namespace
