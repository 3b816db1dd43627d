// The header of a binary greyscale Netpbm file (P5): width, height, maxval and
// where the raster starts. Shared by the emulator's camera and the AutoTiler's inputs
// (library gap8_host_io, runtime/emu/host_io: no dependency of its own).
#ifndef GAP8EMU_PGM_H
#define GAP8EMU_PGM_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gap8emu {

struct PgmHeader {
  int64_t width = 0, height = 0, maxval = 0;
  size_t raster = 0;  // offset of the first pixel
};

// Reads "P5", then width, height and maxval (whitespace and '#' comments between them),
// then the single whitespace byte before the raster. False if the header is malformed;
// the fields are not range-checked.
bool parse_pgm_header(const std::vector<uint8_t>& bytes, PgmHeader* h);

// What is wrong with the raster after a parsed header, or "" when it is exactly
// width x height bytes, none above maxval: "the PGM raster has N bytes, expected M" or
// "PGM pixel I is V, above maxval M". Every reader of frames (the AutoTiler's input, the
// emulator's camera) applies it, so a frame one accepts the others accept.
std::string pgm_raster_problem(const std::vector<uint8_t>& bytes, const PgmHeader& h);

}  // namespace gap8emu

#endif  // GAP8EMU_PGM_H
