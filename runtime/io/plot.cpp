#include "runtime/io/plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace fbc::plot {

namespace {

constexpr int kLeft = 78, kRight = 170, kTop = 34, kBottom = 44;  // margins around each panel's plot area


std::string label_of(double v, double step) {
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::string s = fmt::format("{:.{}f}", v, std::max(0, decimals));
  if (s == "-0") s = "0";
  return s;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

// Keeps, for every pixel column, the first, min, max and last point: the
// envelope a reader sees, at a size that does not grow with the run.
std::vector<std::pair<double, double>> decimate(const Series& s, double x0, double x1, int columns) {
  std::vector<std::pair<double, double>> pts;
  int col = -1;
  std::size_t first = 0, lo = 0, hi = 0, last = 0;
  auto flush = [&] {
    if (col < 0) return;
    std::vector<std::size_t> idx = {first, lo, hi, last};
    std::sort(idx.begin(), idx.end());
    idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
    for (std::size_t k : idx) pts.emplace_back(s.x[k], s.y[k]);
  };
  for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
    if (s.x[k] < x0 || s.x[k] > x1 || !std::isfinite(s.y[k])) continue;
    const int c = static_cast<int>((s.x[k] - x0) / (x1 - x0) * columns);
    if (c != col) {
      flush();
      col = c;
      first = lo = hi = last = k;
    } else {
      last = k;
      if (s.y[k] < s.y[lo]) lo = k;
      if (s.y[k] > s.y[hi]) hi = k;
    }
  }
  flush();
  return pts;
}

}  // namespace

std::string xml_text(std::string_view s) {
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else if ((u < 0x20 && c != '\n' && c != '\t') || u == 0x7F) out += fmt::format("\\x{:02X}", u);
    else out += c;
  }
  return out;
}

std::vector<double> nice_ticks(double lo, double hi, int n) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, n);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

namespace {

constexpr int kLegendLine = 18;      // px between legend entries
constexpr int kLegendKey = 52;       // px of the line sample and gaps before a label
constexpr double kCharWidth = 6.8;   // px of an average character at font-size 12

std::size_t chars_of(std::string_view s) {  // UTF-8 code points
  std::size_t n = 0;
  for (const char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

// The first `n` code points of `s`.
std::string first_chars(std::string_view s, std::size_t n) {
  std::size_t k = 0, seen = 0;
  for (; k < s.size(); ++k)
    if ((static_cast<unsigned char>(s[k]) & 0xC0) != 0x80 && seen++ == n) break;
  return std::string(s.substr(0, k));
}

}  // namespace

int panel_height_for(std::size_t entries) {
  return kTop + kBottom + 20 + static_cast<int>(entries) * kLegendLine;
}

std::string render_svg(const Figure& f) {
  // The right margin: the legend's longest label, within 2/5 of the width.
  std::size_t longest = 0;
  for (const auto& panel : f.panels) {
    for (const auto& s : panel.series) longest = std::max(longest, chars_of(s.label));
    if (!panel.bands.empty()) longest = std::max(longest, chars_of(panel.band_label));
  }
  const int right = std::clamp(kLegendKey + static_cast<int>(std::ceil(static_cast<double>(longest) * kCharWidth)) + 8,
                               kRight, std::max(kRight, f.width * 2 / 5));
  const auto label_room = static_cast<std::size_t>((right - kLegendKey - 8) / kCharWidth);
  const int header = f.subtitle.empty() ? 36 : 54;
  const int height = header + static_cast<int>(f.panels.size()) * f.panel_height;
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{}\" y=\"22\" font-size=\"16\" font-weight=\"bold\">{}</text>\n",
      f.width, height, f.width, height, kLeft, xml_text(f.title));
  if (!f.subtitle.empty()) out += fmt::format("<text x=\"{}\" y=\"42\" fill=\"#555\">{}</text>\n", kLeft, xml_text(f.subtitle));

  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    const Panel& panel = f.panels[p];
    const double top = header + static_cast<double>(p) * f.panel_height + kTop;
    const double w = f.width - kLeft - right, h = f.panel_height - kTop - kBottom;
    Range xr, yr;
    for (const auto& s : panel.series)
      for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
        if (panel.x_range && (s.x[k] < panel.x_range->first || s.x[k] > panel.x_range->second)) continue;
        xr.add(s.x[k]);
        yr.add(s.y[k]);
      }
    if (panel.x_range) xr = {panel.x_range->first, panel.x_range->second};
    if (xr.empty()) xr = {0, 1};
    if (yr.empty()) yr = {0, 1};
    if (xr.hi <= xr.lo) xr.hi = xr.lo + 1;
    // A run's last row is one sampling step before its end (0 ... 5.999 s of a 6 s run): the axis
    // ends at the tick just beyond, where it lies within 1 % of the range, so the end is labelled.
    if (!panel.x_range) {
      const auto t = nice_ticks(xr.lo, xr.hi, 10);
      if (t.size() >= 2) {
        const double next = t.back() + (t[1] - t[0]);
        if (next > xr.hi && next - xr.hi <= 0.01 * (xr.hi - xr.lo)) xr.hi = next;
      }
    }
    const double pad = (yr.hi - yr.lo) * 0.06 + (yr.hi == yr.lo ? std::max(1.0, std::abs(yr.hi) * 0.1) : 0);
    yr.lo -= pad;
    yr.hi += pad;
    auto X = [&](double x) { return kLeft + (x - xr.lo) / (xr.hi - xr.lo) * w; };
    auto Y = [&](double y) { return top + h - (y - yr.lo) / (yr.hi - yr.lo) * h; };

