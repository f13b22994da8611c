// A small SVG line plot: panels stacked one above the other, each with its
// axes, ticks, and one line (with markers) per series. No dependencies.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fbc {

struct PlotSeries {
  std::string name;                             // legend; empty: no legend
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in this order
};

struct PlotPanel {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
};

std::string svg_panels(const std::vector<PlotPanel>& panels);

// Up to about `target` round tick values covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

}  // namespace fbc
