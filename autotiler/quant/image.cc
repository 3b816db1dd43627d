#include "quant/image.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>

// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

#include "host_file.h"
#include "pgm.h"

namespace at::quant {
namespace {

constexpr size_t kMaxImageBytes = size_t(64) << 20;
constexpr int64_t kMaxPixels = int64_t(1) << 26;

bool is_pgm(const std::vector<uint8_t>& b) {
  return b.size() >= 3 && b[0] == 'P' && b[1] == '5' &&
         (b[2] == ' ' || b[2] == '\n' || b[2] == '\r' || b[2] == '\t');
}
bool is_jpeg(const std::vector<uint8_t>& b) {
  return b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF;
}
bool is_png(const std::vector<uint8_t>& b) {
  static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  return b.size() >= 8 && std::memcmp(b.data(), sig, 8) == 0;
}

bool fail(std::string* err, const std::string& path, const std::string& what) {
  *err = path + ": error: " + what + "\n";
  return false;
}

bool decode_pgm(const std::vector<uint8_t>& b, const std::string& path, GreyImage* img,
                std::string* err) {
  gap8emu::PgmHeader h;
  if (!gap8emu::parse_pgm_header(b, &h)) return fail(err, path, "malformed PGM header");
  if (h.maxval < 1 || h.maxval > 255)
    return fail(err, path, "PGM maxval " + std::to_string(h.maxval) + ": only 8-bit PGM is read");
  if (h.width < 1 || h.height < 1 || h.width * h.height > kMaxPixels)
    return fail(err, path,
                "PGM size " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                    " is out of range");
  const int64_t n = h.width * h.height;
  if (int64_t(b.size() - h.raster) != n)
    return fail(err, path,
                "the PGM raster has " + std::to_string(b.size() - h.raster) + " bytes, expected " +
                    std::to_string(n));
  for (size_t i = h.raster; i < b.size(); ++i)
    if (b[i] > h.maxval)
      return fail(err, path,
                  "PGM pixel " + std::to_string(i - h.raster) + " is " + std::to_string(b[i]) +
                      ", above maxval " + std::to_string(h.maxval));
  img->width = int(h.width);
  img->height = int(h.height);
  img->pixels.assign(b.begin() + ptrdiff_t(h.raster), b.end());
  return true;
}

// libjpeg reports errors through error_exit, which must not return: it jumps back here.
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpeg_error_exit(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}
// Warnings (level -1: corrupt or truncated data) are counted, not printed.
void jpeg_count_warning(j_common_ptr cinfo, int level) {
  if (level < 0) ++cinfo->err->num_warnings;
}

// Only plain data crosses the setjmp: the vector is sized before it and written through a
// pointer.
bool decode_jpeg(const std::vector<uint8_t>& b, const std::string& path, GreyImage* img,
                 std::string* err) {
  jpeg_decompress_struct cinfo;
  JpegError jerr;
  cinfo.err = jpeg_std_error(&jerr.mgr);
  jerr.mgr.error_exit = jpeg_error_exit;
  jerr.mgr.emit_message = jpeg_count_warning;
  jerr.message[0] = 0;
  if (setjmp(jerr.jump)) {
    jpeg_destroy_decompress(&cinfo);
    img->pixels.clear();
    return fail(err, path, std::string("malformed JPEG: ") + jerr.message);
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, b.data(), static_cast<unsigned long>(b.size()));
  jpeg_read_header(&cinfo, TRUE);
  cinfo.out_color_space = JCS_GRAYSCALE;
  jpeg_start_decompress(&cinfo);
  const int64_t w = cinfo.output_width, h = cinfo.output_height;
  if (w < 1 || h < 1 || w * h > kMaxPixels || cinfo.output_components != 1) {
    jpeg_destroy_decompress(&cinfo);
    return fail(err, path,
                "JPEG size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range");
  }
  img->width = int(w);
  img->height = int(h);
  img->pixels.assign(size_t(w * h), 0);
  uint8_t* base = img->pixels.data();
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = base + size_t(cinfo.output_scanline) * size_t(w);
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  // A truncated file decodes with a warning (libjpeg fills the rest in grey): refuse it.
  const bool truncated = cinfo.err->num_warnings > 0;
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  if (truncated) {
    img->pixels.clear();
    return fail(err, path, "malformed JPEG: corrupt or truncated data");
  }
  return true;
}

bool decode_png(const std::vector<uint8_t>& b, const std::string& path, GreyImage* img,
                std::string* err) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, b.data(), b.size()))
    return fail(err, path, std::string("malformed PNG: ") + image.message);
  image.format = PNG_FORMAT_GRAY;
  const int64_t w = image.width, h = image.height;
  if (w < 1 || h < 1 || w * h > kMaxPixels) {
    png_image_free(&image);
    return fail(err, path,
                "PNG size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range");
  }
  img->width = int(w);
  img->height = int(h);
  img->pixels.assign(size_t(w * h), 0);
  if (!png_image_finish_read(&image, nullptr, img->pixels.data(), png_int_32(w), nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    img->pixels.clear();
    return fail(err, path, "malformed PNG: " + why);
  }
  return true;
}

}  // namespace

bool looks_like_image(const std::vector<uint8_t>& b) {
  return is_pgm(b) || is_jpeg(b) || is_png(b);
}

bool decode_image(const std::vector<uint8_t>& b, const std::string& path, GreyImage* img,
                  std::string* err) {
  if (is_pgm(b)) return decode_pgm(b, path, img, err);
  if (is_jpeg(b)) return decode_jpeg(b, path, img, err);
  if (is_png(b)) return decode_png(b, path, img, err);
  return fail(err, path, "not an image (expected a P5 PGM, JPEG or PNG file)");
}

bool read_image(const std::string& path, GreyImage* img, std::string* err) {
  std::vector<uint8_t> bytes;
  std::string why;
  if (!gap8emu::read_input_file(path, kMaxImageBytes, &bytes, &why)) {
    const std::string reason = why.rfind(path + ": ", 0) == 0 ? why.substr(path.size() + 2) : why;
    return fail(err, path, "cannot read the image (" + reason + ")");
  }
  return decode_image(bytes, path, img, err);
}

}  // namespace at::quant
