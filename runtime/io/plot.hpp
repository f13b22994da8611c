// Line plots as SVG: stacked panels sharing the time axis, in the style of a
// paper's figures. Small and dependency-free; deterministic bytes.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fbc::plot {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  bool dashed = false;
  double width = 1.4;
  bool markers = false;  // a dot at every point: values of separate runs (a sweep's), not a signal in time
  bool joined = true;    // a line through the points; false: the dots alone (runs in no order)
};

struct Panel {
  std::string title;
  std::string y_label;
  std::vector<Series> series;
  std::vector<std::pair<double, double>> bands;  // shaded x ranges, e.g. where a limit is hit
  std::string band_label;
  std::optional<std::pair<double, double>> x_range;  // a zoomed panel; default: all data
};

struct Figure {
  std::string title;
  std::string subtitle;
  std::string x_label = "time [s]";
  std::vector<Panel> panels;
  int width = 960;
  int panel_height = 250;
};

// The legend beside each panel takes the room its longest label needs (up to
// 2/5 of the width; a longer label is cut with "…", whole in its tooltip), and as
// many lines as the panel is high; the entries beyond are counted ("… 12 more").
std::string render_svg(const Figure& f);

// The height a panel needs to list `entries` legend lines.
int panel_height_for(std::size_t entries);

// `s` as XML text or attribute value: & < > " escaped; a control character,
// which XML does not allow, as \xNN (newline and tab kept).
std::string xml_text(std::string_view s);

// Round axis steps (1, 2, 5 · 10^n) covering [lo, hi] with about n ticks.
std::vector<double> nice_ticks(double lo, double hi, int n);

}  // namespace fbc::plot
