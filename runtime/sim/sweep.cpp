#include "runtime/sim/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "engine/text.hpp"
#include "engine/units.hpp"
#include "runtime/io/csv.hpp"
#include "runtime/io/sha256.hpp"

namespace fbc {

namespace {

constexpr std::size_t kMaxValues = 1'000'000;  // of one --vary range

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> v;
  std::size_t start = 0;
  while (true) {
    const std::size_t k = s.find(sep, start);
    v.emplace_back(s.substr(start, k == std::string_view::npos ? std::string_view::npos : k - start));
    if (k == std::string_view::npos) return v;
    start = k + 1;
  }
}

struct KindName {
  MetricSpec::Kind kind;
  std::string_view name;
};
constexpr KindName kKinds[] = {{MetricSpec::Kind::Max, "max"},       {MetricSpec::Kind::Min, "min"},
                               {MetricSpec::Kind::Mean, "mean"},     {MetricSpec::Kind::Rms, "rms"},
                               {MetricSpec::Kind::Final, "final"},   {MetricSpec::Kind::MaxAbs, "maxabs"},
                               {MetricSpec::Kind::Time, "time"}};

std::string_view kind_name(MetricSpec::Kind k) {
  for (const auto& kn : kKinds)
    if (kn.kind == k) return kn.name;
  return "?";
}

}  // namespace

std::optional<VaryParam> parse_vary(std::string_view spec, std::string* why) {
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos || eq == 0 || eq + 1 == spec.size()) {
    *why = fmt::format("--vary '{}': write NAME=v1,v2,... or NAME=from:to:step, e.g. --vary Ts=1ms,2ms,4ms", spec);
    return std::nullopt;
  }
  VaryParam v{std::string(spec.substr(0, eq)), {}};
  const std::string_view list = spec.substr(eq + 1);
  if (list.find(':') == std::string_view::npos) {
    for (auto& s : split(list, ',')) {
      if (s.empty()) {
        *why = fmt::format("--vary '{}': an empty value in the list", spec);
        return std::nullopt;
      }
      v.values.push_back(std::move(s));
    }
    return v;
  }
  const auto parts = split(list, ':');
  if (parts.size() != 3 || list.find(',') != std::string_view::npos) {
    *why = fmt::format("--vary '{}': a range is from:to:step, e.g. k=10:50:10 or Ts=1ms:4ms:1ms", spec);
    return std::nullopt;
  }
  std::string err;
  const auto from = parse_quantity(parts[0], &err);
  std::optional<double> to, step;
  if (from) {
    const auto q_to = parse_quantity(parts[1], &err);
    const auto q_step = q_to ? parse_quantity(parts[2], &err) : std::nullopt;
    if (q_to && q_step) {
      // A bare number means the parameter's unit in --set and in a list, but beside a unit it could mean
      // either: 10ms:20ms:0.005 is refused rather than read as 0.005 ms (2001 variants).
      const bool with = !from->unit.empty(), to_with = !q_to->unit.empty(), step_with = !q_step->unit.empty();
      if (with != to_with || with != step_with) {
        *why = fmt::format("--vary '{}': write a unit on from, to and step, or on none of them (e.g. {}=10ms:20ms:5ms); "
                           "a bare number beside a unit could be in either",
                           spec, v.name);
        return std::nullopt;
      }
      to = convert_to(*q_to, from->unit, &err);
      if (to) step = convert_to(*q_step, from->unit, &err);
    }
  }
  if (!from || !to || !step) {
    *why = fmt::format("--vary '{}': {}", spec, err);
    return std::nullopt;
  }
  if (*step <= 0 || *to < from->value) {
    *why = fmt::format("--vary '{}': the step must be positive and 'to' at least 'from'", spec);
    return std::nullopt;
  }
  const double n = std::floor((*to - from->value) / *step + 1e-6) + 1;
  if (n > static_cast<double>(kMaxValues)) {
    *why = fmt::format("--vary '{}': {} values; more than {} is surely a typo", spec, n, kMaxValues);
    return std::nullopt;
  }
  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k)
    v.values.push_back(fmt::format("{:.12g}{}", from->value + static_cast<double>(k) * *step, from->unit));
  return v;
}

