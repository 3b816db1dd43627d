#include "quant/image.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <jpeglib.h>

namespace at::quant {
namespace {

std::vector<uint8_t> pgm(int w, int h, const std::vector<uint8_t>& px, int maxval = 255) {
  const std::string head = "P5\n# test\n" + std::to_string(w) + " " + std::to_string(h) + "\n" +
                           std::to_string(maxval) + "\n";
  std::vector<uint8_t> b(head.begin(), head.end());
  b.insert(b.end(), px.begin(), px.end());
  return b;
}

std::vector<uint8_t> gradient(int w, int h) {
  std::vector<uint8_t> px(size_t(w * h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) px[size_t(y * w + x)] = uint8_t((x * 7 + y * 3) & 255);
  return px;
}

std::vector<uint8_t> encode_png(int w, int h, const std::vector<uint8_t>& px, bool rgb) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(w);
  image.height = png_uint_32(h);
  image.format = rgb ? PNG_FORMAT_RGB : PNG_FORMAT_GRAY;
  std::vector<uint8_t> src;
  for (uint8_t p : px)
    for (int c = 0; c < (rgb ? 3 : 1); ++c) src.push_back(p);
  png_alloc_size_t size = 0;
  EXPECT_TRUE(png_image_write_to_memory(&image, nullptr, &size, 0, src.data(), 0, nullptr));
  std::vector<uint8_t> out(size);
  EXPECT_TRUE(png_image_write_to_memory(&image, out.data(), &size, 0, src.data(), 0, nullptr));
  out.resize(size);
  return out;
}

std::vector<uint8_t> encode_jpeg(int w, int h, const std::vector<uint8_t>& px) {
  jpeg_compress_struct c;
  jpeg_error_mgr e;
  c.err = jpeg_std_error(&e);
  jpeg_create_compress(&c);
  unsigned char* mem = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &mem, &size);
  c.image_width = JDIMENSION(w);
  c.image_height = JDIMENSION(h);
  c.input_components = 1;
  c.in_color_space = JCS_GRAYSCALE;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 100, TRUE);
  jpeg_start_compress(&c, TRUE);
  while (c.next_scanline < c.image_height) {
    JSAMPROW row = const_cast<uint8_t*>(px.data()) + size_t(c.next_scanline) * size_t(w);
    jpeg_write_scanlines(&c, &row, 1);
  }
  jpeg_finish_compress(&c);
  std::vector<uint8_t> out(mem, mem + size);
  jpeg_destroy_compress(&c);
  std::free(mem);
  return out;
}

TEST(Image, Pgm) {
  const auto px = gradient(5, 3);
  GreyImage img;
  std::string err;
  ASSERT_TRUE(decode_image(pgm(5, 3, px), "a.pgm", &img, &err)) << err;
  EXPECT_EQ(img.width, 5);
  EXPECT_EQ(img.height, 3);
  EXPECT_EQ(img.pixels, px);
}

TEST(Image, PgmErrors) {
  GreyImage img;
  std::string err;
  auto b = pgm(5, 3, gradient(5, 3));
  b.pop_back();
  EXPECT_FALSE(decode_image(b, "a.pgm", &img, &err));
  EXPECT_EQ(err, "a.pgm: error: the PGM raster has 14 bytes, expected 15\n");
  EXPECT_FALSE(decode_image(pgm(2, 1, {1, 200}, 100), "a.pgm", &img, &err));
  EXPECT_EQ(err, "a.pgm: error: PGM pixel 1 is 200, above maxval 100\n");
  EXPECT_FALSE(decode_image(pgm(1, 1, {1, 0}, 65535), "a.pgm", &img, &err));
  EXPECT_EQ(err, "a.pgm: error: PGM maxval 65535: only 8-bit PGM is read\n");
}

TEST(Image, PngGreyIsExact) {
  const auto px = gradient(37, 11);
  GreyImage img;
  std::string err;
  ASSERT_TRUE(decode_image(encode_png(37, 11, px, false), "a.png", &img, &err)) << err;
  EXPECT_EQ(img.width, 37);
  EXPECT_EQ(img.height, 11);
  EXPECT_EQ(img.pixels, px);
}

