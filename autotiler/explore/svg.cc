#include "explore/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace at::explore {

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // no -0
  return s;
}

std::string ramp_color(double t) {
  static const double kStops[][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char buf[8];
  int rgb[3];
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<int>(std::lround(kStops[i][c] + f * (kStops[i + 1][c] - kStops[i][c])));
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buf;
}

std::vector<double> nice_ticks(double lo, double hi, int n) {
  std::vector<double> t;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, n);
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::fabs(v) < 1e-12 * step ? 0 : v);
  return t;
}

static std::string P(double v) {
  return fixed(v, 1);
}

Svg::Svg(const std::string& id, int width, int height, const std::string& title) {
  out_ = "<svg id=\"" + id + "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         std::to_string(width) + "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " +
         std::to_string(width) + " " + std::to_string(height) +
         "\" font-family=\"sans-serif\" role=\"img\">\n<title>" + html_escape(title) +
         "</title>\n<rect x=\"0\" y=\"0\" width=\"" + std::to_string(width) + "\" height=\"" +
         std::to_string(height) + "\" fill=\"#ffffff\"/>\n";
}

void Svg::rect(double x, double y, double w, double h, const std::string& fill,
               const std::string& tooltip, const std::string& stroke) {
  out_ += "<rect x=\"" + P(x) + "\" y=\"" + P(y) + "\" width=\"" + P(std::max(0.0, w)) +
          "\" height=\"" + P(std::max(0.0, h)) + "\" fill=\"" + fill + "\" stroke=\"" + stroke +
          "\"";
  if (tooltip.empty()) {
    out_ += "/>\n";
  } else {
    out_ += "><title>" + html_escape(tooltip) + "</title></rect>\n";
  }
}

void Svg::line(double x1, double y1, double x2, double y2, const std::string& stroke, double width,
               bool dashed) {
  out_ += "<line x1=\"" + P(x1) + "\" y1=\"" + P(y1) + "\" x2=\"" + P(x2) + "\" y2=\"" + P(y2) +
          "\" stroke=\"" + stroke + "\" stroke-width=\"" + fixed(width, 1) + "\"" +
          (dashed ? " stroke-dasharray=\"5,4\"" : "") + "/>\n";
}

void Svg::polyline(const std::vector<std::pair<double, double>>& pts, const std::string& stroke,
                   double width, bool dashed) {
  out_ += "<polyline fill=\"none\" stroke=\"" + stroke + "\" stroke-width=\"" + fixed(width, 1) +
          "\"" + (dashed ? " stroke-dasharray=\"5,4\"" : "") + " points=\"";
  for (size_t i = 0; i < pts.size(); ++i)
    out_ += (i ? " " : "") + P(pts[i].first) + "," + P(pts[i].second);
  out_ += "\"/>\n";
}

void Svg::circle(double x, double y, double r, const std::string& fill, const std::string& tooltip,
                 const std::string& stroke) {
  out_ += "<circle cx=\"" + P(x) + "\" cy=\"" + P(y) + "\" r=\"" + P(r) + "\" fill=\"" + fill +
          "\" stroke=\"" + stroke + "\"";
  if (tooltip.empty()) {
    out_ += "/>\n";
  } else {
    out_ += "><title>" + html_escape(tooltip) + "</title></circle>\n";
  }
}

void Svg::text(double x, double y, const std::string& text, int size, const char* anchor,
               const std::string& fill, double rotate) {
  out_ += "<text x=\"" + P(x) + "\" y=\"" + P(y) + "\" font-size=\"" + std::to_string(size) +
          "\" text-anchor=\"" + anchor + "\" fill=\"" + fill + "\"";
  if (rotate != 0) out_ += " transform=\"rotate(" + P(rotate) + " " + P(x) + " " + P(y) + ")\"";
  out_ += ">" + html_escape(text) + "</text>\n";
}

void Svg::axes(const Scale& x, const Scale& y, const std::string& x_label,
               const std::string& y_label, bool x_ticks) {
  const double left = std::min(x.r0, x.r1), right = std::max(x.r0, x.r1);
  const double top = std::min(y.r0, y.r1), bottom = std::max(y.r0, y.r1);
  for (double v : x_ticks ? nice_ticks(x.d0, x.d1, 6) : std::vector<double>()) {
    const double px = x(v);
    line(px, top, px, bottom, "#e4e4e4");
    text(px, bottom + 14, fixed(v, std::fabs(v) < 10 && v != std::floor(v) ? 1 : 0), 10, "middle");
  }
  for (double v : nice_ticks(y.d0, y.d1, 5)) {
    const double py = y(v);
    line(left, py, right, py, "#e4e4e4");
    text(left - 4, py + 3, fixed(v, std::fabs(v) < 10 && v != std::floor(v) ? 1 : 0), 10, "end");
  }
  line(left, bottom, right, bottom, "#444");
  line(left, top, left, bottom, "#444");
  text((left + right) / 2, bottom + 30, x_label, 11, "middle");
  text(left - 38, (top + bottom) / 2, y_label, 11, "middle", "#222", -90);
}

void Svg::legend(double x, double y,
                 const std::vector<std::pair<std::string, std::string>>& items) {
  for (size_t i = 0; i < items.size(); ++i) {
    rect(x, y + 16.0 * i - 9, 10, 10, items[i].second);
    text(x + 14, y + 16.0 * i, items[i].first, 10);
  }
}

std::string Svg::finish() {
  return out_ + "</svg>\n";
}

}  // namespace at::explore
