// The import options of the command line: --frame WxH, --crop X,Y, --pixel-scale S.
#include "front/onnx/import_options.h"

#include <gtest/gtest.h>

namespace at::onnx_in {
namespace {

TEST(OnnxImportOptions, ValidValues) {
  ImportOptions o;
  std::string err;
  ASSERT_TRUE(parse_import_options("324x244", "62,44", "1/255", &o, &err)) << err;
  EXPECT_EQ(o.frame_w, 324);
  EXPECT_EQ(o.frame_h, 244);
  EXPECT_EQ(o.crop_x, 62);
  EXPECT_EQ(o.crop_y, 44);
  EXPECT_DOUBLE_EQ(o.pixel_scale, 1.0 / 255);
  EXPECT_EQ(o.pixel_scale_text, "1/255");
  ImportOptions d;
  ASSERT_TRUE(parse_import_options("", "", "0.00390625", &d, &err)) << err;
  EXPECT_EQ(d.frame_w, 0);
  EXPECT_DOUBLE_EQ(d.pixel_scale, 1.0 / 256);
}

TEST(OnnxImportOptions, BadValuesNameTheOption) {
  ImportOptions o;
  std::string err;
  EXPECT_FALSE(parse_import_options("324x", "", "", &o, &err));
  EXPECT_EQ(err, "--frame: expected WxH with W, H in 1..65535, not '324x'");
  EXPECT_FALSE(parse_import_options("0x10", "", "", &o, &err));
  EXPECT_FALSE(parse_import_options("", "1,2", "", &o, &err));
  EXPECT_EQ(err, "--crop needs --frame");
  EXPECT_FALSE(parse_import_options("10x10", "-1,2", "", &o, &err));
  EXPECT_EQ(err, "--crop: expected X,Y with X, Y in 0..65535, not '-1,2'");
  for (const char* s : {"0", "-1", "1/0", "nan", "1/", "x", "inf"}) {
    EXPECT_FALSE(parse_import_options("", "", s, &o, &err)) << s;
    EXPECT_EQ(err, std::string("--pixel-scale: expected a positive number or a fraction such as "
                               "1/255, not '") +
                       s + "'");
  }
}

}  // namespace
}  // namespace at::onnx_in
