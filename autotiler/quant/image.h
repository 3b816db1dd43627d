// Grey 8-bit images for calibration and inputs: PGM (P5, the emulator's header reader), JPEG
// (libjpeg-turbo) and PNG (libpng), recognised by their first bytes, not by the file name.
// Colour images are converted to grey by the decoder (JPEG: its YCbCr luma; PNG: libpng's
// sRGB weights).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace at::quant {

struct GreyImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // row-major, width * height
};

// Decodes bytes (read from path, named in messages). False with "PATH: error: ..." if the
// bytes are no PGM, JPEG or PNG, or are malformed or truncated.
bool decode_image(const std::vector<uint8_t>& bytes, const std::string& path, GreyImage* img,
                  std::string* err);

// Reads a regular file of at most 64 MB and decodes it.
bool read_image(const std::string& path, GreyImage* img, std::string* err);

// True if the bytes start like one of the formats decode_image reads.
bool looks_like_image(const std::vector<uint8_t>& bytes);

}  // namespace at::quant
