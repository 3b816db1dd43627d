// SPI messages, CSV rows, the progress display.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/csv.h"
#include "app/progress.h"
#include "app/spi_message.h"

namespace at::app {
namespace {

TEST(SpiMessage, RoundTrip) {
  uint8_t b[kSpiMessageBytes];
  encode_spi_message({258, -2, 4543, 0x12345678u}, b);
  const std::vector<uint8_t> want = {'D',  'N',  2,    1,    0xfe, 0xff,
                                     0xbf, 0x11, 0x78, 0x56, 0x34, 0x12};
  std::vector<uint8_t> bytes(b, b + kSpiMessageBytes);
  EXPECT_EQ(bytes, want);
  encode_spi_message({259, 193, -6018, 7}, b);
  bytes.insert(bytes.end(), b, b + kSpiMessageBytes);
  std::vector<SpiMessage> m;
  ASSERT_TRUE(decode_spi_messages(bytes, &m));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].seq, 258);
  EXPECT_EQ(m[0].steering, -2);
  EXPECT_EQ(m[0].collision, 4543);
  EXPECT_EQ(m[0].infer, 0x12345678u);
  EXPECT_EQ(m[1].seq, 259);
  EXPECT_EQ(m[1].steering, 193);
  EXPECT_EQ(m[1].collision, -6018);
  EXPECT_EQ(m[1].infer, 7u);
  bytes.pop_back();
  EXPECT_FALSE(decode_spi_messages(bytes, &m));
  bytes.assign(kSpiMessageBytes, 0);
  EXPECT_FALSE(decode_spi_messages(bytes, &m));
}

TEST(Csv, Quoting) {
  std::ostringstream os;
  csv_row(os, {"a", "b,c", "say \"hi\"", ""});
  EXPECT_EQ(os.str(), "a,\"b,c\",\"say \"\"hi\"\"\",\n");
}

TEST(Progress, PlainLinesWhenNotATerminal) {
  std::ostringstream os;
  Progress p(os, false, true, "eval", 20);
  for (int i = 1; i <= 20; ++i) p.update(i);
  p.finish();
  std::string want;
  for (int i = 2; i <= 20; i += 2) want += "eval: " + std::to_string(i) + "/20 frames\n";
  EXPECT_EQ(os.str(), want);
}

TEST(Progress, BarOnATerminal) {
  std::ostringstream os;
  Progress p(os, true, true, "eval", 2);
  p.update(1);
  p.update(2);
  p.finish();
  EXPECT_EQ(os.str(),
            "\reval [###############               ] 1/2"
            "\reval [##############################] 2/2\n");
}

// Shown on a terminal or with --progress, never with --no-progress; captured output (not a
// terminal) has none unless asked for.
TEST(Progress, ShownOnATerminalOrWhenAskedFor) {
  EXPECT_TRUE(show_progress(true, false, false));
  EXPECT_FALSE(show_progress(false, false, false));
  EXPECT_TRUE(show_progress(false, true, false));
  EXPECT_FALSE(show_progress(true, false, true));
  EXPECT_FALSE(show_progress(false, true, true));
  std::ostringstream os;
  Progress p(os, false, true, "calibrate", 2, "runs");
  p.update(2);
  EXPECT_EQ(os.str(), "calibrate: 2/2 runs\n");
}

TEST(Progress, Disabled) {
  std::ostringstream os;
  Progress p(os, true, false, "eval", 2);
  p.update(1);
  p.finish();
  EXPECT_EQ(os.str(), "");
}

}  // namespace
}  // namespace at::app

namespace at::app {
namespace {

TEST(Csv, OpenWritesTheHeaderOrNamesTheFile) {
  OutputFile f;
  std::string err;
  EXPECT_TRUE(open_csv("", {"a"}, &f, &err));  // no file asked for
  EXPECT_FALSE(f.is_open());
  EXPECT_FALSE(open_csv("no_such_dir/x.csv", {"a"}, &f, &err));
  EXPECT_EQ(err, "no_such_dir/x.csv: error: cannot write the file (No such file or directory)\n");
  const std::string path = ::testing::TempDir() + "/open_csv_test.csv";
  OutputFile g;
  ASSERT_TRUE(open_csv(path, {"frame", "x,y"}, &g, &err));
  EXPECT_FALSE(std::ifstream(path)) << "the CSV appears only when complete";
  ASSERT_TRUE(g.commit(&err)) << err;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frame,\"x,y\"");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace at::app
