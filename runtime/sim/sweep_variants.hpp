// The variants of a sweep: a grid, every combination of --vary lists, or a table, one variant per
// row of a CSV file (--variants), for Monte Carlo runs and designed experiments. Both give the
// values of each parameter in each variant as text, as --set takes it; the run, the shards, the
// journal (--resume) and sweep-merge do not tell them apart.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "runtime/sim/sweep.hpp"

namespace fbc {

struct VariantPlan {
  // Grid: each parameter's values, combined. Table: each parameter's value in each row.
  std::vector<VaryParam> params;
  bool table = false;
  std::size_t count = 0;
  // For a table, the line of the sweep's identity that names it: its rows and its bytes' SHA-256,
  // not its path (the same file moved is the same sweep).
  std::string identity;

  // Index into params[p].values for each parameter, of variant k < count.
  std::vector<std::size_t> indices(std::size_t k) const;
};

// The grid of --vary specs ("Ts=1ms,2ms,4ms", "k=10:50:10"). nullopt, with why: a malformed spec, a
// parameter given twice, more than kMaxVariants combinations.
std::optional<VariantPlan> grid_plan(const std::vector<std::string>& vary, std::string* why);

// The table in CSV file `path`: '#' comments, a header of parameter names, each "NAME" or "NAME
// [unit]" (the unit of the column's bare numbers), then one row per variant, every cell a value as
// --set takes it (units allowed: 21ms, 1200rpm), ',' or ';' separated (with ';' a decimal comma).
// nullopt, with why as "path:line:column: what": not a regular file or over 64 MiB, no header, an
// empty or duplicate name, an empty cell, a row of another width, no rows, more than kMaxVariants.
std::optional<VariantPlan> table_plan(const std::string& path, std::string* why);

}  // namespace fbc