    out += fmt::format("<g>\n<text x=\"{}\" y=\"{:.1f}\" font-weight=\"bold\">{}</text>\n", kLeft, top - 8,
                       xml_text(panel.title));
    out += fmt::format("<clipPath id=\"clip{}\"><rect x=\"{}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\"/></clipPath>\n",
                       p, kLeft, top, w, h);
    for (const auto& [b0, b1] : panel.bands) {
      const double x0 = std::max(b0, xr.lo), x1 = std::min(b1, xr.hi);
      if (x1 <= x0) continue;
      out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#f4c7c3\"/>\n",
                         X(x0), top, std::max(0.5, X(x1) - X(x0)), h);
    }
    // grid and axes
    const auto xt = nice_ticks(xr.lo, xr.hi, 10), yt = nice_ticks(yr.lo, yr.hi, 6);
    const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
    for (double v : xt)
      out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#e3e3e3\"/>"
                         "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4}</text>\n",
                         X(v), top, top + h, top + h + 16, label_of(v, xstep));
    for (double v : yt)
      out += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#e3e3e3\"/>"
                         "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
                         kLeft, Y(v), kLeft + w, kLeft - 6, Y(v) + 4, label_of(v, ystep));
    out += fmt::format("<rect x=\"{}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#444\"/>\n",
                       kLeft, top, w, h);
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", kLeft + w / 2,
                       top + h + 34, xml_text(f.x_label));
    out += fmt::format("<text transform=\"translate({},{:.1f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
                       18, top + h / 2, xml_text(panel.y_label));
    // data
    for (const auto& s : panel.series) {
      // Dots alone are every point in range (a pixel column's envelope would drop the inside of a cloud).
      std::vector<std::pair<double, double>> pts;
      if (s.joined) pts = decimate(s, xr.lo, xr.hi, static_cast<int>(w));
      else
        for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
          if (s.x[k] >= xr.lo && s.x[k] <= xr.hi && std::isfinite(s.y[k])) pts.emplace_back(s.x[k], s.y[k]);
      if (pts.empty()) continue;
      if (s.joined) {
        out += fmt::format("<polyline clip-path=\"url(#clip{})\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"{} points=\"",
                           p, s.color, s.width, s.dashed ? " stroke-dasharray=\"6,4\"" : "");
        for (const auto& [x, y] : pts) out += fmt::format("{:.1f},{:.1f} ", X(x), Y(y));
        out += "\"/>\n";
      }
      if (s.markers)
        for (const auto& [x, y] : pts)
          out += fmt::format("<circle clip-path=\"url(#clip{})\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"/>\n", p,
                             X(x), Y(y), s.color);
    }
    // legend: as many entries as the panel has lines for, then how many more
    const std::size_t room = static_cast<std::size_t>(std::max(1.0, (h - 10) / kLegendLine + 1));
    const std::size_t shown = panel.series.size() <= room ? panel.series.size() : room - 1;
    double ly = top + 10;
    for (std::size_t k = 0; k < shown; ++k) {
      const Series& s = panel.series[k];
      const bool cut = chars_of(s.label) > label_room;
      const std::string label = cut ? first_chars(s.label, label_room - 1) + "…" : s.label;
      out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"{3}\" "
                         "stroke-width=\"2\"{4}/>",
                         kLeft + w + 12, ly, kLeft + w + 40, s.color, s.dashed ? " stroke-dasharray=\"6,4\"" : "");
      if (s.markers) out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"/>", kLeft + w + 26, ly, s.color);
      out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}{}</text>\n", kLeft + w + 46, ly + 4, xml_text(label),
                         cut ? "<title>" + xml_text(s.label) + "</title>" : std::string());
      ly += kLegendLine;
    }
    if (shown < panel.series.size()) {
      out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#555\">… {} more</text>\n", kLeft + w + 46, ly + 4,
                         panel.series.size() - shown);
      ly += kLegendLine;
    }
    if (!panel.bands.empty() && !panel.band_label.empty())
      out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"28\" height=\"10\" fill=\"#f4c7c3\"/>"
                         "<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n",
                         kLeft + w + 12, ly - 5, kLeft + w + 46, ly + 4, xml_text(panel.band_label));
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace fbc::plot
