// --trace: the Chrome trace-event file is valid JSON, names every core, and shows cores
// busy and waiting (barrier, event) and the DMA transfers; --stats JSON is valid too.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "emu_test_util.h"
#include "emulator.h"

namespace {

// A strict JSON syntax check (RFC 8259 grammar, no extensions): true if `s` is one value.
class JsonCheck {
 public:
  explicit JsonCheck(const std::string& s) : s_(s) {}
  bool ok() {
    ws();
    if (!value()) return false;
    ws();
    return i_ == s_.size();
  }

 private:
  bool value() {
    if (i_ >= s_.size()) return false;
    char c = s_[i_];
    if (c == '{') return object();
    if (c == '[') return array();
    if (c == '"') return string();
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    return word("true") || word("false") || word("null");
  }
  bool object() {
    ++i_;
    ws();
    if (peek('}')) return ++i_, true;
    for (;;) {
      ws();
      if (!string()) return false;
      ws();
      if (!peek(':')) return false;
      ++i_;
      ws();
      if (!value()) return false;
      ws();
      if (peek('}')) return ++i_, true;
      if (!peek(',')) return false;
      ++i_;
    }
  }
  bool array() {
    ++i_;
    ws();
    if (peek(']')) return ++i_, true;
    for (;;) {
      ws();
      if (!value()) return false;
      ws();
      if (peek(']')) return ++i_, true;
      if (!peek(',')) return false;
      ++i_;
    }
  }
  bool string() {
    if (!peek('"')) return false;
    for (++i_; i_ < s_.size(); ++i_) {
      char c = s_[i_];
      if (c == '"') return ++i_, true;
      if (static_cast<unsigned char>(c) < 0x20) return false;
      if (c == '\\') {
        if (++i_ >= s_.size()) return false;
        if (s_[i_] == 'u') {
          for (int k = 0; k < 4; ++k) {
            if (++i_ >= s_.size() || !std::isxdigit(static_cast<unsigned char>(s_[i_])))
              return false;
          }
        } else if (std::string("\"\\/bfnrt").find(s_[i_]) == std::string::npos) {
          return false;
        }
      }
    }
    return false;
  }
  bool number() {
    size_t start = i_;
    if (peek('-')) ++i_;
    if (!digits()) return false;
    if (s_[start + (s_[start] == '-')] == '0' && i_ - start > 1u + (s_[start] == '-'))
      return false;  // no leading zeros
    if (peek('.')) {
      ++i_;
      if (!digits()) return false;
    }
    if (peek('e') || peek('E')) {
      ++i_;
      if (peek('+') || peek('-')) ++i_;
      if (!digits()) return false;
    }
    return true;
  }
  bool digits() {
    size_t start = i_;
    while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
    return i_ > start;
  }
  bool word(const char* w) {
    std::string t(w);
    if (s_.compare(i_, t.size(), t) != 0) return false;
    i_ += t.size();
    return true;
  }
  bool peek(char c) const { return i_ < s_.size() && s_[i_] == c; }
  void ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t'))
      ++i_;
  }
  const std::string& s_;
  size_t i_ = 0;
};

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(EmuTrace, JsonCheckRejectsBrokenDocuments) {
  for (const char* bad : {"", "{", "[1,]", "{\"a\":}", "{\"a\" 1}", "01", "\"x", "[1 2]"})
    EXPECT_FALSE(JsonCheck(bad).ok()) << bad;
  for (const char* good : {"{}", "[]", "{\"a\":[1,-2.5e3,true,null,\"\\u00e9\"]}"})
    EXPECT_TRUE(JsonCheck(good).ok()) << good;
}

TEST(EmuTrace, TimelineOfCoresBarriersAndDma) {
  std::string elf = emutest::guest_elf("timing_cluster");
  if (elf.empty()) GTEST_SKIP() << "timing_cluster.elf not built";
  const std::string path = testing::TempDir() + "emu_trace_test.json";
  gap8emu::EmuConfig cfg;
  cfg.trace_file = path;
  gap8emu::RunResult r = gap8emu::run_elf(elf, cfg);
  ASSERT_EQ(r.exit_code, 0) << r.message;
  const std::string t = slurp(path);
  std::remove(path.c_str());
  ASSERT_TRUE(JsonCheck(t).ok()) << "trace is not valid JSON";
  EXPECT_EQ(t.rfind("{\"displayTimeUnit\":\"ns\",\"traceEvents\":[", 0), 0u);
  for (const char* n : {"cl0", "cl7", "fc", "dma", "regions"})
    EXPECT_NE(t.find("\"name\":\"" + std::string(n) + "\""), std::string::npos) << n;
  EXPECT_NE(t.find("{\"name\":\"busy\",\"ph\":\"X\",\"pid\":0,\"tid\":0,"), std::string::npos);
  EXPECT_NE(t.find("{\"name\":\"busy\",\"ph\":\"X\",\"pid\":0,\"tid\":7,"), std::string::npos);
  EXPECT_NE(t.find("{\"name\":\"barrier_wait\",\"ph\":\"X\""), std::string::npos);
  EXPECT_NE(t.find("{\"name\":\"event_wait\",\"ph\":\"X\""), std::string::npos);
  EXPECT_NE(t.find("{\"name\":\"L2->L1 16384 B\",\"ph\":\"X\",\"pid\":0,\"tid\":20,"),
            std::string::npos);
  EXPECT_NE(t.find("{\"name\":\"L1->L2 16384 B\",\"ph\":\"X\",\"pid\":0,\"tid\":20,"),
            std::string::npos);
  EXPECT_NE(t.find("{\"name\":\"dma_in_256\",\"ph\":\"X\",\"pid\":0,\"tid\":30,"),
            std::string::npos);
  // The same run gives the same file (determinism of the timeline, too).
  gap8emu::RunResult r2 = gap8emu::run_elf(elf, cfg);
  EXPECT_EQ(slurp(path), t);
  std::remove(path.c_str());
  // The statistics document.
  const std::string js = gap8emu::stats_json(r);
  EXPECT_TRUE(JsonCheck(js).ok()) << js.substr(0, 200);
  for (const char* k : {"\"bank_conflict\"", "\"dma_wait\"", "\"barrier_wait\"", "\"l2_access\"",
                        "\"load_use\"", "\"branch\"", "\"regions\"", "\"bank_same\""})
    EXPECT_NE(js.find(k), std::string::npos) << k;
}

}  // namespace
