#include "quant/preprocess.h"

#include <gtest/gtest.h>

namespace at::quant {
namespace {

GreyImage image(int w, int h) {
  GreyImage g{w, h, std::vector<uint8_t>(size_t(w * h))};
  for (int i = 0; i < w * h; ++i) g.pixels[size_t(i)] = uint8_t(i);
  return g;
}

TEST(Preprocess, ModelSizedImagesAreUsedAsTheyAre) {
  Preprocess p{6, 5, 1, 2, 1.0 / 255};
  std::vector<uint8_t> out;
  std::string err;
  ASSERT_TRUE(crop_pixels(image(3, 2), p, 3, 2, "a.pgm", &out, &err)) << err;
  EXPECT_EQ(out, image(3, 2).pixels);
}

TEST(Preprocess, FramesAreCropped) {
  Preprocess p{6, 5, 1, 2, 1.0 / 255};
  std::vector<uint8_t> out;
  std::string err;
  ASSERT_TRUE(crop_pixels(image(6, 5), p, 3, 2, "a.pgm", &out, &err)) << err;
  // rows 2 and 3, columns 1..3 of a 6-wide frame
  EXPECT_EQ(out, (std::vector<uint8_t>{13, 14, 15, 19, 20, 21}));
}

TEST(Preprocess, OtherSizesAreRefused) {
  std::vector<uint8_t> out;
  std::string err;
  Preprocess p{6, 5, 1, 2, 1.0 / 255};
  EXPECT_FALSE(crop_pixels(image(4, 4), p, 3, 2, "b.jpg", &out, &err));
  EXPECT_EQ(err, "b.jpg: error: the image is 4x4, the model expects 3x2 (or a 6x5 camera frame)\n");
  Preprocess none;
  EXPECT_FALSE(crop_pixels(image(4, 4), none, 3, 2, "b.jpg", &out, &err));
  EXPECT_EQ(err, "b.jpg: error: the image is 4x4, the model expects 3x2\n");
  Preprocess outside{6, 5, 4, 0, 1.0};  // the crop leaves the frame
  EXPECT_FALSE(crop_pixels(image(6, 5), outside, 3, 2, "c.pgm", &out, &err));
}

TEST(Preprocess, ToReal) {
  const auto v = to_real({0, 51, 255}, 1.0 / 255);
  EXPECT_EQ(v, (std::vector<float>{0.0f, 0.2f, 1.0f}));
}

}  // namespace
}  // namespace at::quant
