#include "runtime/sim/experiment_report.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "engine/units.hpp"
#include "runtime/io/format.hpp"

namespace fbc {

namespace {

const char* kBlue = "#1f5fb4";
const char* kRed = "#d62728";
const char* kGray = "#555555";

}  // namespace

Sinusoid fit_sinusoid(const std::vector<double>& t, const std::vector<double>& y, double omega, double t0, double t1) {
  std::vector<std::size_t> idx;
  for (std::size_t k = 0; k < t.size() && k < y.size(); ++k)
    if (t[k] >= t0 && t[k] <= t1) idx.push_back(k);
  if (idx.size() < 3) return {};
  Eigen::MatrixXd a(static_cast<Eigen::Index>(idx.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(idx.size()));
  for (std::size_t r = 0; r < idx.size(); ++r) {
    const auto i = static_cast<Eigen::Index>(r);
    a(i, 0) = std::sin(omega * t[idx[r]]);
    a(i, 1) = std::cos(omega * t[idx[r]]);
    a(i, 2) = 1;
    b(i) = y[idx[r]];
  }
  const Eigen::Vector3d p = a.colPivHouseholderQr().solve(b);
  // a·sin + b·cos = A·sin(ωt + φ) with A = √(a² + b²), φ = atan2(b, a)
  return {std::hypot(p(0), p(1)), std::atan2(p(1), p(0))};
}

namespace {

// A role's signal in c, scaled into `unit` (rpm, N·m) when its own unit converts; unbound when absent.
auto bind_role(const CompiledChart& c, const std::string& name, std::string_view unit) {
  struct R {
    std::optional<Slot> slot;
    double scale = 1;
  } r;
  if (name.empty()) return r;
  const auto s = c.find_signal(name);
  if (!s) return r;
  r.slot = s->slot;
  std::string why;
  if (!unit.empty() && !s->unit.empty() && s->unit != unit)
    if (const auto f = convert_to(Quantity{1.0, s->unit}, unit, &why)) r.scale = *f;
  return r;
}

}  // namespace

ExperimentMeter::ExperimentMeter(const CompiledChart& c, std::int64_t ticks, const CompiledChart* real)
    : x_(c.experiment.value_or(ExperimentSpec{})),
      base_ns_(c.base_clock_ns),
      base_s_(static_cast<double>(c.base_clock_ns) * 1e-9),
      step_(c, ticks) {
  auto role = [&](const CompiledChart& of, const std::string& name, std::string_view unit) {
    const auto r = bind_role(of, name, unit);
    return Role{r.slot, r.scale};
  };
  ref_ = role(c, x_.speed_ref, "rpm");
  actual_ = role(c, x_.speed_actual, "rpm");
  emulated_ = role(c, x_.speed_emulated, "rpm");
  dut_ = role(c, x_.torque_dut, "N·m");
  dyno_ = role(c, x_.torque_dyno, "N·m");
  saturated_ = role(c, x_.saturated, "");
  if (real) {
    real_actual_ = role(*real, x_.speed_actual, "rpm");
    real_dut_ = role(*real, x_.torque_dut, "N·m");
  }
  // The chart's instants: the ticks of the group whose block writes ωem.
  if (emulated_.slot)
    if (const auto w = c.writer_of(*emulated_.slot))
      chart_period_ = c.groups[static_cast<std::size_t>(c.blocks[w->first].group)].period_ticks;
  if (x_.frequency_hz) {
    omega_ = 2 * std::numbers::pi * *x_.frequency_hz;
    const std::int64_t last = ticks > 0 ? ticks - 1 : 0;
    fit_from_ = x_.detail_from_ns ? *x_.detail_from_ns / c.base_clock_ns : last / 2;
  }
}

void ExperimentMeter::after_step(const Context& ctx, const Context* real, std::int64_t k) {
  // Called tick after tick from 0: the next instant is kept, not found by a division per tick.
  const bool chart_instant = k == next_instant_;
  if (chart_instant) next_instant_ += chart_period_;
  if (actual_.slot) {
    const double wr = actual_.read(ctx);
    if (emulated_.slot && chart_instant) {
      const double wem = emulated_.read(ctx);
      chart_.add(wr - wem);
      if (omega_ > 0 && k >= fit_from_) {
        const double t = static_cast<double>(k) * base_s_;
        const double row[3] = {std::sin(omega_ * t), std::cos(omega_ * t), 1};
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) ata_[i][j] += row[i] * row[j];
          atr_[i] += row[i] * wr;
          ate_[i] += row[i] * wem;
        }
      }
    }
    if (ref_.slot) reference_.add(ref_.read(ctx) - wr);
    if (real && real_actual_.slot) load_.add(wr - real_actual_.read(*real));
  }
  if (real && dut_.slot && real_dut_.slot) load_torque_.add(dut_.read(ctx) - real_dut_.read(*real));
  for (auto [role, peak] : {std::pair{&dut_, &dut_peak_}, std::pair{&dyno_, &dyno_peak_}})
    if (role->slot)
      if (const double v = std::abs(role->read(ctx)); v > peak->value) *peak = {v, k};
  if (saturated_.slot && ctx.read(*saturated_.slot) != 0) {
    ++saturated_ticks_;
    if (!first_saturated_) first_saturated_ = k;
  }
  step_.after_step(ctx, k);
}

