// The two structural rules of the code base, as scanners of one file's text: the op kind is
// dispatched only by the op table (autotiler/ops/), and peripheral and memory addresses are
// written only in the emulator's address table (runtime/emu/address_map.def). Each scanner
// returns one "file:line: ..." message per violation, so a failing test names where to look.
#pragma once

#include <string>
#include <vector>

namespace at {

// `path` is relative to the source tree, with '/' separators, and only names the file in the
// messages and selects the exemptions. A line may not contain `case OpKind::`, and may name an
// `OpKind::k<Name>` only as the default member initialiser of a struct field in a header
// (`OpKind kind = OpKind::kConv;`), which picks no behaviour.
std::vector<std::string> op_kind_violations(const std::string& path, const std::string& text);

// A hexadecimal literal whose value lies in 0x10000000-0x1FFFFFFF, GAP8's peripheral and memory
// range, is a violation, in code and comments alike. The one exemption is the encoding column
// of an instruction row of runtime/emu/isa.cc (`{"wfi", 0x10500073, ...`): those literals are
// instruction words matched against fetched code, not addresses.
std::vector<std::string> address_violations(const std::string& path, const std::string& text);

}  // namespace at
