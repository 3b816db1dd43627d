// report.html in headless Chromium: every chart is laid out with a size (a probe script in a
// copy of the page reports each chart's box) and has ink in a full-page screenshot (each box
// cropped from the PNG). Skips when chromium is not installed (scripts/setup.sh installs it
// with AT_WITH_BROWSER=1, which scripts/test.sh sets); fails instead when CI or
// AT_REQUIRE_BROWSER is set, so CI cannot pass without rendering.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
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

std::string find_chromium() {
  if (const char* env = std::getenv("AT_CHROMIUM")) return env;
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
Image decode_png(const std::string& png) {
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

struct Box {
  double x = 0, y = 0, w = 0, h = 0;
  bool found = false;
};

// The probe's output: "probe-doc HEIGHT" and "probe ID X Y W H" lines in <pre id="probe">.
struct Probe {
  double doc_height = 0;
  std::map<std::string, Box> boxes;
};

Probe parse_probe(const std::string& dom) {
  Probe p;
  const size_t at = dom.find("<pre id=\"probe\">");
  if (at == std::string::npos) return p;
  std::istringstream in(dom.substr(at + 16, dom.find("</pre>", at) - at - 16));
  std::string tag;
  while (in >> tag) {
    if (tag == "probe-doc") {
      in >> p.doc_height;
    } else if (tag == "probe") {
      std::string id;
      Box b;
      in >> id >> b.x >> b.y >> b.w >> b.h;
      b.found = true;
      p.boxes[id] = b;
    }
  }
  return p;
}

std::string probe_script(const std::vector<std::string>& ids) {
  std::string list;
  for (const std::string& id : ids) list += (list.empty() ? "'" : ",'") + id + "'";
  return "<pre id=\"probe\"></pre><script>\n"
         "const out = [];\n"
         "for (const id of [" +
         list +
         "]) {\n"
         "  const e = document.getElementById(id);\n"
         "  if (!e) continue;\n"
         "  const r = e.getBoundingClientRect();\n"
         "  out.push(['probe', id, r.left + scrollX, r.top + scrollY, r.width, r.height]"
         ".join(' '));\n"
         "}\n"
         "out.push('probe-doc ' + document.documentElement.scrollHeight);\n"
         "document.getElementById('probe').textContent = out.join('\\n');\n"
         "</script>\n";
}

class Browser {
 public:
  Browser(std::string chromium, std::string dir) : chromium_(chromium), dir_(dir) {}
  // Runs chromium on a file of dir with extra flags; stdout to out_name. False on failure.
  bool Run(const std::string& page, const std::string& extra, const std::string& out_name) {
    const std::string cmd = chromium_ +
                            " --headless --no-sandbox --disable-gpu --hide-scrollbars"
                            " --force-device-scale-factor=1 --disable-background-networking"
                            " --disable-component-update --disable-sync --no-first-run"
                            " --user-data-dir=" +
                            dir_ + "/profile " + extra + " file://" + dir_ + "/" + page + " >" +
                            dir_ + "/" + out_name + " 2>" + dir_ + "/chromium.log";
    return std::system(cmd.c_str()) == 0;
  }
  std::string Log() const { return test::read_text(dir_ + "/chromium.log"); }

 private:
  std::string chromium_, dir_;
};

void check_renders_every_chart(const Report& r, const std::string& what) {
  const std::string chromium = find_chromium();
  if (chromium.empty()) {
    if (std::getenv("CI") || std::getenv("AT_REQUIRE_BROWSER"))
      FAIL() << "chromium not installed, and CI / AT_REQUIRE_BROWSER says it must be";
    GTEST_SKIP() << "chromium not installed (AT_WITH_BROWSER=1 scripts/setup.sh installs it)";
  }
  char tmpl[] = "/tmp/explore_browser_XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string dir = tmpl;
  std::string err;
  ASSERT_TRUE(write_report(r, dir, &err)) << err;
  const std::string html = test::read_text(dir + "/report.html");
  ASSERT_EQ(html.find("<script"), std::string::npos) << "the report itself has no script";
  // The probe is appended at the end of the body, so it moves nothing above it.
  const size_t end = html.rfind("</body>");
  ASSERT_NE(end, std::string::npos);
  {
    std::ofstream f(dir + "/probe.html", std::ios::binary);
    f << html.substr(0, end) << probe_script(r.chart_ids) << html.substr(end);
  }
  Browser b(chromium, dir);
  const int width = 1280;
  ASSERT_TRUE(b.Run("probe.html", "--window-size=1280,1000 --dump-dom", "dom.html")) << b.Log();
  const Probe probe = parse_probe(test::read_text(dir + "/dom.html"));
  ASSERT_GT(probe.doc_height, 500) << "the probe did not run: " << b.Log();
  const int height = static_cast<int>(probe.doc_height) + 10;

  // The whole page in one screenshot.
  ASSERT_TRUE(b.Run("report.html",
                    "--window-size=" + std::to_string(width) + "," + std::to_string(height) +
                        " --screenshot=" + dir + "/shot.png",
                    "shot.log"))
      << b.Log();
  const std::string png = test::read_text(dir + "/shot.png");
  ASSERT_GT(png.size(), 1000u) << "no screenshot";
  const Image im = decode_png(png);
  EXPECT_EQ(im.width, static_cast<uint32_t>(width));
#ifdef AT_HAVE_ZLIB
  ASSERT_FALSE(im.pixels.empty()) << "the screenshot could not be decoded";
#endif
  for (const std::string& id : r.chart_ids) {
    const auto it = probe.boxes.find(id);
    ASSERT_TRUE(it != probe.boxes.end()) << what << ": chart " << id << " is not in the page";
    const Box& bx = it->second;
    EXPECT_GT(bx.w, 100) << what << ": chart " << id << " has no width";
    EXPECT_GT(bx.h, 100) << what << ": chart " << id << " has no height";
#ifdef AT_HAVE_ZLIB
    // Ink and colours inside the chart's box of the screenshot.
    const uint32_t x0 = static_cast<uint32_t>(std::max(0.0, bx.x));
    const uint32_t y0 = static_cast<uint32_t>(std::max(0.0, bx.y));
    const uint32_t x1 = std::min<uint32_t>(im.width, static_cast<uint32_t>(bx.x + bx.w));
    const uint32_t y1 = std::min<uint32_t>(im.height, static_cast<uint32_t>(bx.y + bx.h));
    ASSERT_TRUE(x1 > x0 && y1 > y0) << what << ": chart " << id << " lies outside the screenshot";
    size_t ink = 0, total = 0;
    std::set<uint32_t> colours;
    for (uint32_t y = y0; y < y1; ++y) {
      for (uint32_t x = x0; x < x1; ++x) {
        const uint8_t* p = &im.pixels[(size_t(y) * im.width + x) * im.channels];
        ++total;
        if (p[0] < 200 || p[1] < 200 || p[2] < 200) ++ink;
        if (colours.size() < 2000) colours.insert((p[0] << 16) | (p[1] << 8) | p[2]);
      }
    }
    const double frac = double(ink) / double(total);
    std::printf("%s %-22s %4.0fx%-4.0f at y %5.0f: %5.1f%% ink, %4zu colours\n", what.c_str(),
                id.c_str(), bx.w, bx.h, bx.y, 100 * frac, colours.size());
    EXPECT_GT(frac, 0.01) << what << ": chart " << id << " is (nearly) blank";
    EXPECT_GT(colours.size(), 10u) << what << ": chart " << id << " has too few colours";
#endif
  }
  std::system(("rm -rf " + dir).c_str());
}

// The tiny fixture has an L2 plan, so every chart kind is present.
TEST(ExploreBrowser, ReportRendersWithEveryChart) {
  ExploreOptions opt = test::default_options();
  opt.min_fps = 10;
  Report r;
  std::string err;
  ASSERT_TRUE(build_report(test::load_fixture("tiny_synthetic.json"), opt, &r, &err)) << err;
  ASSERT_EQ(r.chart_ids.back(), "chart-l2-plan");
  check_renders_every_chart(r, "tiny");
}

// DroNet at the paper's figures, with a frame-rate floor and a power budget.
TEST(ExploreBrowser, DronetReportRendersWithEveryChart) {
  ExploreOptions opt = test::default_options();
  opt.min_fps = 10;
  opt.max_power_mw = 100;
  Report r;
  std::string err;
  ASSERT_TRUE(build_report(test::load_fixture("dronet_paper.json"), opt, &r, &err)) << err;
  check_renders_every_chart(r, "dronet");
}

}  // namespace
}  // namespace at::explore
