// libFuzzer target: the chart loader and compiler on arbitrary text.
//
// Input: one selector byte, then the chart text. 'S' loads the text as a
// sub-chart file (sub.xml) of a fixed wrapper chart, which wires its inputs
// and sets a parameter; anything else loads it as the top chart (sub.xml then
// does not exist). Whatever the
// text, load + compile must return (a chart or errors), never crash or hang.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "engine/compiler.hpp"
#include "engine/loader.hpp"

namespace {

const char* kWrapper = R"(<chart name="wrapper" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/><group number="2" sampling="4ms"/></runtimeGroups>
  <parameters><param name="k" value="2"/></parameters>
  <interface><output name="y" from="s.y"/></interface>
  <blocks>
    <block type="ADD" name="src" group="1"><pin name="X1" value="1"/></block>
    <subchart name="s" file="sub.xml" group="1">
      <param name="k" param="k"/>
      <pin name="u" from="src.Y"/>
    </subchart>
  </blocks>
</chart>
)";

const std::filesystem::path& folder() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("fbchart-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

void compile_doc(const std::shared_ptr<const fbc::ChartDoc>& doc, fbc::Diagnostics& d) {
  if (!doc) return;
  fbc::CompileOptions o;
  fbc::compile(*doc, o, d);
  o.dataflow = true;
  o.strict = true;
  fbc::Diagnostics d2;
  fbc::compile(*doc, o, d2);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  fbc::Diagnostics d;
  if (data[0] == 'S') {
    std::ofstream(folder() / "sub.xml", std::ios::binary | std::ios::trunc) << text;
    compile_doc(fbc::load_chart_text(kWrapper, (folder() / "top.xml").string(), d), d);
  } else {
    std::filesystem::remove(folder() / "sub.xml");  // a file="sub.xml" finds none: each input stands alone
    compile_doc(fbc::load_chart_text(text, (folder() / "fuzz.xml").string(), d), d);
  }
  for (const auto& x : d.all()) (void)x.str();
  return 0;
}