std::optional<std::size_t> variant_count(const std::vector<VaryParam>& vary, std::string* why) {
  std::size_t n = 1;
  bool over = false;
  std::string product;
  for (const auto& v : vary) {
    product += fmt::format("{}{}", product.empty() ? "" : " × ", v.values.size());
    // Checked before multiplying: the product of a few large ranges wraps around 2^64.
    if (over || (!v.values.empty() && n > kMaxVariants / v.values.size()))
      over = true;
    else
      n *= v.values.size();
  }
  if (over) {
    if (why)
      *why = fmt::format("--vary gives {} = more than {} variants; narrow the ranges or sweep in parts", product,
                         kMaxVariants);
    return std::nullopt;
  }
  return n;
}

std::vector<std::size_t> variant_indices(const std::vector<VaryParam>& vary, std::size_t k) {
  std::vector<std::size_t> idx(vary.size());
  for (std::size_t p = vary.size(); p-- > 0;) {
    idx[p] = k % vary[p].values.size();
    k /= vary[p].values.size();
  }
  return idx;
}

std::string MetricSpec::label() const {
  return fmt::format("{}({}{}{})", kind_name(kind), a, b.empty() ? "" : "-", b);
}

std::optional<MetricSpec> parse_metric(std::string_view spec, std::string* why) {
  const auto colon = spec.find(':');
  std::vector<std::string_view> kinds;
  for (const auto& kn : kKinds) kinds.push_back(kn.name);
  const std::string_view kind = spec.substr(0, colon);
  const auto it = std::find_if(std::begin(kKinds), std::end(kKinds), [&](auto& kn) { return kn.name == kind; });
  if (colon == std::string_view::npos || it == std::end(kKinds) || colon + 1 == spec.size()) {
    *why = fmt::format("--metric '{}': write KIND:SIGNAL or KIND:A-B with KIND one of {}, e.g. maxabs:omega_r-omega_em",
                       spec, join_quoted(kinds));
    return std::nullopt;
  }
  MetricSpec m;
  m.kind = it->kind;
  const auto parts = split(spec.substr(colon + 1), '-');
  if (parts.size() > 2 || parts[0].empty() || (parts.size() == 2 && parts[1].empty())) {
    *why = fmt::format("--metric '{}': the figure is of one signal or of a difference A-B", spec);
    return std::nullopt;
  }
  m.a = parts[0];
  if (parts.size() == 2) m.b = parts[1];
  return m;
}

std::vector<MetricSpec> generic_metrics(const std::string& signal) {
  using K = MetricSpec::Kind;
  return {{K::Max, signal, {}}, {K::Min, signal, {}}, {K::Rms, signal, {}}, {K::Final, signal, {}}};
}

std::optional<MetricSet> MetricSet::bind(const CompiledChart& c, const std::vector<MetricSpec>& specs,
                                         std::string* why) {
  MetricSet s;
  std::vector<std::string> all;
  std::vector<std::string_view> names;
  auto find = [&](const std::string& n) -> std::optional<SignalInfo> {
    if (auto sig = c.find_signal(n)) return sig;
    if (names.empty()) {
      all = c.signal_names();
      names.assign(all.begin(), all.end());
    }
    const std::string hint = did_you_mean(n, names);
    *why = fmt::format("no signal '{}' in chart '{}'; {}", n, c.name,
                       hint.empty() ? "signals are named block.PIN, an interface input/output, or a parameter" : hint);
    return std::nullopt;
  };
  for (const auto& m : specs) {
    Acc a;
    a.spec = m;
    if (!(a.a = find(m.a))) return std::nullopt;
    if (!m.b.empty() && !(a.b = find(m.b))) return std::nullopt;
    if (a.b && !a.a->unit.empty() && !a.b->unit.empty() && a.a->unit != a.b->unit) {
      std::string unit_why;
      const auto f = convert_to(Quantity{1.0, a.b->unit}, a.a->unit, &unit_why);
      if (!f) {
        *why = fmt::format("--metric {}: '{}' is in {} and '{}' in {}, which measure different things; a difference "
                           "takes two signals of one quantity",
                           m.label(), m.a, a.a->unit, m.b, a.b->unit);
        return std::nullopt;
      }
      a.b_factor = *f;
    }
    s.acc_.push_back(a);
  }
  s.reset();
  return s;
}

