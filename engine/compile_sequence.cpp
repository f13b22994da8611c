// Compiler phase: each runtime group's run sequence (chart or data-flow order)
// and the feedback loops it leaves, with the blocks on each.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <span>

#include "engine/compiler_phases.hpp"
#include "engine/loader.hpp"
#include "engine/name_index.hpp"
#include "engine/registry.hpp"
#include "engine/text.hpp"
#include "engine/units.hpp"

namespace fbc::compile_detail {

const std::vector<std::size_t>& Compiler::items_of(Scope& sc, int group) {
  static const std::vector<std::size_t> kNone;
  auto it = items_by_group_.find(&sc);
  if (it == items_by_group_.end()) {
    std::unordered_map<int, std::vector<std::size_t>> by;
    for (std::size_t k = 0; k < sc.order.size(); ++k) {
      const auto& item = sc.order[k];
      if (std::holds_alternative<int>(item)) {
        by[flat_[static_cast<std::size_t>(std::get<int>(item))].group_number].push_back(k);
        continue;
      }
      Scope& sub = *std::get<Scope*>(item);
      items_of(sub, 0);  // makes the sub-chart's index
      for (const auto& [g, items] : items_by_group_.at(&sub)) by[g].push_back(k);
    }
    it = items_by_group_.emplace(&sc, std::move(by)).first;
  }
  const auto g = it->second.find(group);
  return g == it->second.end() ? kNone : g->second;
}

std::vector<int> Compiler::local_sequence(Scope& sc, int group) {
  // A unit is a block, or a sub-chart's whole sequence: its blocks are members[first, second).
  std::vector<int> members;
  std::vector<std::pair<std::size_t, std::size_t>> units;
  std::vector<const BlockDecl*> explicit_at;
  for (const std::size_t k : items_of(sc, group)) {
    const auto& item = sc.order[k];
    if (std::holds_alternative<int>(item)) {
      const int id = std::get<int>(item);
      const FlatBlock& fb = flat_[static_cast<std::size_t>(id)];
      units.emplace_back(members.size(), members.size() + 1);
      members.push_back(id);
      explicit_at.push_back(fb.decl->seq ? fb.decl : nullptr);
    } else {
      const auto seg = local_sequence(*std::get<Scope*>(item), group);
      if (seg.empty()) continue;
      units.emplace_back(members.size(), members.size() + seg.size());
      members.insert(members.end(), seg.begin(), seg.end());
      explicit_at.push_back(nullptr);
    }
  }
  const std::size_t n = units.size();
  std::vector<int> placed(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    const BlockDecl* d = explicit_at[k];
    if (!d) continue;
    const std::size_t pos = static_cast<std::size_t>(*d->seq - 1);
    if (pos >= n) {
      diags_.error(d->seq_loc, fmt::format("<block> '{}': seq={} but group {} of chart '{}' runs only {} "
                                           "block(s) here; use 1 ... {}",
                                           d->name, *d->seq, group, sc.doc->name, n, n));
    } else if (placed[pos] >= 0) {
      const BlockDecl* other = explicit_at[static_cast<std::size_t>(placed[pos])];
      diags_.error(d->seq_loc, fmt::format("<block> '{}': seq={} is also given to '{}'; each position once", d->name,
                                           *d->seq, other->name));
    } else {
      placed[pos] = static_cast<int>(k);
    }
  }
  std::vector<bool> is_placed(n, false);
  for (int u : placed)
    if (u >= 0) is_placed[static_cast<std::size_t>(u)] = true;
  std::size_t next = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (is_placed[k]) continue;
    while (next < n && placed[next] >= 0) ++next;
    if (next < n) placed[next] = static_cast<int>(k);
  }
  std::vector<int> seq;
  seq.reserve(members.size());
  for (int u : placed)
    if (u >= 0) {
      const auto [first, last] = units[static_cast<std::size_t>(u)];
      seq.insert(seq.end(), members.begin() + static_cast<std::ptrdiff_t>(first),
                 members.begin() + static_cast<std::ptrdiff_t>(last));
    }
  return seq;
}

// Who reads each block within its group, in one array (a vector per block was an allocation
// per block): readers_of(u) is reader_[reader_begin_[u], reader_end_[u]), each reader once.
void Compiler::build_readers() {
  reader_begin_.assign(flat_.size() + 1, 0);
  for_each_group_edge([&](int, std::size_t, int u) { ++reader_begin_[static_cast<std::size_t>(u) + 1]; });
  for (std::size_t u = 0; u < flat_.size(); ++u) reader_begin_[u + 1] += reader_begin_[u];
  reader_end_.assign(reader_begin_.begin(), reader_begin_.end() - 1);
  reader_.assign(reader_begin_.back(), 0);
  // Edges come by reader: a reader with several pins on one block repeats only back to back.
  for_each_group_edge([&](int v, std::size_t, int u) {
    const auto b = reader_begin_[static_cast<std::size_t>(u)];
    auto& e = reader_end_[static_cast<std::size_t>(u)];
    if (e == b || reader_[e - 1] != v) reader_[e++] = v;
  });
}

std::span<const int> Compiler::readers_of(int u) const {
  const auto k = static_cast<std::size_t>(u);
  return {reader_.data() + reader_begin_[k], reader_end_[k] - reader_begin_[k]};
}

