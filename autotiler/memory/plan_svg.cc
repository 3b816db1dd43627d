#include "memory/plan_svg.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace at::mem {

namespace {

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, f);
  vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

std::string xml(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&')
      o += "&amp;";
    else if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

const char* fill(BufferKind k) {
  switch (k) {
    case BufferKind::kInput:
      return "#9e9e9e";
    case BufferKind::kFeatureMap:
      return "#5b8fd6";
    case BufferKind::kWeights:
      return "#f0a04b";
  }
  return "#000000";
}

// Layout constants (pixels).
constexpr double kLeft = 78, kTop = 56, kPlotH = 420, kCol = 52, kRight = 24, kBottom = 120;

}  // namespace

std::string plan_svg(const Graph& g, const MemoryPlan& p) {
  const Plan& pl = p.plan;
  const auto occ = occupancy(p);
  const int steps = int(occ.size());
  const bool stacks = planner_uses_stacks(pl.planner);
  const double peak = double(std::max<int64_t>(pl.peak, 1));
  const double width = kLeft + steps * kCol + kRight;
  const double height = kTop + kPlotH + kBottom;
  auto y_of = [&](int64_t addr) { return kTop + kPlotH - double(addr) / peak * kPlotH; };
  auto x_of = [&](int step) { return kLeft + step * kCol; };

  std::string o;
  o +=
      fmt("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
          "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"10\">\n",
          width, height, width, height);
  o += fmt("<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"#ffffff\"/>\n", width,
           height);
  std::string title =
      fmt("%s L2 plan (%s): peak %lld B (%.1f KB), lower bound %lld B, "
          "efficiency %.1f%%",
          g.name.c_str(), pl.planner.c_str(), (long long)pl.peak, double(pl.peak) / 1024.0,
          (long long)pl.lower_bound, 100.0 * pl.efficiency());
  if (stacks)
    title += fmt("; stack 0 %lld B, stack 1 %lld B", (long long)pl.stack_peak[0],
                 (long long)pl.stack_peak[1]);
  o += fmt("<text x=\"%.0f\" y=\"20\" font-size=\"13\">%s</text>\n", kLeft, xml(title).c_str());
  o += fmt(
      "<text x=\"%.0f\" y=\"38\" fill=\"#555555\"><tspan fill=\"%s\">&#9632;</tspan> "
      "feature maps  <tspan fill=\"%s\">&#9632;</tspan> weights  <tspan fill=\"%s\">"
      "&#9632;</tspan> input  <tspan fill=\"#dddddd\">&#9632;</tspan> freed, still held by a "
      "stack</text>\n",
      kLeft, fill(BufferKind::kFeatureMap), fill(BufferKind::kWeights), fill(BufferKind::kInput));
  // Address axis: ticks every 64 KB (or finer for small plans).
  int64_t tick = 64 * 1024;
  while (tick > 1024 && pl.peak / tick < 4) tick /= 2;
  for (int64_t a = 0; a <= pl.peak; a += tick) {
    o += fmt("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#eeeeee\"/>\n", kLeft,
             y_of(a), x_of(steps), y_of(a));
    o += fmt("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%lld KB</text>\n", kLeft - 6,
             y_of(a) + 3, (long long)(a / 1024));
  }
  // Space held at each step: per stack, from its base to its highest live buffer.
  for (int s = 0; s < steps; ++s)
    for (int k = 0; k < (stacks ? 2 : 1); ++k) {
      const int64_t base = k ? pl.stack_peak[0] : 0;
      if (occ[s][k] <= 0) continue;
      o += fmt("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"#dddddd\"/>\n",
               x_of(s), y_of(base + occ[s][k]), kCol, y_of(base) - y_of(base + occ[s][k]));
    }
  // Buffers.
  for (size_t i = 0; i < p.buffers.size() && i < pl.place.size(); ++i) {
    const Buffer& b = p.buffers[i];
    if (b.size == 0) continue;
    const double x = x_of(b.first) + 1, w = (b.last - b.first + 1) * kCol - 2;
    const double y1 = y_of(pl.place[i].offset + b.size), y0 = y_of(pl.place[i].offset);
    o +=
        fmt("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\" "
            "stroke=\"#333333\" stroke-width=\"0.5\"><title>%s: %lld B at %lld, steps %d-%d"
            "</title></rect>\n",
            x, y1, w, y0 - y1, fill(b.kind), xml(b.name).c_str(), (long long)b.size,
            (long long)pl.place[i].offset, b.first, b.last);
    if (y0 - y1 >= 11 && w >= 30)
      o += fmt("<text x=\"%.1f\" y=\"%.1f\" font-size=\"9\" fill=\"#ffffff\">%s</text>\n", x + 3,
               y1 + 10, xml(b.name.substr(0, size_t(w / 5.2))).c_str());
  }
  if (stacks && pl.stack_peak[1] > 0)
    o +=
        fmt("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#000000\" "
            "stroke-dasharray=\"6,3\"/>\n<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\" "
            "fill=\"#000000\">stack 1</text>\n",
            kLeft, y_of(pl.stack_peak[0]), x_of(steps), y_of(pl.stack_peak[0]), x_of(steps),
            y_of(pl.stack_peak[0]) - 3);
  o +=
      fmt("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
          "stroke=\"#000000\"/>\n",
          kLeft, kTop, steps * kCol, kPlotH);
  // Per step: index, occupancy (KB, per stack), node name.
  for (int s = 0; s < steps; ++s) {
    const double cx = x_of(s) + kCol / 2;
    const double base = kTop + kPlotH;
    o += fmt("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%d</text>\n", cx, base + 13, s);
    const int64_t total = occ[s][0] + (stacks ? occ[s][1] : 0);
    const bool is_peak = total == pl.peak;
    o += fmt("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\"%s>%.1f</text>\n", cx, base + 26,
             is_peak ? " font-weight=\"bold\"" : "", double(total) / 1024.0);
    std::string node = s < int(p.order.size()) && p.order[s] < int(g.nodes.size())
                           ? g.nodes[p.order[s]].name
                           : std::string("-");
    o +=
        fmt("<text transform=\"translate(%.1f,%.1f) rotate(-60)\" text-anchor=\"end\">%s"
            "</text>\n",
            cx + 3, base + 38, xml(node).c_str());
  }
  o += fmt("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">step</text>\n", kLeft - 6,
           kTop + kPlotH + 13);
  o += fmt("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">KB</text>\n", kLeft - 6,
           kTop + kPlotH + 26);
  o += "</svg>\n";
  return o;
}

}  // namespace at::mem
