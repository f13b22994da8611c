// The compiler's phases share one class, its state and the structs below; each
// phase is a file of its own: compile_groups.cpp (clock and runtime groups),
// compile_declare.cpp (slots, parameters, blocks, sub-charts), compile_bind.cpp
// (every input to its source), compile_sequence.cpp (run sequence, feedback),
// compile_output.cpp (the experiment check, the compiled chart's tables) and
// compiler.cpp (the order of the phases, the public entry points). Private to
// engine/: nothing outside the compiler includes it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <variant>
#include <vector>

#include "engine/compiler.hpp"
#include "engine/name_index.hpp"
#include "engine/text.hpp"

namespace fbc::compile_detail {

// A resolved value source: the slot a pin reads, and the block that writes it.
struct Source {
  Slot slot;
  int owner = -1;
  std::string unit;
  std::string name;             // how the user named it, for messages
  std::optional<double> value;  // known at compile time: a literal, default or parameter
};

struct Scope;

struct FlatBlock {
  const BlockDecl* decl = nullptr;
  const BlockType* type = nullptr;
  Scope* scope = nullptr;
  int group_number = 0;
  std::uint32_t pin_begin = 0;  // its pins' entries start here in the compiler's per-pin arrays
  // Views of those arrays, set once every block is declared (the arrays no longer grow then).
  std::span<std::uint32_t> slots;         // per pin
  std::span<int> owners;                  // per pin: the block writing the slot read, or -1
  std::span<const PinBinding*> bindings;  // per pin: where it was set, or null
};

struct Scope {
  const ChartDoc* doc = nullptr;
  std::string prefix;
  Scope* parent = nullptr;
  const SubchartDecl* inst = nullptr;
  std::optional<int> group_override;
  std::map<std::string, int> params;          // name -> index in CompiledChart::params
  NameIndex blocks;                           // name -> flat block index
  std::vector<std::string_view> block_names;  // of blocks, sorted: made for the first hint that lists them
  std::map<std::string, std::unique_ptr<Scope>> subs;
  std::vector<std::variant<int, Scope*>> order;                  // items in document order
  std::map<std::string, std::optional<Source>> inputs, outputs;  // resolved on demand
  std::set<std::string> resolving;                               // guards output chains
  // Blocks said at their declaration (a placeholder for a type fbchart lacks, an unknown type): what
  // reads them is not reported again.
  std::set<std::string, std::less<>> placeholders;
  // <use> elements of enclosing instances that reach below this scope, by path relative to it.
  std::vector<std::pair<std::string, const SubchartUse*>> uses;
  std::vector<const ParamOverride*> use_params;  // set on this scope by an enclosing <use>
  std::set<std::string> inputs_read;             // interface inputs something in effect reads (mark_reads)
};


class Compiler {
 public:
  Compiler(const ChartDoc& doc, const CompileOptions& opt, Diagnostics& d) : doc_(doc), opt_(opt), diags_(d) {}

  std::shared_ptr<const CompiledChart> run();

 private:
  // Blocks in the chart and its sub-charts, once per instance: a guess for sizing, so it
  // looks at no more than `budget` declarations (sub-charts used many times over many
  // levels multiply).
  static std::size_t count_blocks(const ChartDoc& d, std::size_t& budget);

  // ---- clock and groups ----------------------------------------------------
  // False where nothing can be checked without them (no base clock, no group); a group in error is
  // said and kept, so that its blocks are checked too.
  bool check_clock_and_groups();

  // sampling="Ts": the value of parameter Ts (or its --set override), in whole ns.
  std::optional<std::int64_t> sampling_from_param(const GroupDecl& g);

  // Index in out_->groups of group `number`, or -1 (a map made once the groups are sorted).
  int group_index(int number) const;
  std::unordered_map<int, int> group_index_;

  std::string groups_list() const;

  // ---- slots ---------------------------------------------------------------
  Slot alloc(DataType t) { return {t, out_->slot_counts[static_cast<int>(t)]++}; }

  // A literal's slot. Fixed unless it is a top interface input (written from outside).
  Slot constant(DataType t, double v, bool fixed = true);

  SourceLoc cli_loc(const std::string& name) const;

  std::string hint_or_list(std::string_view name, const std::vector<std::string_view>& names,
                           std::string_view what) const;

  // ---- declare: parameters, blocks and their outputs, sub-charts -----------
  void declare_top_inputs();

  void declare_params(Scope& sc);

  int param_index_of(Slot s) const;

  std::optional<int> block_group(const Scope& sc, const BlockDecl& b);

  void declare(Scope& sc);

  void declare_block(Scope& sc, const BlockDecl& b);

  // A <use> whose path leads to no sub-chart instance, at the level where it goes astray.
  void report_unused_uses();

  // ---- bind: every input pin to its source ---------------------------------
  void bind(Scope& sc);

  void bind_block(FlatBlock& fb);

  // A constant or parameter on an input must lie in the range the block declares.
  void check_range(const PinSpec& p, double v, const PinSource& ps, const Subject& what);
  // False, with the error said, where a value on a time connector has no unit.
  bool time_literal_has_unit(const PinSpec& p, const PinBinding& pb, const Subject& what);