std::vector<std::pair<std::string, std::string>> ExperimentMeter::names() const {
  std::vector<std::pair<std::string, std::string>> n;
  auto add = [&](bool when, std::initializer_list<std::pair<const char*, const char*>> figs) {
    if (when)
      for (const auto& [name, unit] : figs) n.emplace_back(name, unit);
  };
  add(actual_.slot && emulated_.slot, {{"chart_error_max", "rpm"}, {"chart_error_rms", "rpm"}});
  add(actual_.slot && real_actual_.slot, {{"load_error_max", "rpm"}, {"load_error_rms", "rpm"}});
  add(dut_.slot && real_dut_.slot, {{"load_torque_error_max", "N·m"}, {"load_torque_error_rms", "N·m"}});
  add(actual_.slot && ref_.slot, {{"reference_error_max", "rpm"}});
  add(dut_.slot.has_value(), {{"dut_torque_peak", "N·m"}, {"dut_torque_peak_time", "s"}});
  add(dyno_.slot.has_value(), {{"dyno_torque_peak", "N·m"}, {"dyno_torque_peak_time", "s"}});
  add(saturated_.slot.has_value(), {{"saturation_time", "s"}, {"saturation_first", "s"}});
  add(omega_ > 0 && actual_.slot && emulated_.slot,
      {{"tracking_gain", ""}, {"tracking_phase", "deg"}, {"emulated_amplitude", "rpm"}});
  step_.append_names(n);
  return n;
}

std::vector<Slot> ExperimentMeter::slots() const {
  std::vector<Slot> out;
  for (const Role* r : {&ref_, &actual_, &emulated_, &dut_, &dyno_, &saturated_})
    if (r->slot) out.push_back(*r->slot);
  step_.append_slots(out);
  return out;
}