TEST(Image, PngColourBecomesGrey) {
  const auto px = gradient(8, 8);
  GreyImage img;
  std::string err;
  ASSERT_TRUE(decode_image(encode_png(8, 8, px, true), "a.png", &img, &err)) << err;
  ASSERT_EQ(img.pixels.size(), px.size());
  for (size_t i = 0; i < px.size(); ++i) EXPECT_NEAR(img.pixels[i], px[i], 1) << i;
}

TEST(Image, JpegGrey) {
  const auto px = gradient(40, 24);
  GreyImage img;
  std::string err;
  ASSERT_TRUE(decode_image(encode_jpeg(40, 24, px), "a.jpg", &img, &err)) << err;
  EXPECT_EQ(img.width, 40);
  EXPECT_EQ(img.height, 24);
  ASSERT_EQ(img.pixels.size(), px.size());
  // Quality 100 of a smooth gradient (the x step wraps at 256 once: skip that edge).
  int far = 0;
  for (size_t i = 0; i < px.size(); ++i) far += std::abs(int(img.pixels[i]) - int(px[i])) > 4;
  EXPECT_LT(far, 40);
}

TEST(Image, TruncatedAndCorruptFilesAreRefused) {
  GreyImage img;
  std::string err;
  auto j = encode_jpeg(40, 24, gradient(40, 24));
  j.resize(j.size() / 2);
  EXPECT_FALSE(decode_image(j, "t.jpg", &img, &err));
  EXPECT_EQ(err.rfind("t.jpg: error: malformed JPEG", 0), 0u) << err;
  j.resize(4);
  EXPECT_FALSE(decode_image(j, "t.jpg", &img, &err));
  EXPECT_EQ(err.rfind("t.jpg: error: malformed JPEG", 0), 0u) << err;
  auto p = encode_png(37, 11, gradient(37, 11), false);
  p.resize(p.size() - 20);
  EXPECT_FALSE(decode_image(p, "t.png", &img, &err));
  EXPECT_EQ(err.rfind("t.png: error: malformed PNG", 0), 0u) << err;
  p.resize(12);
  EXPECT_FALSE(decode_image(p, "t.png", &img, &err));
  EXPECT_EQ(err.rfind("t.png: error: malformed PNG", 0), 0u) << err;
  const std::vector<uint8_t> text = {'h', 'e', 'l', 'l', 'o'};
  EXPECT_FALSE(looks_like_image(text));
  EXPECT_FALSE(decode_image(text, "x.jpg", &img, &err));
  EXPECT_EQ(err, "x.jpg: error: not an image (expected a P5 PGM, JPEG or PNG file)\n");
  EXPECT_FALSE(decode_image({}, "empty.png", &img, &err));
}

TEST(Image, ReadImageNamesTheFile) {
  GreyImage img;
  std::string err;
  EXPECT_FALSE(read_image("no/such/file.jpg", &img, &err));
  EXPECT_EQ(err.rfind("no/such/file.jpg: error: cannot read the image", 0), 0u) << err;
  const auto dir = std::filesystem::temp_directory_path();
  EXPECT_FALSE(read_image(dir.string(), &img, &err));
  const std::string f = (dir / "at_quant_image_test.png").string();
  {
    const auto b = encode_png(3, 2, {1, 2, 3, 4, 5, 6}, false);
    std::ofstream(f, std::ios::binary)
        .write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
  }
  ASSERT_TRUE(read_image(f, &img, &err)) << err;
  EXPECT_EQ(img.pixels, (std::vector<uint8_t>{1, 2, 3, 4, 5, 6}));
  std::filesystem::remove(f);
}

TEST(Image, CalibrationSetOfPulpDronetV2) {
  const std::filesystem::path dir = std::string(AT_SHARED_DIR) + "/pulp-dronet-v2/calibration";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no ../shared/pulp-dronet-v2 data";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".jpg") continue;
    GreyImage img;
    std::string err;
    ASSERT_TRUE(read_image(e.path().string(), &img, &err)) << err;
    EXPECT_EQ(img.width, 200);
    EXPECT_EQ(img.height, 200);
    ++n;
  }
  EXPECT_EQ(n, 49);
}

}  // namespace
}  // namespace at::quant
