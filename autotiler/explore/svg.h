// Inline SVG charts for the report: a tiny builder with linear scales, nice ticks, axes and
// a colour ramp. Coordinates are printed with fixed decimals, so output is reproducible.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace at::explore {

std::string html_escape(const std::string& s);
std::string fixed(double v, int decimals);
// Colour for t in [0, 1] on a perceptual ramp (dark blue, teal, green, yellow).
std::string ramp_color(double t);

struct Scale {
  double d0, d1;  // domain
  double r0, r1;  // range (pixels)
  double operator()(double v) const { return r0 + (v - d0) * (r1 - r0) / (d1 - d0); }
};
std::vector<double> nice_ticks(double lo, double hi, int approx_count);

class Svg {
 public:
  Svg(const std::string& id, int width, int height, const std::string& title);
  void rect(double x, double y, double w, double h, const std::string& fill,
            const std::string& tooltip = "", const std::string& stroke = "none");
  void line(double x1, double y1, double x2, double y2, const std::string& stroke, double width = 1,
            bool dashed = false);
  void polyline(const std::vector<std::pair<double, double>>& pts, const std::string& stroke,
                double width = 1.5, bool dashed = false);
  void circle(double x, double y, double r, const std::string& fill,
              const std::string& tooltip = "", const std::string& stroke = "none");
  void text(double x, double y, const std::string& text, int size = 11,
            const char* anchor = "start", const std::string& fill = "#222", double rotate = 0);
  // Axes with ticks, grid lines and labels for a plot area given by the two scales.
  // x_ticks false: categories along x (bars), no numeric ticks.
  void axes(const Scale& x, const Scale& y, const std::string& x_label, const std::string& y_label,
            bool x_ticks = true);
  void legend(double x, double y, const std::vector<std::pair<std::string, std::string>>& items);
  std::string finish();

 private:
  std::string out_;
};

}  // namespace at::explore
