// The structural rules of issue 13's tables, checked on the source tree: no op-kind dispatch
// outside autotiler/ops/, no address literal in the emulator outside address_map.def. The
// scanner tests below show each rule fails on a violation, so the tree tests cannot pass
// vacuously.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "structure_scan.h"

namespace at {
namespace {

namespace fs = std::filesystem;

// The regular files under `dir` (relative to the source tree), as sorted '/'-separated paths
// relative to the source tree.
std::vector<std::string> files_under(const std::string& dir) {
  const fs::path root(AT_SOURCE_DIR);
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), root).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string read_text(const std::string& rel) {
  std::ifstream in(fs::path(AT_SOURCE_DIR) / rel, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& m : v) s += m + "\n";
  return s;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

using Scanner = std::vector<std::string> (*)(const std::string&, const std::string&);

// The violations `scan` finds in the files under `dir` whose path does not start with
// `skip`; `scanned` counts the files read, so a wrong source dir cannot pass unnoticed.
std::vector<std::string> scan_tree(const std::string& dir, const std::string& skip, Scanner scan,
                                   int* scanned) {
  std::vector<std::string> found;
  for (const std::string& f : files_under(dir)) {
    if (starts_with(f, skip)) continue;
    ++*scanned;
    for (const std::string& m : scan(f, read_text(f))) found.push_back(m);
  }
  return found;
}

TEST(Structure, NoOpKindDispatchOutsideTheOpTable) {
  int scanned = 0;
  const auto found = scan_tree("autotiler", "autotiler/ops/", op_kind_violations, &scanned);
  EXPECT_GT(scanned, 100) << "the walk of autotiler/ found too few files";
  EXPECT_TRUE(found.empty()) << "the op kind is dispatched only in autotiler/ops/:\n"
                             << joined(found);
}

TEST(Structure, NoAddressLiteralOutsideTheAddressMap) {
  int scanned = 0;
  const auto found =
      scan_tree("runtime/emu", "runtime/emu/address_map.def", address_violations, &scanned);
  EXPECT_GT(scanned, 40) << "the walk of runtime/emu/ found too few files";
  EXPECT_TRUE(found.empty()) << "addresses are written only in runtime/emu/address_map.def:\n"
                             << joined(found);
}

// The address table itself is what the rule would flag anywhere else.
TEST(Structure, TheAddressMapHoldsTheAddresses) {
  const std::string f = "runtime/emu/address_map.def";
  EXPECT_FALSE(address_violations(f, read_text(f)).empty());
}

// The messages in `found` start with `prefixes`, one each, in order.
void expect_flagged(const std::vector<std::string>& found,
                    const std::vector<std::string>& prefixes) {
  ASSERT_EQ(found.size(), prefixes.size()) << joined(found);
  for (size_t i = 0; i < found.size(); ++i) {
    EXPECT_TRUE(starts_with(found[i], prefixes[i])) << found[i];
  }
}

TEST(StructureScan, OpKindCaseAndComparisonAreFlaggedWithFileAndLine) {
  const std::string text =
      "struct Op {\n"
      "  OpKind kind = OpKind::kConv;  // the body op\n"
      "};\n"
      "int f(const Op& op) {\n"
      "  switch (op.kind) {\n"
      "    case OpKind::kAdd:\n"
      "      return 1;\n"
      "  }\n"
      "  if (op.kind == OpKind::kRelu) return 2;\n"
      "  return 0;\n"
      "}\n";
  expect_flagged(op_kind_violations("autotiler/x/y.h", text),
                 {"autotiler/x/y.h:6: switch", "autotiler/x/y.h:9: op kind named"});
}

TEST(StructureScan, OpKindDefaultOnlyAllowedAsHeaderMember) {
  const std::string line = "  OpKind kind = OpKind::kConv;\n";
  EXPECT_TRUE(op_kind_violations("autotiler/a.h", line).empty());
  EXPECT_TRUE(op_kind_violations("autotiler/a.h", "  OpKind kind{OpKind::kConv};\n").empty());
  EXPECT_EQ(op_kind_violations("autotiler/a.cc", line).size(), 1u);
  EXPECT_EQ(op_kind_violations("autotiler/a.h", "  OpKind k = c ? OpKind::kAdd : x;\n").size(), 1u);
}

TEST(StructureScan, AddressLiteralsInRangeAreFlagged) {
  const std::string text =
      "constexpr uint32_t kBase = 0x1A102000;  // an address\n"
      "uint32_t l2 = 0x1C00'0000u;\n"
      "uint32_t below = 0x0FFFFFFF, above = 0x20000000;\n"
      "bool big = end > 0x100000000ull;\n"
      "uint32_t lead = 0x000000001B000000;\n"
      "int name_0x10000000 = 0;\n";
  expect_flagged(address_violations("runtime/emu/bus.cc", text),
                 {"runtime/emu/bus.cc:1: address literal 0x1A102000 ",
                  "runtime/emu/bus.cc:2: address literal 0x1C00'0000 ",
                  "runtime/emu/bus.cc:5: address literal 0x000000001B000000 "});
}

TEST(StructureScan, OnlyTheIsaRowEncodingIsExempt) {
  const std::string row = "      {\"wfi\", 0x10500073, kAll, 4, F::NONE, OP_WFI},\n";
  EXPECT_TRUE(address_violations("runtime/emu/isa.cc", row).empty());
  EXPECT_EQ(address_violations("runtime/emu/exec.cc", row).size(), 1u);
  EXPECT_EQ(address_violations("runtime/emu/isa.cc", "  if (pc == 0x1C008000) x();\n").size(), 1u);
}

}  // namespace
}  // namespace at
