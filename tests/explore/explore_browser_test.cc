// report.html in headless Chromium: a screenshot that is not blank, and a DOM dump that
// contains every chart's svg id. Skips when chromium is not installed (scripts/setup.sh
// installs it with AT_WITH_BROWSER=1, which scripts/test.sh sets).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifdef AT_HAVE_ZLIB
#include <zlib.h>
#endif

#include "explore/report.h"
#include "explore_test_util.h"

namespace at::explore {
namespace {

std::string FindChromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const std::string cmd = std::string("command -v ") + name + " >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return name;
  }
  return "";
}

uint32_t Be32(const std::string& s, size_t at) {
  return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) |
         (uint32_t(uint8_t(s[at + 2])) << 8) | uint32_t(uint8_t(s[at + 3]));
}

struct Image {
  uint32_t width = 0, height = 0;
  int channels = 0;
  std::vector<uint8_t> pixels;  // empty when it could not be decoded
};

// PNG, 8-bit RGB or RGBA, not interlaced (what Chromium writes).
Image DecodePng(const std::string& png) {
  Image im;
  if (png.size() < 33 || png.compare(1, 3, "PNG") != 0) return im;
  std::string idat;
  int bit_depth = 0, color = 0, interlace = 0;
  for (size_t p = 8; p + 8 <= png.size();) {
    const uint32_t len = Be32(png, p);
    const std::string type = png.substr(p + 4, 4);
    if (p + 12 + len > png.size()) return im;
    if (type == "IHDR") {
      im.width = Be32(png, p + 8);
      im.height = Be32(png, p + 12);
      bit_depth = uint8_t(png[p + 16]);
      color = uint8_t(png[p + 17]);
      interlace = uint8_t(png[p + 20]);
    } else if (type == "IDAT") {
      idat += png.substr(p + 8, len);
    }
    p += 12 + len;
  }
  im.channels = color == 6 ? 4 : color == 2 ? 3 : 0;
  if (bit_depth != 8 || im.channels == 0 || interlace != 0) return im;
#ifdef AT_HAVE_ZLIB
  const size_t stride = size_t(im.width) * im.channels;
  std::vector<uint8_t> raw((stride + 1) * im.height);
  uLongf raw_len = raw.size();
  if (uncompress(raw.data(), &raw_len, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) !=
          Z_OK ||
      raw_len != raw.size())
    return im;
  std::vector<uint8_t> out(stride * im.height);
  const int bpp = im.channels;
  for (uint32_t y = 0; y < im.height; ++y) {
    const uint8_t f = raw[y * (stride + 1)];
    const uint8_t* in = &raw[y * (stride + 1) + 1];
    uint8_t* row = &out[y * stride];
    const uint8_t* up = y ? &out[(y - 1) * stride] : nullptr;
    for (size_t x = 0; x < stride; ++x) {
      const int a = x >= size_t(bpp) ? row[x - bpp] : 0;
      const int b = up ? up[x] : 0;
      const int c = (up && x >= size_t(bpp)) ? up[x - bpp] : 0;
      int v = in[x];
      switch (f) {
        case 0:
          break;
        case 1:
          v += a;
          break;
        case 2:
          v += b;
          break;
        case 3:
          v += (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          v += (pa <= pb && pa <= pc) ? a : pb <= pc ? b : c;
          break;
        }
        default:
          return im;
      }
      row[x] = uint8_t(v);
    }
  }
  im.pixels.swap(out);
#endif
  return im;
}

TEST(ExploreBrowser, ReportRendersWithEveryChart) {
  const std::string chromium = FindChromium();
  if (chromium.empty())
    GTEST_SKIP() << "chromium not installed (AT_WITH_BROWSER=1 scripts/setup.sh installs it)";

  char tmpl[] = "/tmp/explore_browser_XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string dir = tmpl;
  // The tiny fixture has an L2 plan, so every chart kind is present.
  ExploreInput in = test::LoadFixture("tiny_synthetic.json");
  ExploreOptions opt = test::DefaultOptions();
  opt.min_fps = 10;
  Report r;
  std::string err;
  ASSERT_TRUE(BuildReport(in, opt, &r, &err)) << err;
  ASSERT_TRUE(WriteReport(r, dir, &err)) << err;

  const std::string flags =
      " --headless --no-sandbox --disable-gpu --disable-background-networking"
      " --disable-component-update --disable-sync --no-first-run --user-data-dir=" +
      dir + "/profile";
  const std::string url = "file://" + dir + "/report.html";
  const std::string png_path = dir + "/shot.png";
  const std::string shot = chromium + flags + " --window-size=1280,2400 --screenshot=" + png_path +
                           " " + url + " >" + dir + "/shot.log 2>&1";
  ASSERT_EQ(std::system(shot.c_str()), 0) << test::ReadText(dir + "/shot.log");
  const std::string dump =
      chromium + flags + " --dump-dom " + url + " >" + dir + "/dom.html 2>" + dir + "/dom.log";
  ASSERT_EQ(std::system(dump.c_str()), 0) << test::ReadText(dir + "/dom.log");

  const std::string dom = test::ReadText(dir + "/dom.html");
  ASSERT_FALSE(r.chart_ids.empty());
  for (const std::string& id : r.chart_ids)
    EXPECT_NE(dom.find("id=\"" + id + "\""), std::string::npos) << id << " missing in the DOM";

  const std::string png = test::ReadText(png_path);
  ASSERT_GT(png.size(), 1000u) << "no screenshot";
  const Image im = DecodePng(png);
  EXPECT_EQ(im.width, 1280u);
#ifdef AT_HAVE_ZLIB
  ASSERT_FALSE(im.pixels.empty()) << "the screenshot could not be decoded";
  size_t ink = 0;
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 2 < im.pixels.size(); i += im.channels) {
    const uint8_t* p = &im.pixels[i];
    if (p[0] < 200 || p[1] < 200 || p[2] < 200) ++ink;
    if (colours.size() < 5000) colours.insert((p[0] << 16) | (p[1] << 8) | p[2]);
  }
  const double frac = double(ink) / (double(im.width) * im.height);
  std::printf("screenshot %ux%u: %.1f%% non-white pixels, %zu colours\n", im.width, im.height,
              100 * frac, colours.size());
  EXPECT_GT(frac, 0.02) << "the screenshot is (nearly) blank";
  EXPECT_GT(colours.size(), 50u) << "the screenshot has too few colours for charts";
#endif
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace
}  // namespace at::explore
