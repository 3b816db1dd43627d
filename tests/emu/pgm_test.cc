// The shared PGM header reader.
#include <gtest/gtest.h>

#include <string>

#include "pgm.h"

namespace {

std::vector<uint8_t> bytes(const std::string& s) {
  return std::vector<uint8_t>(s.begin(), s.end());
}

TEST(Pgm, HeaderWithComments) {
  gap8emu::PgmHeader h;
  ASSERT_TRUE(gap8emu::parse_pgm_header(bytes("P5\n# a comment\n324 244\n255\nxyz"), &h));
  EXPECT_EQ(h.width, 324);
  EXPECT_EQ(h.height, 244);
  EXPECT_EQ(h.maxval, 255);
  EXPECT_EQ(h.raster, 27u);  // after the one whitespace byte that ends the header
}

TEST(Pgm, MalformedHeaders) {
  gap8emu::PgmHeader h;
  EXPECT_FALSE(gap8emu::parse_pgm_header(bytes("P2\n1 1\n255\n"), &h));
  EXPECT_FALSE(gap8emu::parse_pgm_header(bytes("P5\n1 x\n255\n"), &h));
  EXPECT_FALSE(gap8emu::parse_pgm_header(bytes("P5\n1 1\n255"), &h));  // no byte after maxval
}

}  // namespace
