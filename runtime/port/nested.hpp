// The chart as the Openness script rebuilds it in DCC: nested, chart in chart, as the chart files
// have it, not flattened. A view over the flat PortChart (which says what every connector reads)
// and the chart documents (which say where the sub-chart boundaries and their interfaces are).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/diagnostics.hpp"
#include "engine/model.hpp"
#include "runtime/port/port_model.hpp"

namespace fbc::port {

// A statement of a chart's run sequence: one of its blocks or one of its sub-charts.
struct NestedItem {
  bool chart = false;
  int index = -1;  // into PortChart::blocks, or into NestedView::charts
};

// An interface connector of a sub-chart (DccChartInterface), on a pin of one of its own blocks.
struct NestedIface {
  std::string name;  // the sub-chart's interface signal
  bool input = true;
  DataType type = DataType::REAL;
  std::string unit, doc;
  int block = -1, pin = -1;                    // the pin it is made on (PortChart indices)
  std::vector<std::pair<int, int>> more;        // inputs: further pins of the chart it feeds
  // Inputs: what feeds it in the including chart. Kind::Block: a block there; otherwise its value
  // (Default, Constant, Param).
  Source from;
  // With function_blocks, a value passed on through two interfaces. Inputs: the including chart's
  // own input it is bound to (`from` is then what feeds that one, further up). Outputs: the output
  // of sub-chart via_chart it gives on (block, pin stay the block output at the bottom).
  std::string via;
  int via_chart = -1;  // outputs, with function_blocks: the sub-chart whose output `via` this one passes on
};

struct NestedChart {
  std::string name;    // the top chart's name, or the instance name
  std::string path;    // "deml", "deml/load": the chart in the script's tables
  std::string prefix;  // of its blocks' qualified names: "", "load."
  int parent = -1;
  int depth = 0;
  std::vector<NestedItem> sequence;  // run sequence
  std::vector<NestedIface> ifaces;
  SourceLoc loc;                     // of its <subchart> (or <chart>)
};

// Where one input connector of a block takes its value from in the nested chart.
struct Feed {
  enum class Kind { Value, Block, Iface, SubOutput, Published };
  Kind kind = Kind::Value;
  int chart = -1, iface = -1;  // Iface: of the block's own chart; SubOutput: of a sub-chart of it
};

struct NestedView {
  std::vector<NestedChart> charts;      // [0] is the top chart; parents before children
  std::vector<int> chart_of;            // per PortChart block
  std::vector<std::string> local_name;  // per PortChart block: its name in its chart
  std::vector<std::vector<Feed>> feeds;  // per PortChart block, per pin (inputs)
};

// Null when the chart cannot be rebuilt nested (a signal that crosses two chart boundaries, a
// run sequence that interleaves a sub-chart with other blocks); the reasons are errors in d.
// `function_blocks`: the view PLCopen's function blocks can take and Openness cannot: an input of a
// sub-chart may read an output of a sibling sub-chart, and a value may pass on through two
// interfaces (a block of the bench into dyn's input, on into load's).
std::optional<NestedView> make_nested(const PortChart& pc, const ChartDoc& doc, Diagnostics& d, bool function_blocks = false);

}  // namespace fbc::port

namespace fbc::port {

// DCC's generic inputs (X1..Xn of ADD, I1..In of AND): the run of three or more inputs named with
// one prefix and 1, 2, 3, ... of one type. fbchart's blocks have four; DCC's default count is assumed
// to be 2 (no source gives it), so a block using X3 or X4 sets GenericInputsNumber.
inline constexpr int kDccGenericDefault = 2;
struct GenericInputs {
  int first = -1;  // pin index of X1
  int count = 0;   // 0: the type has none
};
GenericInputs generic_inputs(const BlockType& t);
// Pin k's place among them: 1 for X1, ...; 0 for a pin that is no generic input.
inline int generic_index(const GenericInputs& g, std::size_t k) {
  const int i = static_cast<int>(k);
  return g.count && i >= g.first && i < g.first + g.count ? i - g.first + 1 : 0;
}
// How many generic inputs a block needs in DCC: up to its last one that is not at its default,
// at least kDccGenericDefault (0 for a type without generic inputs).
int generic_used(const PortBlock& b);

}  // namespace fbc::port
