#include "engine/context.hpp"

#include <algorithm>

#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace fbc {

namespace {
constexpr std::size_t kStateAlign = 64;  // a cache line; every block's own alignment divides it
}

void Context::AlignedDelete::operator()(std::byte* p) const { ::operator delete[](p, std::align_val_t(kStateAlign)); }

Context::Context(std::shared_ptr<const CompiledChart> chart)
    : chart_(std::move(chart)), memory_(chart_->slot_counts), arrays_(memory_.arrays()) {
  const CompiledChart& c = *chart_;
  base_s_ = static_cast<double>(c.base_clock_ns) * 1e-9;
  state_.reset(new (std::align_val_t(kStateAlign)) std::byte[c.state_size + 1]);
  pins_.resize(c.pin_slots.size());
  for (const CompiledBlock& b : c.blocks)
    for (std::size_t k = 0; k < b.type->pins.size(); ++k)
      pins_[b.pin_begin + k] = value_address(arrays_, c.pin_slot(b, static_cast<int>(k)));
  exec_.reserve(c.blocks.size());
  std::vector<std::size_t> begin;
  for (const auto& g : c.groups) {
    begin.push_back(exec_.size());
    const double ta = static_cast<double>(g.sampling_ns) * 1e-9;
    for (std::uint32_t id : g.sequence) {
      const CompiledBlock& b = c.blocks[id];
      const BlockIo io(pins_.data() + b.pin_begin, state_.get() + b.state_offset, ta);
      exec_.push_back({b.type->step, io});
    }
  }
  for (std::size_t k = 0; k < c.groups.size(); ++k) {
    const std::size_t end = k + 1 < c.groups.size() ? begin[k + 1] : exec_.size();
    groups_.push_back({c.groups[k].period_ticks, 0, exec_.data() + begin[k], exec_.data() + end});
  }
  frame_ = {arrays_, state_.get(), exec_.data()};
  for (const auto& p : c.params) param_values_.push_back(p.value);
  reset();
  // With the literals in place, blocks that can pick a step for their fixed inputs do.
  if (c.pin_fixed.size() != c.pin_slots.size())
    throw std::logic_error("CompiledChart: pin_fixed must have one entry per pin_slots entry");
  std::vector<double> values;
  for (std::size_t g = 0, at = 0; g < c.groups.size(); ++g)
    for (std::uint32_t id : c.groups[g].sequence) {
      const CompiledBlock& b = c.blocks[id];
      BoundBlock& e = exec_[at++];
      if (!b.type->specialize) continue;
      values.assign(b.type->pins.size(), 0.0);
      for (std::size_t k = 0; k < values.size(); ++k) values[k] = memory_.get(c.pin_slot(b, static_cast<int>(k)));
      if (const BlockFn f = b.type->specialize(FixedInputs(c.pin_fixed.data() + b.pin_begin, values.data()))) e.step = f;
    }
}

// Aligned, so that the loop's placement (and with it its speed) is the same in every build.
__attribute__((aligned(64))) void Context::run_ticks(std::int64_t n) {
  // The groups and the tick in registers: a block's step cannot touch them.
  GroupRun* const groups = groups_.data();
  const std::size_t count = groups_.size();
  const std::int64_t first = tick_, end = tick_ + std::max<std::int64_t>(n, 0);
  if (native_ticks_) {
    // Native code's own loop: what a group carries from one tick to its next stays in registers.
    std::int64_t next[kTickLoopMaxGroups];
    for (std::size_t i = 0; i < count; ++i) next[i] = groups[i].next;
    native_ticks_(frame_, first, end, next);
    for (std::size_t i = 0; i < count; ++i) groups[i].next = next[i];
  } else {
    for (std::int64_t k = first; k < end; ++k) run_due(groups, count, k, frame_);
  }
  tick_ = end;
}

void Context::reset() {
  const CompiledChart& c = *chart_;
  for (const auto& iv : c.initial) memory_.set(iv.slot, iv.value);
  for (std::size_t k = 0; k < c.params.size(); ++k) memory_.set(c.params[k].slot, param_values_[k]);
  std::memset(state_.get(), 0, c.state_size + 1);
  // Block states in run order, with the inputs already holding their values.
  for (const auto& g : c.groups) {
    const double ta = static_cast<double>(g.sampling_ns) * 1e-9;
    for (std::uint32_t id : g.sequence) {
      const CompiledBlock& b = c.blocks[id];
      if (!b.type->init) continue;
      BlockIo io(pins_.data() + b.pin_begin, state_.get() + b.state_offset, ta);
      b.type->init(io);
    }
  }
  for (auto& g : groups_) g.next = 0;
  tick_ = 0;
}

Context::Snapshot Context::snapshot() const {
  Snapshot s;
  s.signals = std::make_unique<SignalMemory>(chart_->slot_counts);
  s.signals->assign(memory_);
  s.state.assign(state_.get(), state_.get() + chart_->state_size + 1);
  s.params = param_values_;
  for (std::size_t k = 0; k < groups_.size(); ++k) s.runs.push_back(runs(k));
  s.tick = tick_;
  return s;
}

void Context::restore(const Snapshot& s) {
  if (!s.signals || s.state.size() != chart_->state_size + 1 || s.params.size() != param_values_.size() ||
      s.runs.size() != groups_.size())
    throw std::logic_error("Context::restore: the snapshot is of another chart");
  memory_.assign(*s.signals);
  std::memcpy(state_.get(), s.state.data(), s.state.size());
  param_values_ = s.params;
  for (std::size_t k = 0; k < groups_.size(); ++k) {
    GroupRun& g = groups_[k];
    g.next = (s.tick + g.period - 1) / g.period * g.period;  // the first multiple of its period from there
  }
  tick_ = s.tick;
}

void Context::set_param(const ParamInfo& p, double value) {
  if (p.structural)
    throw std::logic_error("parameter " + p.name + " sets a sampling time; recompile the chart to change it");
  const auto k = static_cast<std::size_t>(&p - chart_->params.data());
  param_values_[k] = value;
  memory_.set(p.slot, value);
}

}  // namespace fbc
