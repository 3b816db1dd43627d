#include "pgm.h"

#include <cctype>

namespace gap8emu {
namespace {

// Netpbm header field: skips whitespace and '#' comments, reads a decimal number.
bool pgm_number(const std::vector<uint8_t>& b, size_t* pos, int64_t* v) {
  size_t p = *pos;
  for (;;) {
    while (p < b.size() && std::isspace(b[p])) ++p;
    if (p < b.size() && b[p] == '#') {
      while (p < b.size() && b[p] != '\n') ++p;
      continue;
    }
    break;
  }
  if (p >= b.size() || !std::isdigit(b[p])) return false;
  int64_t x = 0;
  while (p < b.size() && std::isdigit(b[p]) && x < (int64_t(1) << 40)) x = x * 10 + (b[p++] - '0');
  *v = x;
  *pos = p;
  return true;
}

}  // namespace

bool parse_pgm_header(const std::vector<uint8_t>& b, PgmHeader* h) {
  if (b.size() < 2 || b[0] != 'P' || b[1] != '5') return false;
  size_t pos = 2;
  if (!pgm_number(b, &pos, &h->width) || !pgm_number(b, &pos, &h->height) ||
      !pgm_number(b, &pos, &h->maxval) || pos >= b.size() || !std::isspace(b[pos])) {
    return false;
  }
  h->raster = pos + 1;
  return true;
}

std::string pgm_raster_problem(const std::vector<uint8_t>& b, const PgmHeader& h) {
  const size_t have = b.size() >= h.raster ? b.size() - h.raster : 0;
  if (h.width < 0 || h.height < 0 || int64_t(have) != h.width * h.height)
    return "the PGM raster has " + std::to_string(have) + " bytes, expected " +
           std::to_string(h.width * h.height);
  for (size_t i = h.raster; i < b.size(); ++i)
    if (b[i] > h.maxval)
      return "PGM pixel " + std::to_string(i - h.raster) + " is " + std::to_string(b[i]) +
             ", above maxval " + std::to_string(h.maxval);
  return "";
}

}  // namespace gap8emu
