// The run state of a compiled chart and its cyclic multi-rate scheduler.
// Time is a tick counter of the base clock, never the wall clock: a run is
// deterministic and bit-identical from run to run.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/compiled_chart.hpp"
#include "engine/signals.hpp"

namespace fbc {

class Context {
 public:
  explicit Context(std::shared_ptr<const CompiledChart> chart);
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Signals to their initial values, parameters to their current values, block
  // states re-initialised, time to zero. Parameter values set with set_param stay.
  void reset();

  // Executes the tick at time tick()·base clock: every runtime group due then,
  // faster groups first, each block in its run sequence. Then advances one tick.
  void step() {
    const std::int64_t k = tick_;
    for (auto& g : groups_) {
      if (k % g.period != 0) continue;
      for (Exec* e = g.begin; e != g.end; ++e) e->step(e->io);
      ++g.runs;
    }
    ++tick_;
  }
  void run_ticks(std::int64_t n) {
    for (std::int64_t k = 0; k < n; ++k) step();
  }

  std::int64_t tick() const { return tick_; }  // ticks executed so far
  double time_s() const { return static_cast<double>(tick_) * base_s_; }  // of the next tick
  std::uint64_t runs(std::size_t group) const { return groups_[group].runs; }  // by index into chart().groups

  double read(Slot s) const { return memory_.get(s); }
  void write(Slot s, double v) { memory_.set(s, v); }  // e.g. a chart input; holds until written again
  // Changes a parameter now and for every later reset. A structural parameter
  // (one that sets a sampling time) throws std::logic_error: recompile instead.
  void set_param(const ParamInfo& p, double value);

  const CompiledChart& chart() const { return *chart_; }
  const SignalArrays& arrays() const { return arrays_; }

  // A block's state (its BlockType's State, at CompiledBlock::state_offset);
  // BlockType::states says which parts of it are real values.
  std::byte* block_state(std::size_t block) { return state_.get() + chart_->blocks[block].state_offset; }
  const std::byte* block_state(std::size_t block) const {
    return state_.get() + chart_->blocks[block].state_offset;
  }

  // The whole run state (signals, block states, parameters, time), to come back
  // to: analyses run the same chart from one operating point many times.
  class Snapshot {
    friend class Context;
    std::unique_ptr<SignalMemory> signals;
    std::vector<std::byte> state;
    std::vector<double> params;
    std::vector<std::uint64_t> runs;
    std::int64_t tick = 0;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& s);  // taken from a Context of the same compiled chart

 private:
  // A block's step and its connectors, state and TA, bound once: the cyclic path
  // only calls.
  struct Exec {
    BlockFn step;
    BlockIo io;
  };
  struct GroupRun {
    std::int64_t period;
    Exec* begin;
    Exec* end;
    std::uint64_t runs;
  };

  std::shared_ptr<const CompiledChart> chart_;
  SignalMemory memory_;
  SignalArrays arrays_;
  struct AlignedDelete {
    void operator()(std::byte* p) const;
  };
  std::unique_ptr<std::byte[], AlignedDelete> state_;
  std::vector<void*> pins_;  // per connector of every block (CompiledChart::pin_slots): its value's address
  std::vector<Exec> exec_;
  std::vector<GroupRun> groups_;
  std::vector<double> param_values_;
  std::int64_t tick_ = 0;
  double base_s_ = 0;
};

}  // namespace fbc
