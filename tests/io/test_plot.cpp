// SVG plots: the legend fits beside its panel however long or many its labels,
// and a sweep's points are marked (issue 17).
#include <catch2/catch.hpp>
#include <regex>
#include <string>

#include "runtime/io/plot.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

plot::Figure one_panel(std::size_t series, const std::string& label) {
  plot::Figure f;
  f.title = "t";
  plot::Panel p{"p", "y", {}, {}, {}, {}};
  for (std::size_t k = 0; k < series; ++k)
    p.series.push_back({label + std::to_string(k), {0, 1, 2}, {0, static_cast<double>(k), 1}, "#000"});
  f.panels.push_back(p);
  return f;
}

// The x of the legend's first label (after its line sample): where the plot area ends, plus 46 px.
double legend_x(const std::string& svg) {
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex(R"re(stroke-width="2"/><text x="([0-9.]+)")re")));
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("plot: the legend takes the room its longest label needs, within 2/5 of the width", "[plot]") {
  const std::string short_svg = plot::render_svg(one_panel(2, "n_r"));
  // 960 px wide, 170 px on the right for short labels: the plot area ends at 960 - 170.
  CHECK(legend_x(short_svg) == Approx(960 - 170 + 46));
  // 40 characters need 52 + 40 x 6.8 + 8 = 332 px.
  const std::string label(39, 'a');
  const std::string long_svg = plot::render_svg(one_panel(2, label));
  CHECK(legend_x(long_svg) == Approx(960 - 332 + 46));
  CHECK_THAT(long_svg, Catch::Contains(">" + label + "0<"));  // whole
  // 200 characters: 2/5 of 960 = 384 px, room for (384 - 60) / 6.8 = 47 characters: cut, whole in its tooltip.
  const std::string huge(199, 'b');
  const std::string huge_svg = plot::render_svg(one_panel(1, huge));
  CHECK(legend_x(huge_svg) == Approx(960 - 384 + 46));
  CHECK_THAT(huge_svg, Catch::Contains(">" + std::string(46, 'b') + "…<title>" + huge + "0</title>"));
  // Code points, not bytes: "ω" is one character (10 of them, 19 bytes, fit in 170 px; 19 would not).
  std::string omegas;
  for (int k = 0; k < 9; ++k) omegas += "ω";
  const std::string greek_svg = plot::render_svg(one_panel(1, omegas));
  CHECK(legend_x(greek_svg) == Approx(960 - 170 + 46));
}

TEST_CASE("plot: a legend lists as many entries as its panel is high, and counts the rest", "[plot]") {
  // A 250 px panel: 250 - 34 - 44 = 172 px, lines 18 px apart from 10 px down: 10 lines.
  std::string svg = plot::render_svg(one_panel(10, "s"));
  CHECK(count_of(svg, "more</text>") == 0);
  CHECK_THAT(svg, Catch::Contains(">s9<"));
  svg = plot::render_svg(one_panel(11, "s"));
  CHECK_THAT(svg, Catch::Contains(">… 2 more</text>"));
  CHECK_THAT(svg, Catch::Contains(">s8<"));
  CHECK(count_of(svg, ">s9<") == 0);
  // A panel made tall enough for 24 entries lists them all.
  plot::Figure f = one_panel(24, "s");
  f.panel_height = plot::panel_height_for(24);
  svg = plot::render_svg(f);
  CHECK(count_of(svg, "more</text>") == 0);
  CHECK_THAT(svg, Catch::Contains(">s23<"));
}

TEST_CASE("plot: marked series get a dot at every point and one in the legend", "[plot]") {
  plot::Figure f = one_panel(2, "s");
  CHECK(count_of(plot::render_svg(f), "<circle") == 0);
  f.panels[0].series[1].markers = true;
  CHECK(count_of(plot::render_svg(f), "<circle") == 3 + 1);
}