void MetricSet::reset() {
  n_ = 0;
  for (Acc& m : acc_) {
    m.max = -std::numeric_limits<double>::infinity();
    m.min = std::numeric_limits<double>::infinity();
    m.sum = m.sum2 = m.last = 0;
    m.nonzero = 0;
  }
}

std::vector<double> MetricSet::values(double tick_s) const {
  std::vector<double> v;
  const double n = static_cast<double>(std::max<std::uint64_t>(n_, 1));
  for (const Acc& m : acc_) {
    switch (m.spec.kind) {
      case MetricSpec::Kind::Max: v.push_back(m.max); break;
      case MetricSpec::Kind::Min: v.push_back(m.min); break;
      case MetricSpec::Kind::Mean: v.push_back(m.sum / n); break;
      case MetricSpec::Kind::Rms: v.push_back(std::sqrt(m.sum2 / n)); break;
      case MetricSpec::Kind::Final: v.push_back(m.last); break;
      case MetricSpec::Kind::MaxAbs: v.push_back(std::max(std::abs(m.max), std::abs(m.min))); break;
      case MetricSpec::Kind::Time: v.push_back(static_cast<double>(m.nonzero) * tick_s); break;
    }
  }
  return v;
}

std::vector<Slot> MetricSet::slots() const {
  std::vector<Slot> out;
  for (const Acc& m : acc_)
    for (const auto* s : {&m.a, &m.b})
      if (*s) out.push_back((*s)->slot);
  return out;
}

std::vector<std::string> MetricSet::units() const {
  std::vector<std::string> u;
  for (const Acc& m : acc_)
    u.push_back(m.spec.kind == MetricSpec::Kind::Time ? "s" : m.a->unit.empty() && m.b ? m.b->unit : m.a->unit);
  return u;
}

std::vector<DataType> MetricSet::types() const {
  std::vector<DataType> t;
  for (const Acc& m : acc_) {
    const auto k = m.spec.kind;
    const bool own_value = !m.b && (k == MetricSpec::Kind::Max || k == MetricSpec::Kind::Min ||
                                    k == MetricSpec::Kind::Final || k == MetricSpec::Kind::MaxAbs);
    t.push_back(own_value ? m.a->slot.type : DataType::LREAL);
  }
  return t;
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t k = 0; k < cells.size(); ++k) s += (k ? "," : "") + cells[k];
  s += '\n';
  return s;
}

std::string SweepTable::csv() const {
  std::string s = csv_line(header);
  for (const auto& r : rows) s += csv_line(r);
  return s;
}

std::string SweepTable::aligned() const {
  std::vector<std::size_t> w(header.size(), 0);
  for (std::size_t k = 0; k < header.size(); ++k) w[k] = header[k].size();
  for (const auto& r : rows)
    for (std::size_t k = 0; k < r.size() && k < w.size(); ++k) w[k] = std::max(w[k], r[k].size());
  std::string s;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t k = 0; k < cells.size(); ++k) s += fmt::format("{}{:>{}}", k ? "  " : "", cells[k], w[k]);
    s += '\n';
  };
  line(header);
  for (const auto& r : rows) line(r);
  return s;
}

std::vector<std::string> sweep_identity(std::vector<std::string> lines, const SweepShape& shape) {
  for (const auto& v : shape.vary) lines.push_back("sweep vary: " + v);
  if (!shape.variants.empty()) lines.push_back(shape.variants);
  lines.push_back("sweep duration: " + shape.duration);
  std::string figures = "sweep figures:";
  for (const auto& f : shape.figures) figures += " " + f;
  lines.push_back(figures);
  if (!shape.options.empty()) {
    std::string o = "sweep options:";
    for (const auto& f : shape.options) o += " " + f;
    lines.push_back(o);
  }
  return lines;
}