  bool check_type(const Source& src, DataType want, std::string_view want_unit, const PinSource& ps,
                  const Subject& what);

  std::optional<Source> resolve_param(Scope& sc, const PinSource& ps, DataType want, std::string_view unit,
                                      const Subject& what);

  std::optional<Source> resolve(Scope& sc, const PinSource& ps, DataType want, std::string_view unit,
                                const Subject& what);

  std::optional<Source> resolve_from(Scope& sc, const PinSource& ps, const Subject& what);

  std::optional<Source> resolve_input(Scope& sc, const std::string& name);

  std::optional<Source> resolve_output(Scope& sc, const std::string& name);

  void bind_top_outputs();

  // ---- reads: parameters and inputs nothing reads ---------------------------
  // A warning at each declaration (of every chart file instantiated) that nothing names.
  void report_unread_declarations();
  void report_unread(const ChartDoc& d);

  // Which parameters a run's value in effect reaches (ParamInfo::unread empty), and --set of one
  // it does not reach an error.
  void mark_reads();
  void propagate_reads(Scope& sc);
  void mark_param_read(Scope& sc, const std::string& name);

  // ---- run sequence --------------------------------------------------------
  std::vector<int> local_sequence(Scope& sc, int group);
  // The items of sc.order with a block of `group` (a sub-chart's, at any depth): made once per
  // scope, so each group's sequence costs its own blocks, not the chart's (100 000 groups).
  const std::vector<std::size_t>& items_of(Scope& sc, int group);
  std::unordered_map<const Scope*, std::unordered_map<int, std::vector<std::size_t>>> items_by_group_;

  // Calls fn(v, k, u) for every input pin k of block v that reads an output of
  // block u in the same group. Inputs of plant models don't count: a plant
  // samples them, it is no algebraic path.
  template <class Fn>
  void for_each_group_edge(Fn fn) const {
    for (std::size_t v = 0; v < flat_.size(); ++v) {
      const FlatBlock& fb = flat_[v];
      if (fb.type->plant) continue;
      for (std::size_t k = 0; k < fb.owners.size(); ++k) {
        const int u = fb.owners[k];
        if (fb.type->pins[k].dir != PinDir::In || u < 0) continue;
        if (flat_[static_cast<std::size_t>(u)].group_number != fb.group_number) continue;
        fn(static_cast<int>(v), k, u);
      }
    }
  }

  // Who reads each block within its group, in one array (a vector per block was an allocation
  // per block): readers_of(u) is reader_[reader_begin_[u], reader_end_[u]), each reader once.
  void build_readers();
  std::span<const int> readers_of(int u) const;

  void build_sequences();

  // Stable topological order: among the blocks whose inputs are ready, the one
  // earliest in the chart runs first; a loop is broken at its earliest block.
  std::vector<int> dataflow_order(const std::vector<int>& seq);

  void report_feedback();

  // Blocks on a data-flow path from `from` to `to` within the group, both included; empty if none.
  std::vector<int> find_path(int from, int to) const;

  std::string qualified(const FlatBlock& fb) const { return fb.scope->prefix + fb.decl->name; }

  // The experiment's signal names must exist; its times must fit the base clock.
  void check_experiment();

  // ---- units: outputs that follow their inputs' (compile_units.cpp) ----------
  // Fills CompiledChart::pin_units and the units of interface outputs that declare none; warns
  // where a block's inputs disagree or an inferred unit meets a connector declaring another.
  void infer_units();

  // ---- output --------------------------------------------------------------
  // A name's first 8 bytes, big-endian in an integer: it decides most name
  // comparisons of a sort without touching the strings.
  static std::uint64_t name_prefix(std::string_view n);
  struct NameKey {
    std::uint64_t prefix;
    std::string_view name;
    std::uint32_t index;
    bool operator<(const NameKey& o) const {
      if (prefix != o.prefix) return prefix < o.prefix;
      const int c = name.compare(o.name);
      return c != 0 ? c < 0 : index < o.index;
    }
  };

  void finish();

  // The non-connector signals by name (equal names: the one declared first), and the blocks by
  // name, through which find_signal reaches every connector.
  void sort_signals();

  const ChartDoc& doc_;
  const CompileOptions& opt_;
  Diagnostics& diags_;
  std::shared_ptr<CompiledChart> out_;
  Scope top_;
  std::vector<FlatBlock> flat_;
  std::vector<std::uint32_t> pin_slot_;  // per pin of every flat block, from FlatBlock::pin_begin
  std::vector<int> pin_owner_;
  std::vector<const PinBinding*> pin_binding_;
  std::vector<Slot> fixed_;  // slots of literals nothing writes
  std::vector<std::pair<Slot, std::string>> literal_units_;  // literals written with a unit on a flowing input
  std::set<std::string> used_overrides_;
  std::vector<int> reader_;
  std::vector<std::size_t> reader_begin_, reader_end_;
  struct PendingUse {
    const SubchartUse* use;
    std::string path;  // relative to scope
    const Scope* scope;
  };
  std::vector<PendingUse> pending_uses_;
};

}  // namespace fbc::compile_detail