std::vector<SummaryFigure> ExperimentMeter::figures() const {
  std::vector<SummaryFigure> f;
  const std::string every = fmt::format("every {} tick", format_duration(base_ns_));
  if (actual_.slot && emulated_.slot) {
    const std::string when =
        fmt::format("at the chart's sampling instants (every {})", format_duration(chart_period_ * base_ns_));
    f.push_back({"chart_error_max", chart_.max, "rpm", "max |ωr − ωem| " + when + ": the error the chart sees"});
    f.push_back({"chart_error_rms", chart_.rms(), "rpm", "RMS of ωr − ωem " + when});
  }
  if (load_.n) {
    f.push_back({"load_error_max", load_.max, "rpm",
                 "max |ωr − ωr on the real load| (" + x_.real + "), " + every + ": the error against the load itself"});
    f.push_back({"load_error_rms", load_.rms(), "rpm", "RMS of ωr − ωr on the real load"});
  }
  if (load_torque_.n) {
    f.push_back({"load_torque_error_max", load_torque_.max, "N·m", "max |DUT torque − DUT torque on the real load|"});
    f.push_back({"load_torque_error_rms", load_torque_.rms(), "N·m", "RMS of that difference"});
  }
  if (reference_.n) f.push_back({"reference_error_max", reference_.max, "rpm", "max |speed reference − ωr|, " + every});
  for (const auto& [role, peak, name, doc] : {std::tuple{&dut_, &dut_peak_, "dut_torque", "DUT"},
                                              std::tuple{&dyno_, &dyno_peak_, "dyno_torque", "dynamometer"}}) {
    if (!role->slot) continue;
    f.push_back({std::string(name) + "_peak", peak->value, "N·m", fmt::format("max |{} torque|, {}", doc, every)});
    f.push_back({std::string(name) + "_peak_time", static_cast<double>(peak->at) * base_s_, "s",
                 fmt::format("when the {} torque peaks", doc)});
  }
  if (saturated_.slot) {
    f.push_back({"saturation_time", static_cast<double>(saturated_ticks_) * base_s_, "s",
                 "time the dynamometer torque reference is at its limit"});
    if (first_saturated_)
      f.push_back({"saturation_first", static_cast<double>(*first_saturated_) * base_s_, "s",
                   "when it first reaches the limit"});
  }
  if (omega_ > 0 && actual_.slot && emulated_.slot) {
    Eigen::Matrix3d a;
    Eigen::Vector3d br, be;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) a(i, j) = ata_[i][j];
      br(i) = atr_[i];
      be(i) = ate_[i];
    }
    const auto solver = a.colPivHouseholderQr();
    const Eigen::Vector3d r = solver.solve(br), em = solver.solve(be);
    // a·sin + b·cos = A·sin(ωt + φ) with A = √(a² + b²), φ = atan2(b, a)
    const double ar = std::hypot(r(0), r(1)), aem = std::hypot(em(0), em(1));
    if (a(2, 2) >= 3 && aem > 0) {
      const double hz = *x_.frequency_hz;
      const double phase =
          std::remainder((std::atan2(r(1), r(0)) - std::atan2(em(1), em(0))) * 180 / std::numbers::pi, 360.0);
      f.push_back({"tracking_gain", ar / aem, "",
                   fmt::format("amplitude ratio ωr/ωem at {} Hz ({:.1f} rad/s), at the chart's instants", hz, omega_)});
      f.push_back({"tracking_phase", phase, "deg", fmt::format("phase of ωr against ωem at {} Hz", hz)});
      f.push_back({"emulated_amplitude", aem, "rpm", fmt::format("amplitude of ωem at {} Hz", hz)});
    }
  }
  step_.append_figures(f);
  return f;
}

const SummaryFigure* find_figure(const std::vector<SummaryFigure>& f, std::string_view name) {
  for (const auto& x : f)
    if (x.name == name) return &x;
  return nullptr;
}

std::string summary_csv(const std::vector<SummaryFigure>& f) {
  std::string out = "figure,value,unit,meaning\n";
  for (const auto& x : f) out += fmt::format("{},{},{},{}\n", x.name, x.value, x.unit, x.doc);
  return out;
}

std::string summary_table(const std::vector<SummaryFigure>& f) {
  std::string out;
  for (const auto& x : f)
    out += fmt::format("  {:<22} {:>12.6g} {:<5} {}\n", x.name, x.value, x.unit, x.doc);
  return out;
}