namespace {

// A chart file's provenance line ("chart: PATH sha256:HEX") as compared: its kind and hash.
std::string compared_line(const std::string& line) {
  if (line.starts_with("chart: ") || line.starts_with("file: "))
    if (const auto h = line.rfind(" sha256:"); h != std::string::npos) return line.substr(0, line.find(':')) + line.substr(h);
  return line;
}

}  // namespace

std::string identity_difference(const std::vector<std::string>& a, const std::string& a_name,
                                const std::vector<std::string>& b, const std::string& b_name) {
  for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
    const std::string x = k < a.size() ? a[k] : std::string(), y = k < b.size() ? b[k] : std::string();
    if (compared_line(x) == compared_line(y)) continue;
    const auto said = [](const std::string& line) { return line.empty() ? std::string("nothing") : "'" + line + "'"; };
    return fmt::format("{} in {}, {} in {}", said(x), a_name, said(y), b_name);
  }
  return {};
}

std::string identity_key(const std::vector<std::string>& identity) {
  std::string text;
  for (const auto& l : identity) text += compared_line(l) + "\n";
  return "sha256:" + sha256_hex(text);
}

std::optional<SweepTable> parse_sweep_csv(std::string_view text, std::size_t params, const std::string& source,
                                          std::string* why) {
  SweepTable t;
  t.params = params;
  const auto on_row = [&](const CsvRow& row, bool header) -> std::string {
    if (header && (row.fields[0] != "variant" || row.fields.size() < params + 1))
      return fmt::format("{}:{}: not a sweep table (its first column is 'variant')", source, row.line);
    (header ? t.header : t.rows.emplace_back()).assign(row.fields.begin(), row.fields.end());
    return {};
  };
  *why = read_csv(text, source, [&](std::string_view c) { t.comments.emplace_back(c); }, on_row);
  if (!why->empty()) return std::nullopt;
  return t;
}

std::optional<SweepTable> merge_tables(const std::vector<SweepTable>& shards, std::size_t expected, std::string* why) {
  if (shards.empty()) {
    *why = "no shards to merge";
    return std::nullopt;
  }
  SweepTable out;
  out.header = shards[0].header;
  out.params = shards[0].params;
  std::vector<std::pair<std::size_t, const std::vector<std::string>*>> rows;
  for (const auto& s : shards) {
    if (s.header != out.header || s.params != out.params) {
      *why = "the shards are of different sweeps (their columns differ)";
      return std::nullopt;
    }
    for (const auto& r : s.rows) {
      std::size_t k = 0;
      try {
        std::size_t used = 0;
        k = std::stoul(r[0], &used);
        if (used != r[0].size()) throw std::invalid_argument(r[0]);
      } catch (const std::exception&) {
        *why = fmt::format("variant index '{}' is not a number", r[0]);
        return std::nullopt;
      }
      rows.emplace_back(k, &r);
    }
  }
  std::sort(rows.begin(), rows.end(), [](auto& x, auto& y) { return x.first < y.first; });
  std::vector<std::size_t> missing;
  std::size_t next = 0;
  for (const auto& [k, r] : rows) {
    if (k < next || k >= expected) {
      *why = fmt::format("variant {} is {}", k, k >= expected ? fmt::format("beyond the {} of the sweep", expected)
                                                             : std::string("in more than one shard"));
      return std::nullopt;
    }
    for (; next < k; ++next) missing.push_back(next);
    next = k + 1;
    out.rows.push_back(*r);
  }
  for (; next < expected; ++next) missing.push_back(next);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t k = 0; k < missing.size() && k < 10; ++k) list += fmt::format("{}{}", k ? ", " : "", missing[k]);
    *why = fmt::format("{} variant(s) missing: {}{}", missing.size(), list, missing.size() > 10 ? ", ..." : "");
    return std::nullopt;
  }
  return out;
}

}  // namespace fbc
