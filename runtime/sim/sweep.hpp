// Parameter sweeps: the variants (the cartesian product of --vary lists and
// ranges), the summary figures of one run (metrics over traced signals), and
// the result table, written as CSV and merged from shards.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/compiled_chart.hpp"
#include "engine/context.hpp"

namespace fbc {

// One --vary: a parameter and its values as written ("2ms", "0.5").
struct VaryParam {
  std::string name;
  std::vector<std::string> values;
};

// "Ts=1ms,2ms,4ms" or "k=10:50:10" (from:to:step, both ends included, units allowed: 1ms:4ms:1ms).
std::optional<VaryParam> parse_vary(std::string_view spec, std::string* why);

// Number of variants, and variant k's value index per parameter: the first
// --vary changes slowest, the last fastest (nested loops in the order given).
// nullopt, with why, when the product exceeds kMaxVariants (a typo, or a sweep no machine finishes).
inline constexpr std::size_t kMaxVariants = 10'000'000;
std::optional<std::size_t> variant_count(const std::vector<VaryParam>& vary, std::string* why);
std::vector<std::size_t> variant_indices(const std::vector<VaryParam>& vary, std::size_t k);

// A summary figure of one run, from the signal values after every tick
// (every tick: a signal holds between its group's runs, so these are time averages):
// max, min, mean, rms, final, maxabs of a signal or of a difference a-b, and
// time: how long a signal is nonzero (a BOOL set), in s.
struct MetricSpec {
  enum class Kind { Max, Min, Mean, Rms, Final, MaxAbs, Time };
  Kind kind = Kind::Max;
  std::string a, b;  // signal names; b empty unless a difference
  std::string label() const;  // "maxabs(omega_r-omega_em)"
};

// "maxabs:omega_r-omega_em", "rms:omega_r", "time:dyn.limit.QU".
std::optional<MetricSpec> parse_metric(std::string_view spec, std::string* why);

// max, min, rms and final of one signal.
std::vector<MetricSpec> generic_metrics(const std::string& signal);

// Metrics bound to a compiled chart's signals, accumulated tick by tick.
class MetricSet {
 public:
  // Fails (why) when a signal is not in the chart, or when A and B of a difference have units that
  // measure different things. B is converted to A's unit (a signal without a unit is taken to be
  // in the other's, as compare does).
  static std::optional<MetricSet> bind(const CompiledChart& c, const std::vector<MetricSpec>& specs, std::string* why);

  void reset();
  void sample(const Context& ctx) {
    ++n_;
    for (Acc& m : acc_) {
      const double v = m.b ? ctx.read(m.a->slot) - m.b_factor * ctx.read(m.b->slot) : ctx.read(m.a->slot);
      m.max = v > m.max ? v : m.max;
      m.min = v < m.min ? v : m.min;
      m.sum += v;
      m.sum2 += v * v;
      m.nonzero += v != 0;
      m.last = v;
    }
  }
  std::vector<double> values(double tick_s) const;  // one per spec, after the run
  std::vector<Slot> slots() const;                  // what sample() reads
  std::vector<std::string> units() const;           // one per spec
  // The type a figure is written in: the signal's where the figure is one of its
  // values (max, min, final of a REAL is a REAL), else LREAL (a mean, a difference).
  std::vector<DataType> types() const;

 private:
  struct Acc {
    MetricSpec spec;
    std::optional<SignalInfo> a, b;
    double b_factor = 1;  // B into A's unit (rad/s into rpm: 30/π)
    double max = 0, min = 0, sum = 0, sum2 = 0, last = 0;
    std::uint64_t nonzero = 0;
  };
  std::vector<Acc> acc_;
  std::uint64_t n_ = 0;
};

// The result table: a header, then one row per variant, all as text; the
// first column is the variant index, then `params` parameter columns, then the
// figures. A single run, and the merge of its shards, give the same bytes.
struct SweepTable {
  std::vector<std::string> header;
  std::size_t params = 0;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> comments;  // the '#' lines before it (not written by csv(); read by parse_sweep_csv)

  std::string csv() const;
  std::string aligned() const;  // for the terminal
};

// One CSV line of cells (as SweepTable::csv writes each).
std::string csv_line(const std::vector<std::string>& cells);

std::optional<SweepTable> parse_sweep_csv(std::string_view text, std::size_t params, const std::string& source,
                                          std::string* why);

// What makes two runs one sweep, as the '#' lines its tables start with:
// the provenance lines of its chart (fbchart's version, every chart file and
// its SHA-256, --set, the parameters), then one line per argument that shapes
// its variants or figures (each --vary as given, the simulated time, the
// figures, the options that change how the chart runs). Not --jobs, --native
// or --out: they change how fast, or where, never what.
struct SweepShape {
  std::vector<std::string> vary;     // "Ts=1ms,2ms,4ms" as given
  std::string variants;              // a table's identity line (VariantPlan::identity), else empty
  std::string duration;              // "6 s"
  std::vector<std::string> figures;  // labels, or {"the experiment's summary"}
  std::vector<std::string> options;  // "--dataflow", "--strict"
};
std::vector<std::string> sweep_identity(std::vector<std::string> provenance_lines, const SweepShape& shape);

// Where two sweeps' identities differ, said as "'A' in <a_name>, 'B' in <b_name>"
// for the first line that does; empty when they are the same sweep. A chart
// file's line compares its SHA-256 only: on another machine it may have another path.
std::string identity_difference(const std::vector<std::string>& a, const std::string& a_name,
                                const std::vector<std::string>& b, const std::string& b_name);

// A short name of an identity (a SHA-256 of its lines as compared): two
// identities have the same key exactly when identity_difference finds nothing.
std::string identity_key(const std::vector<std::string>& identity);

// Joins shard tables (same header) into one, rows by variant index; all of
// 0 ... expected-1 must be there exactly once.
std::optional<SweepTable> merge_tables(const std::vector<SweepTable>& shards, std::size_t expected, std::string* why);

}  // namespace fbc
