// libFuzzer target: the chart loader and compiler on arbitrary text.
//
// Input: one selector byte, then the chart text. 'S' loads the text as a
// sub-chart file (sub.xml) of a fixed wrapper chart, which wires its inputs
// and sets a parameter; anything else loads it as the top chart (sub.xml then
// does not exist; no file is read from or written to the disk). Whatever the
// text, load + compile must return (a chart or errors), never crash or hang.
#include <cstdint>
#include <cstdlib>
#include <optional>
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
  // Files from memory, not the disk: writing sub.xml and removing it for each input cost more than
  // loading it (docs/hardening.md, "Fuzzing").
  const bool sub = data[0] == 'S';
  const fbc::ChartFiles files = [&](const std::string& path) -> std::optional<std::string> {
    if (sub && path == "/fuzz/sub.xml") return std::string(text);
    return std::nullopt;  // every other file="..." finds none: each input stands alone
  };
  if (sub)
    compile_doc(fbc::load_chart_text(kWrapper, "/fuzz/top.xml", d, files), d);
  else
    compile_doc(fbc::load_chart_text(text, "/fuzz/fuzz.xml", d, files), d);
  for (const auto& x : d.all()) (void)x.str();
  return 0;
}