void Compiler::build_sequences() {
  build_readers();
  const bool dataflow = opt_.dataflow || doc_.order == Ordering::DataFlow;
  for (auto& g : out_->groups) {
    std::vector<int> seq = local_sequence(top_, g.number);
    if (dataflow) seq = dataflow_order(seq);
    for (int id : seq) g.sequence.push_back(static_cast<std::uint32_t>(id));
  }
}

// Stable topological order: among the blocks whose inputs are ready, the one
// earliest in the chart runs first; a loop is broken at its earliest block.
std::vector<int> Compiler::dataflow_order(const std::vector<int>& seq) {
  // Work in positions 0..n-1 of the chart order; a min-heap picks the earliest ready one.
  const std::size_t n = seq.size();
  std::vector<int> pos(flat_.size(), -1);
  for (std::size_t k = 0; k < n; ++k) pos[static_cast<std::size_t>(seq[k])] = static_cast<int>(k);
  std::vector<int> indeg(n, 0);
  for (std::size_t k = 0; k < n; ++k)
    for (int v : readers_of(seq[k]))
      if (v != seq[k]) ++indeg[static_cast<std::size_t>(pos[static_cast<std::size_t>(v)])];
  std::vector<int> ready;
  auto later = [](int a, int b) { return a > b; };
  for (std::size_t k = 0; k < n; ++k)
    if (indeg[k] == 0) ready.push_back(static_cast<int>(k));
  std::make_heap(ready.begin(), ready.end(), later);
  std::vector<bool> done(n, false);
  std::vector<int> out;
  out.reserve(n);
  std::size_t scan = 0;  // earliest position possibly not done, for breaking loops
  while (out.size() < n) {
    int k = -1;
    while (!ready.empty()) {
      std::pop_heap(ready.begin(), ready.end(), later);
      const int c = ready.back();
      ready.pop_back();
      if (!done[static_cast<std::size_t>(c)]) {
        k = c;
        break;
      }
    }
    if (k < 0) {
      while (done[scan]) ++scan;
      k = static_cast<int>(scan);
    }
    done[static_cast<std::size_t>(k)] = true;
    const int u = seq[static_cast<std::size_t>(k)];
    out.push_back(u);
    for (int v : readers_of(u)) {
      const auto pv = static_cast<std::size_t>(pos[static_cast<std::size_t>(v)]);
      if (v != u && !done[pv] && --indeg[pv] == 0) {
        ready.push_back(static_cast<int>(pv));
        std::push_heap(ready.begin(), ready.end(), later);
      }
    }
  }
  return out;
}

void Compiler::report_feedback() {
  std::vector<int> pos(flat_.size(), -1);
  for (const auto& g : out_->groups)
    for (std::size_t k = 0; k < g.sequence.size(); ++k) pos[g.sequence[k]] = static_cast<int>(k);
  std::set<std::set<int>> reported;
  for_each_group_edge([&](int v, std::size_t k, int u) {
    const FlatBlock& fb = flat_[static_cast<std::size_t>(v)];
    const PinBinding* binding = fb.bindings[k];
    const bool intended = binding && binding->feedback;
    if (pos[u] < pos[v]) {
      if (intended)
        diags_.warning(binding->loc,
                       fmt::format("{}.{} is marked feedback=\"true\" but reads {} of the current "
                                   "cycle ('{}' runs first); drop the mark",
                                   qualified(fb), fb.type->pins[k].name, qualified(flat_[static_cast<std::size_t>(u)]),
                                   qualified(flat_[static_cast<std::size_t>(u)])));
      return;
    }
    if (intended) return;
    const FlatBlock& src = flat_[static_cast<std::size_t>(u)];
    const std::string pin = qualified(fb) + "." + std::string(fb.type->pins[k].name);
    const std::string from = qualified(src);
    const SourceLoc at = binding ? binding->loc : fb.decl->loc;
    if (diags_.full()) {  // only counted: spare the loop search, a path search per edge
      diags_.warning(at, {});
      return;
    }
    const auto loop = find_path(v, u);
    if (loop.empty()) {
      diags_.warning(at, fmt::format("{} reads {} of the previous cycle: '{}' runs after '{}' in group {} "
                                     "(one-cycle delay); move it earlier or use order=\"dataflow\"",
                                     pin, from, from, qualified(fb), fb.group_number));
      return;
    }
    if (!reported.insert(std::set<int>(loop.begin(), loop.end())).second) return;
    std::string chain;
    for (int b : loop) chain += qualified(flat_[static_cast<std::size_t>(b)]) + " -> ";
    chain += qualified(fb);
    diags_.warning(at, fmt::format("feedback loop {} in group {}: {} reads {} of the previous cycle (one-cycle "
                                   "delay); mark the pin feedback=\"true\" if that is intended",
                                   chain, fb.group_number, pin, from));
  });
}

// Blocks on a data-flow path from `from` to `to` within the group, both included; empty if none.
std::vector<int> Compiler::find_path(int from, int to) const {
  std::map<int, int> prev;
  std::deque<int> q{from};
  prev[from] = -1;
  while (!q.empty()) {
    const int u = q.front();
    q.pop_front();
    if (u == to) {
      std::vector<int> path;
      for (int x = to; x != -1; x = prev[x]) path.push_back(x);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (int v : readers_of(u))
      if (!prev.count(v)) {
        prev[v] = u;
        q.push_back(v);
      }
  }
  return {};
}

}  // namespace fbc::compile_detail
