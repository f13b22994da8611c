// fbchart sweep: run a chart for every combination of parameter values, in
// parallel, and tabulate and plot summary figures against the parameters.
// fbchart sweep-merge: join the shards of a sweep run on several machines.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>
#include <thread>

#include "engine/compiler.hpp"
#include "engine/native.hpp"
#include "engine/text.hpp"
#include "engine/units.hpp"
#include "runtime/io/csv.hpp"
#include "runtime/cli/chart_args.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/cli/progress.hpp"
#include "runtime/io/manifest.hpp"
#include "runtime/io/output.hpp"
#include "runtime/sim/experiment_report.hpp"
#include "runtime/io/plot.hpp"
#include "runtime/io/provenance.hpp"
#include "runtime/sim/fault_monitor.hpp"
#include "runtime/sim/simulation.hpp"
#include "runtime/sim/sweep.hpp"
#include "runtime/sim/sweep_variants.hpp"
#include "runtime/io/format.hpp"
#include "runtime/io/trace.hpp"

namespace fbc {

namespace {

namespace fs = std::filesystem;

const std::string kCsv = "sweep.csv", kSvg = "sweep.svg", kShard = "shard.txt", kPartial = "sweep.partial.csv",
                  kManifest = "sweep.manifest";
// The line that marks the journal as unfinished ("partial:", not part of the sweep's identity).
constexpr const char* kPartialNote = "partial: the rows of the variants finished so far; the same command with --resume "
                                     "completes the sweep";

struct SweepArgs {
  ChartArgs chart;
  std::vector<std::string> vary;
  std::string variants;             // a CSV table, one variant per row
  std::string duration;             // empty: the experiment's, else 1 s
  std::vector<std::string> trace;   // signals: max, min, rms, final of each
  std::vector<std::string> metric;  // KIND:SIGNAL or KIND:A-B
  unsigned jobs = 0;                // 0: all cores
  std::string shard;                // "i/N"
  std::string out = "out/sweep";
  bool force = false;
  bool native = false;
  bool resume = false;     // continue the interrupted sweep in `out`
  bool quiet = false;      // no progress, no table: the result line and warnings only
  double progress_s = 5;   // between progress lines when stderr is not a terminal
};

// A sweep traces nothing: its plan's sample is the base clock, which plan_run
// takes as it is (unasked, it would choose one to keep a trace small, and say so).
std::string untraced(const CompiledChart& c) { return fmt::format("{}ns", c.base_clock_ns); }

// The table on the terminal up to a screenful; the rest is in the file.
void print_table(const SweepTable& t, const std::string& path, std::ostream& out) {
  // The screen less the command, the header, the result line and the next prompt.
  const std::size_t room = std::max<std::size_t>(screen_lines(), 8) - 4;
  if (t.rows.size() <= room) {
    out << t.aligned();
    return;
  }
  SweepTable first{t.header, t.params, {t.rows.begin(), t.rows.begin() + static_cast<std::ptrdiff_t>(room - 1)}, {}};
  out << first.aligned();
  out << fmt::format("... {} more row(s), all {} in {}\n", t.rows.size() - first.rows.size(), t.rows.size(), path);
}

constexpr const char* kColors[] = {"#1f5fb4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2",
                                   "#17becf"};

// The figures against the first parameter, one panel each, one line per combination of the other
// parameters (a table's variants: one cloud of points); empty cells (a figure a run did not give)
// are left out, and a figure no variant gives has no panel.
std::string plot_table(const SweepTable& t, const std::string& chart) {
  plot::Figure f;
  f.title = fmt::format("sweep of chart '{}': {} variant(s)", chart, t.rows.size());
  if (t.params == 0) return plot::render_svg(f);
  const bool table = std::any_of(t.comments.begin(), t.comments.end(),
                                 [](const std::string& c) { return c.starts_with("sweep variants:"); });
  // A time in s below 1 s (a sampling time) is shown in ms: 1, 2, 4 ms, not 0.0010 ... 0.0040 s.
  double x_scale = 1;
  f.x_label = t.header[1];
  if (f.x_label.ends_with(" [s]") &&
      std::all_of(t.rows.begin(), t.rows.end(), [](const auto& r) { return std::abs(std::strtod(r[1].c_str(), nullptr)) < 1; })) {
    x_scale = 1000;
    f.x_label.replace(f.x_label.size() - 3, 3, "ms]");
  }
  std::vector<std::string> keys;  // the other parameters' values, in order of appearance
  std::map<std::string, std::size_t> key_index;
  std::vector<std::size_t> row_key;
  for (const auto& r : t.rows) {
    std::string key;
    for (std::size_t p = 2; p <= t.params && !table; ++p)
      key += fmt::format("{}{}={}", key.empty() ? "" : ", ", t.header[p], r[p]);
    auto [it, fresh] = key_index.emplace(key, keys.size());
    if (fresh) keys.push_back(key);
    row_key.push_back(it->second);
  }
  // Tall enough to list up to 24 lines; beyond that the legend counts the rest.
  f.panel_height = std::max(f.panel_height, plot::panel_height_for(std::min<std::size_t>(keys.size(), 24)));
  for (std::size_t col = t.params + 1; col < t.header.size(); ++col) {
    if (t.header[col] == "complete") continue;  // the run's status, not a figure
    if (std::all_of(t.rows.begin(), t.rows.end(), [&](const auto& r) { return r[col].empty(); })) continue;
    plot::Panel panel{t.header[col], t.header[col], {}, {}, {}, {}};
    for (std::size_t k = 0; k < keys.size(); ++k) {
      plot::Series se;
      se.label = keys[k].empty() ? t.header[col] : keys[k];
      // Eight colours, then the same dashed: sixteen lines a reader can tell apart.
      se.color = kColors[k % std::size(kColors)];
      se.dashed = k / std::size(kColors) % 2 == 1;
      se.markers = true;  // each point is a run
      se.joined = !table;  // a table's variants are points in no order
      panel.series.push_back(std::move(se));
    }
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (t.rows[r][col].empty()) continue;
      plot::Series& se = panel.series[row_key[r]];
      se.x.push_back(std::strtod(t.rows[r][1].c_str(), nullptr) * x_scale);
      se.y.push_back(std::strtod(t.rows[r][col].c_str(), nullptr));
    }
    f.panels.push_back(std::move(panel));
  }
  return plot::render_svg(f);
}

bool parse_shard(const std::string& s, std::size_t& i, std::size_t& n) {
  const auto slash = s.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t u1 = 0, u2 = 0;
    const std::string a = s.substr(0, slash), b = s.substr(slash + 1);
    i = std::stoul(a, &u1);
    n = std::stoul(b, &u2);
    return u1 == a.size() && u2 == b.size() && n >= 1 && i >= 1 && i <= n && n <= kMaxVariants;
  } catch (const std::exception&) {
    return false;
  }
}