plot::Figure experiment_plot(const ExperimentSpec& x, const TraceTable& t, const std::string& title,
                             const std::string& subtitle) {
  plot::Figure fig;
  fig.title = title;
  fig.subtitle = subtitle;
  auto series = [&](const std::string& name, std::string_view unit, const char* label, const char* color,
                    bool dashed) -> std::optional<plot::Series> {
    auto v = t.column_in(name, unit);
    if (v.empty()) return std::nullopt;
    return plot::Series{label, t.time_of(static_cast<std::size_t>(t.find(name))), std::move(v), color, dashed};
  };
  plot::Panel speed{"Speed", "speed [rpm]", {}, {}, {}, {}};
  if (auto s = series(x.speed_ref, "rpm", "reference", kGray, true)) speed.series.push_back(*s);
  if (auto s = series(x.speed_actual, "rpm", "actual ωr", kBlue, false)) speed.series.push_back(*s);
  if (auto s = series(x.speed_emulated, "rpm", "emulated ωem", kRed, true)) speed.series.push_back(*s);
  plot::Panel torque{"Torque", "torque [N·m]", {}, {}, {}, {}};
  if (auto s = series(x.torque_dut, "N·m", "DUT", kBlue, false)) torque.series.push_back(*s);
  if (auto s = series(x.torque_dyno, "N·m", "dynamometer", kRed, false)) torque.series.push_back(*s);
  if (const int c = x.saturated.empty() ? -1 : t.find(x.saturated); c >= 0) {
    const auto& v = t.columns[static_cast<std::size_t>(c)];
    const auto& time = t.time_of(static_cast<std::size_t>(c));
    const double dt = t.sample_s();
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k] == 0) continue;
      if (!torque.bands.empty() && std::abs(torque.bands.back().second - time[k]) < dt * 1.5)
        torque.bands.back().second = time[k] + dt;
      else
        torque.bands.emplace_back(time[k], time[k] + dt);
    }
    torque.band_label = "dyno at limit";
  }
  // Any chart's roles, in their own units.
  auto own = [&](const std::string& name, const char* label, const char* color, bool dashed) -> std::optional<plot::Series> {
    const int c = name.empty() ? -1 : t.find(name);
    if (c < 0) return std::nullopt;
    return plot::Series{label, t.time_of(static_cast<std::size_t>(c)), t.columns[static_cast<std::size_t>(c)], color, dashed};
  };
  const auto unit_of = [&](const std::string& name) {
    const int c = t.find(name);
    return c < 0 ? std::string() : t.units[static_cast<std::size_t>(c)];
  };
  plot::Panel step{"Step response", x.reference.empty() ? "value" : unit_of(x.reference).empty() ? "value" : "[" + unit_of(x.reference) + "]", {}, {}, {}, {}};
  if (auto s = own(x.reference, "reference", kGray, true)) step.series.push_back(*s);
  if (auto s = own(x.actual, "actual", kBlue, false)) step.series.push_back(*s);
  plot::Panel effort{"Control effort", unit_of(x.effort).empty() ? "value" : "[" + unit_of(x.effort) + "]", {}, {}, {}, {}};
  if (auto s = own(x.effort, "effort", kBlue, false)) effort.series.push_back(*s);
  if (auto s = own(x.disturbance, "disturbance", kRed, true)) effort.series.push_back(*s);
  if (!speed.series.empty()) fig.panels.push_back(speed);
  if (!torque.series.empty()) fig.panels.push_back(torque);
  if (!step.series.empty()) fig.panels.push_back(step);
  if (!effort.series.empty()) fig.panels.push_back(effort);
  // Every other traced signal, in panels by unit: a plot shows what was traced.
  std::set<std::string> shown;
  for (const std::string* r : {&x.speed_ref, &x.speed_actual, &x.speed_emulated, &x.torque_dut, &x.torque_dyno,
                               &x.saturated, &x.reference, &x.actual, &x.effort, &x.disturbance})
    if (!r->empty() && t.find(*r) >= 0) shown.insert(*r);
  add_unit_panels(fig, t, shown);
  if (x.detail_from_ns && x.detail_to_ns && !speed.series.empty()) {
    plot::Panel detail = speed;
    const double a = static_cast<double>(*x.detail_from_ns) * 1e-9, b = static_cast<double>(*x.detail_to_ns) * 1e-9;
    detail.title = fmt::format("Speed, detail {} ... {} s", format_seconds(*x.detail_from_ns),
                               format_seconds(*x.detail_to_ns));
    detail.x_range = std::pair{a, b};
    fig.panels.push_back(detail);
  }
  return fig;
}

