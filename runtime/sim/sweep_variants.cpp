#include "runtime/sim/sweep_variants.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>

#include "engine/units.hpp"
#include "runtime/io/csv.hpp"
#include "runtime/io/input_file.hpp"
#include "runtime/io/sha256.hpp"

namespace fbc {

namespace {

constexpr std::uintmax_t kMaxTableBytes = std::uintmax_t{64} << 20;  // 10^6 rows of a few values

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::vector<std::size_t> VariantPlan::indices(std::size_t k) const {
  if (table) return std::vector<std::size_t>(params.size(), k);
  return variant_indices(params, k);
}

std::optional<VariantPlan> grid_plan(const std::vector<std::string>& vary, std::string* why) {
  VariantPlan plan;
  for (const auto& v : vary) {
    auto p = parse_vary(v, why);
    if (!p) return std::nullopt;
    for (const auto& q : plan.params)
      if (q.name == p->name) {
        *why = fmt::format("--vary {} is given twice; put all its values in one list", p->name);
        return std::nullopt;
      }
    plan.params.push_back(std::move(*p));
  }
  const auto count = variant_count(plan.params, why);
  if (!count) return std::nullopt;
  plan.count = *count;
  return plan;
}

std::optional<VariantPlan> table_plan(const std::string& path, std::string* why) {
  const auto text = read_input_file(path, kMaxTableBytes, "table of variants", why);
  if (!text) {
    *why = "--variants: " + *why;
    return std::nullopt;
  }
  VariantPlan plan;
  plan.table = true;
  std::vector<std::string> units;  // per column, from the header's "NAME [unit]"
  const std::string error = read_csv(*text, path, [](std::string_view) {}, [&](const CsvRow& row, bool header) -> std::string {
    if (header) {
      for (std::size_t c = 0; c < row.fields.size(); ++c) {
        std::string_view name = trimmed(row.fields[c]), unit;
        if (const auto open = name.find(" ["); open != std::string_view::npos && name.back() == ']') {
          unit = trimmed(name.substr(open + 2, name.size() - open - 3));
          name = trimmed(name.substr(0, open));
        }
        const std::string at = fmt::format("{}:{}:{}: ", path, row.line, row.columns[c]);
        if (name.empty() || name.find_first_of(" \t=") != std::string_view::npos)
          return at + fmt::format("'{}' is no parameter name; the header names one parameter a column, e.g. "
                                  "Jm_hat,k or 'Ts [ms]'", row.fields[c]);
        if (!unit.empty() && !is_known_unit(unit))
          return at + fmt::format("unknown unit '{}' in column '{}'; {}", unit, name, unknown_unit_hint(unit));
        for (const auto& p : plan.params)
          if (p.name == name) return at + fmt::format("parameter '{}' has two columns", name);
        plan.params.push_back({std::string(name), {}});
        units.emplace_back(unit);
      }
      return {};
    }
    if (plan.params.front().values.size() == kMaxVariants)
      return fmt::format("{}:{}: more than {} rows; split the table and sweep it in parts", path, row.line, kMaxVariants);
    for (std::size_t c = 0; c < row.fields.size(); ++c) {
      std::string cell(trimmed(row.fields[c]));
      const std::string at = fmt::format("{}:{}:{}: ", path, row.line, row.columns[c]);
      if (cell.empty()) return at + fmt::format("no value for '{}'; every row gives every parameter", plan.params[c].name);
      // A decimal comma in a ';'-separated table; a bare number takes the column's unit.
      if (row.separator == ';' && cell.find('.') == std::string::npos) std::replace(cell.begin(), cell.end(), ',', '.');
      std::string bad;
      const auto q = parse_quantity(cell, &bad);
      if (!q && cell.find('#') == std::string::npos)  // based literals (16#FF) are checked where they are set
        return at + fmt::format("'{}' for '{}': {}", row.fields[c], plan.params[c].name, bad);
      if (q && q->unit.empty() && !units[c].empty()) cell += units[c];
      plan.params[c].values.push_back(std::move(cell));
    }
    return {};
  });
  if (!error.empty()) {
    *why = error;
    return std::nullopt;
  }
  if (plan.params.empty() || plan.params.front().values.empty()) {
    *why = fmt::format("{}: no variants: a header of parameter names, then one row per variant", path);
    return std::nullopt;
  }
  plan.count = plan.params.front().values.size();
  plan.identity = fmt::format("sweep variants: {} row(s) of {}, sha256:{}", plan.count, plan.params.size(),
                              sha256_hex(*text));
  return plan;
}

}  // namespace fbc