struct ParamValue {
  std::string text;  // as written
  double value = 0;  // as compiled
};

struct Varied {
  std::string name, unit;
  DataType type = DataType::REAL;
  bool structural = false;
  std::vector<ParamValue> values;
};

// The factor that takes a parameter's value into another declaration's unit (the real-load chart's): 1
// where they agree or one has none, nullopt where they measure different things.
std::optional<double> param_factor(const std::string& from, const std::string& to) {
  if (from == to || from.empty() || to.empty()) return 1.0;
  return unit_factor(from, to);
}

int sweep(const SweepArgs& a, std::ostream& out, std::ostream& err) {
  std::string why;
  if (a.vary.empty() == a.variants.empty()) {
    err << (a.vary.empty() ? "error: nothing to sweep: give --vary NAME=v1,v2,... (or NAME=from:to:step), or "
                             "--variants FILE.csv (a variant per row)\n"
                           : "error: --vary and --variants both give the variants; give one of them\n");
    return kExitInvalid;
  }
  // Counted before any value is checked: checking compiles the chart once per value.
  const auto plan = a.variants.empty() ? grid_plan(a.vary, &why) : table_plan(a.variants, &why);
  if (!plan) {
    err << error_line(why, a.variants) << '\n';
    return kExitInvalid;
  }
  const std::vector<VaryParam>& vary = plan->params;
  const std::optional<std::size_t> count = plan->count;
  std::size_t shard_i = 1, shard_n = 1;
  if (!a.shard.empty() && !parse_shard(a.shard, shard_i, shard_n)) {
    err << fmt::format("error: --shard {}: write i/N with 1 <= i <= N, e.g. --shard 2/8\n", a.shard);
    return kExitInvalid;
  }
  const auto base = build_chart(a.chart, err);
  if (!base) return kExitInvalid;

  // Every value of every parameter, checked by compiling it: the same checks
  // and the same value as --set gives.
  std::vector<Varied> varied;
  const std::string option = plan->table ? fmt::format("--variants {}: column", a.variants) : "--vary";
  for (const auto& v : vary) {
    const ParamInfo* p = base->find_param(v.name);
    if (!p) {
      // A sub-chart parameter bound to one of the including chart's is not a parameter of its own.
      const auto& bound = base->bound_params;
      if (const auto b = std::find_if(bound.begin(), bound.end(), [&](auto& x) { return x.first == v.name; });
          b != bound.end()) {
        err << fmt::format("error: {} {}: '{}' is bound to parameter '{}' of the including chart; vary that one\n",
                           option, v.name, v.name, b->second);
        return kExitInvalid;
      }
      std::vector<std::string_view> names;
      for (const auto& q : base->params) names.push_back(q.name);
      const std::string hint = did_you_mean(v.name, names);
      err << fmt::format("error: {} {}: chart '{}' has no parameter '{}'{}\n", option, v.name, base->name, v.name,
                         hint.empty() ? "; fbchart check lists them" : "; " + hint);
      return kExitInvalid;
    }
    if (!p->unread.empty()) {
      err << fmt::format("error: {} {}: parameter '{}' changes nothing: {}\n", option, v.name, v.name, p->unread);
      return kExitInvalid;
    }
    for (const auto& s : a.chart.set)
      if (s.substr(0, s.find('=')) == v.name) {
        err << fmt::format("error: {} {} and --set {} name the same parameter\n", option, v.name, s);
        return kExitInvalid;
      }
    Varied w{v.name, p->unit, p->type, p->structural, {}};
    std::map<std::string, double> checked;  // a table repeats values: each compiled once
    for (const auto& text : v.values) {
      auto at = checked.find(text);
      if (at == checked.end()) {
        ChartArgs one = a.chart;
        one.set.push_back(v.name + "=" + text);
        std::ostringstream diag;
        const auto c = build_chart(one, diag);
        if (!c) {
          err << fmt::format("error: {} {}={}:\n{}", option, v.name, text, diag.str());
          return kExitInvalid;
        }
        at = checked.emplace(text, c->find_param(v.name)->value).first;
      }
      w.values.push_back({text, at->second});
    }
    varied.push_back(std::move(w));
  }

  // The figures: --trace and --metric, else the experiment's summary, else the outputs'.
  std::vector<MetricSpec> specs;
  for (const auto& t : comma_list(a.trace))
    for (auto& m : generic_metrics(t)) specs.push_back(std::move(m));
  for (const auto& t : a.metric) {
    auto m = parse_metric(t, &why);
    if (!m) {
      err << "error: " << why << '\n';
      return kExitInvalid;
    }
    specs.push_back(std::move(*m));
  }
  const bool experiment = specs.empty() && base->experiment;
  if (specs.empty() && !experiment)
    for (const auto& o : base->outputs)
      for (auto& m : generic_metrics(o.name)) specs.push_back(std::move(m));
  if (specs.empty() && !experiment) {
    err << "error: no figures: the chart has no outputs; name signals with --trace or --metric\n";
    return kExitInvalid;
  }
  const auto probe = MetricSet::bind(*base, specs, &why);
  if (!probe) {
    err << "error: " << why << '\n';
    return kExitInvalid;
  }
  std::vector<std::string> watched;  // what plan_run checks and the experiment mode traces
  for (const auto& m : specs)
    for (const std::string* n : {&m.a, &m.b})
      if (!n->empty()) watched.push_back(*n);
  const auto base_plan = plan_run(*base, a.duration, untraced(*base), watched, err);
  if (!base_plan) return kExitInvalid;
  const std::int64_t ticks = base_plan->ticks;
  bool real_ok = true;
  const auto real = experiment ? build_real_chart(a.chart, *base, err, &real_ok) : nullptr;  // as fbchart run
  if (!real_ok) return kExitInvalid;
  // A varied parameter the real-load chart has too is varied there as well, as run's --set reaches it,
  // so the load figures compare like with like; one it has not is said, once.
  std::vector<const ParamInfo*> real_param(varied.size(), nullptr);
  std::vector<double> real_factor(varied.size(), 1.0);
  if (real)
    for (std::size_t p = 0; p < varied.size(); ++p) {
      const ParamInfo* q = real->find_param(varied[p].name);
      const auto f = q ? param_factor(varied[p].unit, q->unit) : std::nullopt;
      if (q && f) {
        real_param[p] = q;
        real_factor[p] = *f;
      } else {
        err << fmt::format("note: {} {}: the real-load chart {} {}, so its run (the load error's reference) keeps "
                           "its own in every variant\n",
                           option, varied[p].name, base->experiment->real,
                           q ? fmt::format("has '{}' in {}, which measures something other than {}", varied[p].name,
                                           q->unit, varied[p].unit)
                             : fmt::format("has no parameter '{}'", varied[p].name));
      }
    }
  std::vector<std::string> columns, units;
  std::vector<DataType> types;
  if (experiment) {
    // Every figure a run may give (one that a variant does not, say saturation_first, leaves its cell empty).
    for (const auto& [name, unit] : ExperimentMeter(*base, ticks, real.get()).names()) {
      columns.push_back(name);
      units.push_back(unit);
      types.push_back(DataType::LREAL);
    }
  } else {
    for (const auto& m : specs) columns.push_back(m.label());
    units = probe->units();
    types = probe->types();
  }

  const std::size_t total = *count;
  std::vector<std::size_t> mine;
  for (std::size_t k = shard_i - 1; k < total; k += shard_n) mine.push_back(k);

  SweepTable table;
  table.params = varied.size();
  table.header.push_back("variant");
  for (const auto& v : varied) table.header.push_back(v.unit.empty() ? v.name : fmt::format("{} [{}]", v.name, v.unit));
  for (std::size_t m = 0; m < columns.size(); ++m)
    table.header.push_back(units[m].empty() ? columns[m] : fmt::format("{} [{}]", columns[m], units[m]));
  table.header.push_back("complete");

  // The sweep's identity heads its tables; a shard's says which shard it is.
  SweepShape shape;
  shape.vary = a.vary;
  shape.variants = plan->identity;
  shape.duration = format_duration(base_plan->duration_ns);
  if (experiment) shape.figures = {"the experiment's summary"};
  for (const auto& m : specs) shape.figures.push_back(m.label());
  if (a.chart.dataflow) shape.options.push_back("--dataflow");
  if (a.chart.strict) shape.options.push_back("--strict");
  const std::vector<std::string> identity = sweep_identity(provenance(*base, a.chart.set), shape);
  table.comments = identity;
  if (shard_n > 1) table.comments.push_back(fmt::format("shard: {}/{} of {} variants", shard_i, shard_n, total));
  const std::string head = comment_head(table.comments);
  const std::string header_line = csv_line(table.header);

  // Finished rows go to the journal as they come, in variant order: a stop keeps them, --resume continues.
  const fs::path partial_path = fs::path(a.out) / kPartial;
  std::error_code ec;
  const bool partial_exists = fs::is_symlink(partial_path, ec) || fs::exists(partial_path, ec);
  if (a.resume && !partial_exists) {
    err << fmt::format("error: --resume: no interrupted sweep in '{}' (no {}){}\n", a.out, kPartial,
                       fs::exists(fs::path(a.out) / kCsv, ec) ? "; its sweep.csv is a finished one" : "");
    return kExitInvalid;
  }
  if (partial_exists && !a.resume && !a.force) {
    err << fmt::format("error: '{}' holds an interrupted sweep; pass --resume to continue it, or --force to start "
                       "anew\n",
                       partial_path.string());
    return kExitInvalid;
  }
  // Both shapes of the folder are one family: a sweep into a folder of a sharded one replaces it whole.
  const auto set = OutputSet::open(a.out, {kManifest, {kCsv, kShard, kSvg, kPartial}}, a.force || a.resume, &why);
  if (!set) {
    err << "error: " << why << '\n';
    return kExitFailure;
  }
  std::unique_ptr<Journal> journal;
  std::size_t resumed = 0;  // rows of mine the journal holds
  std::vector<std::vector<std::string>> rows(mine.size());
  if (a.resume) {
    std::string text;
    journal = Journal::resume(partial_path.string(), &text, &why);
    if (!journal) {
      err << "error: --resume: " << why << '\n';
      return kExitFailure;
    }
    auto done = parse_sweep_csv(text, table.params, partial_path.string(), &why);
    if (!done) {
      err << "error: --resume: " << why << '\n';
      return kExitInvalid;
    }
    std::erase_if(done->comments, [](const std::string& c) { return c.starts_with("partial:"); });
    std::string diff = identity_difference(done->comments, partial_path.string(), table.comments, "this sweep");
    if (diff.empty() && done->header != table.header) diff = "its columns differ from this sweep's";
    if (!diff.empty()) {
      err << fmt::format("error: --resume: {} is of another sweep: {}; run the command that started it, or pass "
                         "--force instead of --resume to start this one anew\n",
                         partial_path.string(), diff);
      return kExitInvalid;
    }
    for (auto& r : done->rows) {
      if (resumed == mine.size() || r.size() != table.header.size() || r[0] != std::to_string(mine[resumed])) {
        err << fmt::format("error: --resume: {}: row {} is not variant {} of this sweep's; the file was changed "
                           "(--force starts the sweep anew)\n",
                           partial_path.string(), resumed + 1, resumed < mine.size() ? mine[resumed] : total);
        return kExitInvalid;
      }
      rows[resumed++] = std::move(r);
    }
  } else {
    journal = Journal::start(partial_path.string(),
                             head + "# " + kPartialNote + "\n" + header_line, a.force, &why);
    if (!journal) {
      err << "error: " << why << '\n';
      return kExitFailure;
    }
  }
  set->keep_in_place(kPartial);
  set_stop_note(fmt::format("the variants finished are kept in {}; the same command with --resume continues the "
                            "sweep",
                            partial_path.string()));

  // One compiled chart per combination of structural values; the others are set on a context. The
  // real-load chart likewise, for the structural values it shares with the chart.
  std::mutex charts_mutex;
  std::map<std::string, std::shared_ptr<const CompiledChart>> charts, real_charts;
  auto compiled_for = [&](const std::vector<std::size_t>& idx, bool twin,
                          std::string* fail) -> std::shared_ptr<const CompiledChart> {
    ChartArgs args = a.chart;
    std::string key;
    for (std::size_t p = 0; p < varied.size(); ++p)
      if (varied[p].structural && (!twin || real_param[p])) {
        args.set.push_back(varied[p].name + "=" + varied[p].values[idx[p]].text);
        key += args.set.back() + "\n";
      }
    if (key.empty()) return twin ? real : base;
    auto& cache = twin ? real_charts : charts;
    {
      std::lock_guard lock(charts_mutex);
      if (auto it = cache.find(key); it != cache.end()) return it->second;
    }
    std::ostringstream diag;
    bool ok = true;
    auto c = twin ? build_real_chart(args, *base, diag, &ok) : build_chart(args, diag);
    if (!c) {
      *fail = diag.str();
      return nullptr;
    }
    std::lock_guard lock(charts_mutex);
    return cache.emplace(key, c).first->second;
  };

  // --native: one library per distinct compiled chart, built by the first variant that needs it.
  // It stores what a variant reads (its metrics, the summary's signals), as run --native stores
  // what its trace reads; the fault watch reads plant outputs, which native code calls, not inlines.
  std::mutex native_mutex;
  std::map<const CompiledChart*, std::shared_ptr<const NativeCode>> natives;
  auto native_for = [&](const Context& ctx, const MetricSet& metrics, const ExperimentMeter* meter) {
    std::lock_guard lock(native_mutex);
    auto& code = natives[&ctx.chart()];
    if (!code) {
      NativeOptions o;
      o.observed = metrics.slots();
      if (meter)
        for (const Slot& s : meter->slots()) o.observed->push_back(s);
      code = build_native(ctx, o);
    }
    return code;
  };

  std::vector<std::string> failures(mine.size());
  std::vector<char> finished(mine.size(), 0);
  std::vector<std::pair<std::size_t, std::string>> notes;  // variants stopped by a numeric fault
  std::mutex journal_mutex;
  std::size_t journaled = resumed;  // rows 0 .. journaled-1 of mine are in the journal
  std::string journal_error;
  std::atomic<std::size_t> next{resumed}, done{resumed};
  std::atomic<bool> failed{false};
  // Row j is finished: it and every finished row after it that was waiting go to the journal, in order.
  auto finish_row = [&](std::size_t j) {
    std::lock_guard lock(journal_mutex);
    finished[j] = 1;
    std::string lines;
    for (; journaled < mine.size() && finished[journaled]; ++journaled)
      lines += csv_line(rows[journaled]);
    if (!lines.empty() && journal_error.empty() && !journal->append(lines, &journal_error)) failed = true;
  };
  auto worker = [&] {
    for (std::size_t j; (j = next++) < mine.size() && !failed;) {
      const std::size_t k = mine[j];
      const auto idx = plan->indices(k);
      std::string fail;
      const auto c = compiled_for(idx, false, &fail);
      auto metrics = c ? MetricSet::bind(*c, specs, &fail) : std::nullopt;
      if (!c || !metrics) {
        failures[j] = fmt::format("variant {}: {}", k, fail);
        failed = true;
        break;
      }
      std::ostringstream plan_err;
      const auto run_plan = plan_run(*c, a.duration, untraced(*c), watched, plan_err);
      if (!run_plan) {
        failures[j] = fmt::format("variant {}: {}", k, plan_err.str());
        failed = true;
        break;
      }
      // As fbchart run: the summary's figures and the fault watch every tick (beside the real load).
      std::optional<ExperimentMeter> meter;
      std::optional<Context> real_ctx;
      if (experiment) {
        const auto rc = real ? compiled_for(idx, true, &fail) : nullptr;
        if (real && !rc) {
          failures[j] = fmt::format("variant {}: the real-load chart: {}", k, fail);
          failed = true;
          break;
        }
        if (rc) {
          real_ctx.emplace(rc);
          for (std::size_t p = 0; p < varied.size(); ++p)
            if (real_param[p] && !varied[p].structural)
              real_ctx->set_param(*rc->find_param(varied[p].name), varied[p].values[idx[p]].value * real_factor[p]);
          real_ctx->reset();
        }
        meter.emplace(*c, ticks, rc.get());
      }
      Context ctx(c);
      if (a.native) {
        try {
          ctx.use_native(native_for(ctx, *metrics, meter ? &*meter : nullptr));
        } catch (const NativeBuildError& e) {
          failures[j] = fmt::format("variant {}: {}", k, e.what());
          failed = true;
          break;
        }
      }
      for (std::size_t p = 0; p < varied.size(); ++p)
        if (!varied[p].structural) ctx.set_param(*c->find_param(varied[p].name), varied[p].values[idx[p]].value);
      ctx.reset();
      const FaultMonitor monitor(*c);
      std::optional<std::string> fault;
      for (std::int64_t t = 0; t < ticks && !fault; ++t) {
        ctx.step();
        metrics->sample(ctx);
        if (meter) {
          if (real_ctx) real_ctx->step();
          meter->after_step(ctx, real_ctx ? &*real_ctx : nullptr, t);
        }
        fault = monitor.check(ctx);
      }
      std::vector<std::string>& row = rows[j];
      row.push_back(std::to_string(k));
      for (std::size_t p = 0; p < varied.size(); ++p)
        row.push_back(format_value(varied[p].values[idx[p]].value, varied[p].type));
      if (experiment) {
        const auto figures = meter->figures();
        for (const auto& name : columns) {
          const SummaryFigure* f = find_figure(figures, name);
          row.push_back(f ? format_value(f->value, DataType::LREAL) : std::string());
        }
      } else {
        const auto values = metrics->values(static_cast<double>(c->base_clock_ns) * 1e-9);
        for (std::size_t m = 0; m < values.size(); ++m) row.push_back(format_value(values[m], types[m]));
      }
      row.push_back(fault ? "0" : "1");
      if (fault) {
        std::lock_guard lock(charts_mutex);
        notes.push_back({k, *fault});
      }
      finish_row(j);
      ++done;
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs =
      std::min<std::size_t>(a.jobs ? a.jobs : cores, std::max<std::size_t>(mine.size() - resumed, 1));
  const auto t0 = std::chrono::steady_clock::now();
  {
    Progress progress(mine.size(), resumed, "variants", a.progress_s, a.quiet, err);
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < jobs; ++t) pool.emplace_back(worker);
    while (done < mine.size() && !failed) {
      progress.update(done);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    for (auto& t : pool) t.join();
    progress.finish(done);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string kept = fmt::format("; the {} variant(s) finished before are kept in {} (--resume continues)",
                                       journaled, partial_path.string());
  if (!journal_error.empty()) {
    err << "error: " << journal_error << kept << '\n';
    return kExitFailure;
  }
  for (const auto& f : failures)
    if (!f.empty()) {
      err << "error: " << (f.back() == '\n' ? f.substr(0, f.size() - 1) : f) << kept << '\n';
      return kExitInvalid;
    }
  table.rows = std::move(rows);

  OutputFiles writes{{kCsv, head + table.csv()}};
  if (shard_n > 1)
    writes.emplace_back(kShard, fmt::format("fbchart sweep shard\nshard {}/{}\nvariants {}\nparams {}\nchart {}\n"
                                            "identity {}\n",
                                            shard_i, shard_n, total, table.params, base->name,
                                            identity_key(identity)));
  else
    writes.emplace_back(kSvg, with_metadata(plot_table(table, base->name), head));
  bool written = true;
  for (const auto& [name, content] : writes) written = written && set->add(name, content, &why);
  if (!written || !set->publish(&why)) {
    err << "error: " << why << kept << '\n';
    return kExitFailure;
  }
  std::sort(notes.begin(), notes.end());
  for (const auto& [k, why_stopped] : notes)
    err << fmt::format("warning: variant {} stopped early: {}; its row has complete = 0\n", k, why_stopped);
  if (!a.quiet) print_table(table, set->path(kCsv), out);
  // The wall time goes to standard error: standard output is the result, the same on every run.
  out << fmt::format("swept chart '{}': {} variant(s){} of {} simulated each{}, {} job(s); wrote {}\n", base->name,
                     mine.size(),
                     shard_n > 1 ? fmt::format(" (shard {}/{} of {})", shard_i, shard_n, total) : std::string(),
                     format_duration(base_plan->duration_ns),
                     resumed ? fmt::format(" ({} of them finished before, in {})", resumed, partial_path.string())
                             : std::string(),
                     jobs,
                     set->path(kCsv) + (shard_n > 1 ? "" : ", " + set->path(kSvg)));
  if (!a.quiet) err << fmt::format("sweep: {:.2f} s wall\n", wall);
  return kExitOk;
}

struct MergeArgs {
  std::vector<std::string> shards;  // shard output folders
  std::string out = "out/sweep";
  bool force = false;
};

int merge(const MergeArgs& a, std::ostream& out, std::ostream& err) {
  std::string why;
  std::vector<SweepTable> tables;
  std::size_t shard_n = 0, total = 0, params = 0;
  std::string chart_name, first_dir;
  std::vector<std::string> first_identity;
  std::vector<bool> seen;
  for (const auto& dir : a.shards) {
    const std::string meta_path = (fs::path(dir) / kShard).string(), csv_path = (fs::path(dir) / kCsv).string();
    // Each file checked against the shard's manifest, so that a shard being published is not merged half old.
    // The shard's manifest read once, both its files checked against it: a shard being published
    // as it is read is not merged half old. A shard without one (written by an fbchart before
    // manifests) is kept apart from others by its identity below.
    const auto set = manifest_for(meta_path);
    const auto meta_text = read_file(meta_path);
    if (const std::string w = set && meta_text ? mismatch(*set, meta_path, *meta_text) : std::string(); !w.empty()) {
      err << "error: " << w << "; nothing merged\n";
      return kExitInvalid;
    }
    std::istringstream meta_in(meta_text.value_or(""));
    std::string line, word;
    std::size_t i = 0, n = 0, k = 0, p = 0;
    bool header = false;
    std::string shard, identity;
    while (std::getline(meta_in, line)) {
      std::istringstream ls(line);
      ls >> word;
      if (word == "fbchart") header = true;
      else if (word == "shard") ls >> shard;
      else if (word == "variants") ls >> k;
      else if (word == "params") ls >> p;
      else if (word == "chart") ls >> chart_name;
      else if (word == "identity") ls >> identity;
    }
    if (!header || !parse_shard(shard, i, n)) {
      err << fmt::format("error: {}: no shard of a sweep here ({} is missing or unreadable)\n", dir, meta_path);
      return kExitInvalid;
    }
    // Read from a file: trusted only within the bounds a sweep can have.
    if (k > kMaxVariants) {
      err << fmt::format("error: {}: {} says {} variants; a sweep has at most {}\n", dir, meta_path, k, kMaxVariants);
      return kExitInvalid;
    }
    if (tables.empty()) {
      shard_n = n, total = k, params = p;
      seen.assign(n, false);
    } else if (n != shard_n || k != total || p != params) {
      err << fmt::format("error: {}: shard {} of a different sweep ({} variants in {} shards; the first has {} in {})\n",
                         dir, shard, k, n, total, shard_n);
      return kExitInvalid;
    }
    if (seen[i - 1]) {
      err << fmt::format("error: {}: shard {} is given twice\n", dir, shard);
      return kExitInvalid;
    }
    seen[i - 1] = true;
    const auto csv_text = read_file(csv_path);
    auto t = csv_text ? parse_sweep_csv(*csv_text, params, csv_path, &why) : std::nullopt;
    if (!csv_text) why = "cannot read " + csv_path;
    if (const std::string w = set && csv_text ? mismatch(*set, csv_path, *csv_text) : std::string(); !w.empty()) {
      t.reset();
      why = w + "; nothing merged";
    }
    if (!t) {
      err << error_line(why, csv_path) << '\n';
      return kExitInvalid;
    }
    // Its identity: the '#' lines of its table, the same in every shard but for the last (which shard),
    // and named by shard.txt (a table from one sweep beside a shard.txt from another is not taken).
    std::vector<std::string> ident = t->comments;
    const std::string shard_line = fmt::format("shard: {}/{} of {} variants", i, n, k);
    if (ident.empty() || ident.back() != shard_line) {
      err << fmt::format("error: {}: its '#' lines do not end with '{}' as shard.txt says{}\n", csv_path, shard_line,
                         ident.empty() ? " (written by an older fbchart? run the shard again)" : "");
      return kExitInvalid;
    }
    ident.pop_back();
    if (identity != identity_key(ident)) {
      err << fmt::format("error: {}: its identity is not the one {} names; the two files are of different sweeps\n",
                         csv_path, meta_path);
      return kExitInvalid;
    }
    if (tables.empty()) {
      first_identity = ident;
      first_dir = dir;
    } else if (const std::string diff = identity_difference(ident, dir, first_identity, first_dir); !diff.empty()) {
      err << fmt::format("error: {}: shard {} is of another sweep than {}: {}\n", dir, shard, first_dir, diff);
      return kExitInvalid;
    }
    // Shard i of n holds variants i-1, i-1+n, ... below the total: exactly so many rows.
    const std::size_t holds = i - 1 < k ? (k - (i - 1) + n - 1) / n : 0;
    if (t->rows.size() != holds) {
      err << fmt::format("error: {}: {} rows; shard {} of a sweep of {} variants holds {}\n", csv_path, t->rows.size(),
                         shard, k, holds);
      return kExitInvalid;
    }
    tables.push_back(std::move(*t));
  }
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) {
      err << fmt::format("error: shard {}/{} is missing\n", i + 1, shard_n);
      return kExitInvalid;
    }
  auto merged = merge_tables(tables, total, &why);
  if (!merged) {
    err << "error: " << why << '\n';
    return kExitInvalid;
  }
  merged->comments = first_identity;  // the plot tells a table's variants from a grid's by it
  const std::string head = comment_head(first_identity);
  const auto set = OutputSet::open(a.out, {kManifest, {kCsv, kShard, kSvg, kPartial}}, a.force, &why);
  if (!set || !set->add(kCsv, head + merged->csv(), &why) ||
      !set->add(kSvg, with_metadata(plot_table(*merged, chart_name), head), &why) || !set->publish(&why)) {
    err << "error: " << why << '\n';
    return kExitFailure;
  }
  print_table(*merged, set->path(kCsv), out);
  out << fmt::format("merged {} shard(s), {} variant(s): wrote {}, {}\n", tables.size(), merged->rows.size(),
                     (fs::path(a.out) / kCsv).string(), (fs::path(a.out) / kSvg).string());
  return kExitOk;
}

const CommandRegistration reg{
    {"sweep", "run a chart for every combination of parameter values; tabulate and plot summary figures", 50,
     [](Options& cmd) {
       auto a = std::make_shared<SweepArgs>();
       add_chart_options(cmd, a->chart);
       cmd.add_option("--vary", a->vary,
                      "NAME=v1,v2,... or NAME=from:to:step (units allowed); several: every combination");
       cmd.add_option("--variants", a->variants,
                      "a CSV table of variants: a header of parameter names ('NAME [unit]' allowed), one row per "
                      "variant (Monte Carlo, designed experiments)");
       cmd.add_option("--duration", a->duration, "simulated time of each variant (default: the experiment's, else 1 s)");
       cmd.add_option("--trace", a->trace, "signals whose max, min, rms and final value are tabulated");
       cmd.add_option("--metric", a->metric,
                      "a figure KIND:SIGNAL or KIND:A-B; KIND: max min mean rms final maxabs time");
       cmd.add_option("--jobs", a->jobs, "variants run in parallel (default: all cores)");
       cmd.add_option("--shard", a->shard, "run only shard i of N: the variants k with k % N == i-1");
       cmd.add_option("-o,--out", a->out, "output folder").capture_default_str();
       cmd.add_flag("--force", a->force, "overwrite existing results in the output folder");
       cmd.add_flag("--native", a->native,
                    "run the variants on native code (fbchart run --native), one build per distinct chart");
       cmd.add_flag("--resume", a->resume,
                    "continue the sweep a stop interrupted in the output folder (its sweep.partial.csv), given the "
                    "same arguments");
       cmd.add_flag("-q,--quiet", a->quiet, "no progress and no table: only the result line, warnings and errors");
       cmd.add_option("--progress", a->progress_s,
                      "seconds between progress lines when standard error is not a terminal (0: none)")
           .capture_default_str();
       return [a] { return sweep(*a, std::cout, std::cerr); };
     }}};

const CommandRegistration merge_reg{
    {"sweep-merge", "join the shards of a sweep (folders of fbchart sweep --shard) into one table and plot", 51,
     [](Options& cmd) {
       auto a = std::make_shared<MergeArgs>();
       cmd.add_option("shards", a->shards, "shard output folders").required();
       cmd.add_option("-o,--out", a->out, "output folder").capture_default_str();
       cmd.add_flag("--force", a->force, "overwrite existing results in the output folder");
       return [a] { return merge(*a, std::cout, std::cerr); };
     }}};

}  // namespace
}  // namespace fbc
