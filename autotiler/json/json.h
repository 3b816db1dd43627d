// The JSON documents the autotiler writes (the exploration report, --json output) are
// nlohmann::ordered_json values: keys stay in the order they were set and the text has
// two-space indentation, so the same input gives the same bytes and diffs read well.
//
//   json::Value j;
//   j["graph"] = "dronet";
//   j["fps"] = 12.4321;
//   out << json::dump(j, 4);  // "fps": 12.43
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace at::json {

using Value = nlohmann::ordered_json;

// The document as text, with a final newline. Numbers held as doubles print with `digits`
// significant digits, as printf's "%.<digits>g" prints them, so that a file carries only the
// digits that mean something and does not change with the last bit of a double; -0 prints as
// 0, NaN and infinities as null. Integers print in full. Bytes that are not UTF-8 in strings
// become U+FFFD.
std::string dump(const Value& v, int digits);

}  // namespace at::json
