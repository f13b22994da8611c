// The run state of a compiled chart and its cyclic multi-rate scheduler.
// Time is a tick counter of the base clock, never the wall clock: a run is
// deterministic and bit-identical from run to run.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "engine/compiled_chart.hpp"
#include "engine/native_frame.hpp"
#include "engine/signals.hpp"

namespace fbc {

class NativeCode;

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
    run_due(groups_.data(), groups_.size(), tick_, frame_);
    ++tick_;
  }
  // n ticks. Out of line and aligned, so that the hot loop's placement, and
  // with it its speed, does not move with whatever code a caller is built in.
  void run_ticks(std::int64_t n);

  std::int64_t tick() const { return tick_; }  // ticks executed so far
  double time_s() const { return static_cast<double>(tick_) * base_s_; }  // of the next tick
  // Executions of a group so far, by index into chart().groups: it runs at the multiples of its period.
  std::uint64_t runs(std::size_t group) const {
    return static_cast<std::uint64_t>(groups_[group].next / groups_[group].period);
  }

  double read(Slot s) const { return memory_.get(s); }
  void write(Slot s, double v) { memory_.set(s, v); }  // e.g. a chart input; holds until written again
  // Changes a parameter now and for every later reset. A structural parameter
  // (one that sets a sampling time) throws std::logic_error: recompile instead.
  void set_param(const ParamInfo& p, double value);

  const CompiledChart& chart() const { return *chart_; }
  const std::shared_ptr<const CompiledChart>& shared_chart() const { return chart_; }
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

  // Every block's step (as chosen for its fixed inputs) and connectors, in run
  // order, groups one after the other: what native code is generated from.
  std::span<const BoundBlock> bound_blocks() const { return exec_; }
  // Runs the groups with code built for this chart (engine/native.hpp) from
  // now on. Throws std::invalid_argument if it was built from another chart or
  // for other steps.
  void use_native(std::shared_ptr<const NativeCode> code);
  bool native() const { return native_ != nullptr; }

 private:
  // The blocks' steps, connectors, state and TA are bound once (BoundBlock):
  // the cyclic path only calls.
  struct GroupRun {
    std::int64_t period;
    std::int64_t next;  // the tick it runs next: the multiples of period
    BoundBlock* begin;
    BoundBlock* end;
    NativeGroupFn native = nullptr;  // set: runs the group instead of the loop over begin..end
  };

  // The groups due at tick k, faster first: a comparison per group, not a division.
  static void run_due(GroupRun* groups, std::size_t count, std::int64_t k, const NativeFrame& frame) {
    for (std::size_t i = 0; i < count; ++i) {
      GroupRun& g = groups[i];
      if (k != g.next) continue;
      g.next += g.period;
      if (g.native) g.native(frame);
      else
        for (BoundBlock* e = g.begin; e != g.end; ++e) e->step(e->io);
    }
  }

  std::shared_ptr<const CompiledChart> chart_;
  SignalMemory memory_;
  SignalArrays arrays_;
  struct AlignedDelete {
    void operator()(std::byte* p) const;
  };
  std::unique_ptr<std::byte[], AlignedDelete> state_;
  std::vector<void*> pins_;  // per connector of every block (CompiledChart::pin_slots): its value's address
  std::vector<BoundBlock> exec_;
  std::vector<GroupRun> groups_;
  NativeFrame frame_;
  std::shared_ptr<const NativeCode> native_;
  NativeTicksFn native_ticks_ = nullptr;  // native code's loop over many ticks, if it has one
  std::vector<double> param_values_;
  std::int64_t tick_ = 0;
  double base_s_ = 0;
};

}  // namespace fbc
