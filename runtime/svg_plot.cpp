#include "runtime/svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fbc {

namespace {

constexpr double kWidth = 720, kPanelHeight = 300;
constexpr double kLeft = 80, kRight = 170, kTop = 36, kBottom = 52;  // margins of a panel's plot area
constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2",
                                   "#17becf"};

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string tick_label(double v) { return fmt::format("{:.6g}", std::abs(v) < 1e-300 ? 0.0 : v); }

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) t.push_back(v);
  return t;
}

std::string svg_panels(const std::vector<PlotPanel>& panels) {
  const double height = kPanelHeight * static_cast<double>(std::max<std::size_t>(panels.size(), 1));
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      kWidth, height);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const PlotPanel& panel = panels[p];
    const double y0 = kPanelHeight * static_cast<double>(p);
    const double left = kLeft, right = kWidth - kRight, top = y0 + kTop, bottom = y0 + kPanelHeight - kBottom;
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    for (const auto& se : panel.series)
      for (const auto& [x, y] : se.points) {
        if (!std::isfinite(x) || !std::isfinite(y)) continue;
        xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
      }
    if (!std::isfinite(xmin)) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
    if (xmax == xmin) xmin -= 0.5 * std::max(std::abs(xmin), 1.0), xmax += 0.5 * std::max(std::abs(xmax), 1.0);
    if (ymax == ymin) ymin -= 0.5 * std::max(std::abs(ymin), 1.0), ymax += 0.5 * std::max(std::abs(ymax), 1.0);
    const double pad = 0.05 * (ymax - ymin);
    ymin -= pad, ymax += pad;
    auto X = [&](double x) { return left + (x - xmin) / (xmax - xmin) * (right - left); };
    auto Y = [&](double y) { return bottom - (y - ymin) / (ymax - ymin) * (bottom - top); };

    s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"14\" text-anchor=\"middle\">{}</text>\n", (left + right) / 2,
                     y0 + 22, escape(panel.title));
    s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", left, top,
                     right - left, bottom - top);
    for (double t : nice_ticks(xmin, xmax)) {
      s += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\" stroke=\"#ddd\"/>\n", X(t), top, bottom);
      s += fmt::format("<text x=\"{:.2f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", X(t), bottom + 16,
                       tick_label(t));
    }
    for (double t : nice_ticks(ymin, ymax)) {
      s += fmt::format("<line x1=\"{0}\" y1=\"{1:.2f}\" x2=\"{2}\" y2=\"{1:.2f}\" stroke=\"#ddd\"/>\n", left, Y(t), right);
      s += fmt::format("<text x=\"{}\" y=\"{:.2f}\" text-anchor=\"end\">{}</text>\n", left - 6, Y(t) + 4,
                       tick_label(t));
    }
    s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (left + right) / 2, bottom + 38,
                     escape(panel.xlabel));
    s += fmt::format("<text x=\"{0}\" y=\"{1}\" text-anchor=\"middle\" transform=\"rotate(-90 {0} {1})\">{2}</text>\n",
                     18, (top + bottom) / 2, escape(panel.ylabel));
    for (std::size_t k = 0; k < panel.series.size(); ++k) {
      const PlotSeries& se = panel.series[k];
      const char* color = kColors[k % std::size(kColors)];
      std::string pts;
      for (const auto& [x, y] : se.points)
        if (std::isfinite(x) && std::isfinite(y)) pts += fmt::format("{:.2f},{:.2f} ", X(x), Y(y));
      if (!pts.empty()) pts.pop_back();
      s += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\" points=\"{}\"/>\n", color, pts);
      for (const auto& [x, y] : se.points)
        if (std::isfinite(x) && std::isfinite(y))
          s += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>\n", X(x), Y(y), color);
      if (!se.name.empty()) {
        const double ly = top + 14 + 18 * static_cast<double>(k);
        s += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2\"/>\n", right + 10,
                         ly - 4, right + 30, ly - 4, color);
        s += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", right + 36, ly, escape(se.name));
      }
    }
  }
  return s + "</svg>\n";
}

}  // namespace fbc