plot::Figure trace_plot(const TraceTable& t, const std::string& title, const std::string& subtitle) {
  plot::Figure fig;
  fig.title = title;
  fig.subtitle = subtitle;
  add_unit_panels(fig, t, {});
  return fig;
}

void add_unit_panels(plot::Figure& fig, const TraceTable& t, const std::set<std::string>& skip) {
  static const char* kColors[] = {"#1f5fb4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#555555", "#17becf"};
  std::map<std::string, std::size_t> panel_of;  // one panel per unit, and one for logic values
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    if (skip.count(t.names[c])) continue;
    const std::string& unit = t.units[c];
    // A column without unit that only holds 0 and 1 is a BOOL (a CSV does not say): its own
    // panel, not squeezed into a panel of values 1000 times larger.
    const bool logic = unit.empty() && !t.columns[c].empty() &&
                       std::all_of(t.columns[c].begin(), t.columns[c].end(), [](double v) { return v == 0 || v == 1; });
    const std::string key = logic ? std::string("\x01logic") : unit;
    auto [it, fresh] = panel_of.emplace(key, fig.panels.size());
    if (fresh)
      fig.panels.push_back({logic ? "Logic" : unit.empty() ? "Signals" : unit,
                            logic ? "0/1" : unit.empty() ? "value" : "[" + unit + "]", {}, {}, {}, {}});
    auto& p = fig.panels[it->second];
    p.series.push_back({t.names[c], t.time_of(c), t.columns[c], kColors[p.series.size() % 7], false});
  }
}

std::string roles_line(const ExperimentSpec& x) {
  std::string s;
  auto add = [&](const char* k, const std::string& v) {
    if (!v.empty()) s += fmt::format("{}{}={}", s.empty() ? "" : " ", k, v);
  };
  add("speedRef", x.speed_ref);
  add("speedActual", x.speed_actual);
  add("speedEmulated", x.speed_emulated);
  add("torqueDut", x.torque_dut);
  add("torqueDyno", x.torque_dyno);
  add("saturated", x.saturated);
  add("reference", x.reference);
  add("actual", x.actual);
  add("effort", x.effort);
  add("disturbance", x.disturbance);
  if (x.detail_from_ns) add("detailFrom", format_seconds(*x.detail_from_ns) + "s");
  if (x.detail_to_ns) add("detailTo", format_seconds(*x.detail_to_ns) + "s");
  if (x.frequency_hz) add("frequency", fmt::format("{}Hz", *x.frequency_hz));
  return s;
}

ExperimentSpec parse_roles_line(const std::string& line) {
  ExperimentSpec x;
  std::istringstream in(line);
  std::string kv;
  std::string why;
  while (in >> kv) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
    if (k == "speedRef") x.speed_ref = v;
    else if (k == "speedActual") x.speed_actual = v;
    else if (k == "speedEmulated") x.speed_emulated = v;
    else if (k == "torqueDut") x.torque_dut = v;
    else if (k == "torqueDyno") x.torque_dyno = v;
    else if (k == "saturated") x.saturated = v;
    else if (k == "reference") x.reference = v;
    else if (k == "actual") x.actual = v;
    else if (k == "effort") x.effort = v;
    else if (k == "disturbance") x.disturbance = v;
    else if (k == "detailFrom") x.detail_from_ns = parse_duration_ns(v, &why);
    else if (k == "detailTo") x.detail_to_ns = parse_duration_ns(v, &why);
    else if (k == "frequency") {
      if (auto q = parse_quantity(v, &why)) x.frequency_hz = q->value;
    }
  }
  return x;
}

}  // namespace fbc
