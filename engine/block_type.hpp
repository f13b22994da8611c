// A block type: its interface as data (connectors, types, defaults, units, docs)
// and its periodic update. Block types register themselves with the registry;
// the engine knows none of them by name.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/signals.hpp"
#include "engine/types.hpp"

namespace fbc {

enum class PinDir : std::uint8_t { In, Out };

// Where an output's unit comes from when it declares none: the compiler infers it from what its
// inputs read (engine/compile_units.cpp), so traces and plots group a block's output by quantity.
enum class UnitFlow : std::uint8_t {
  None,      // no unit (a product, a logic value, a unit the type cannot know)
  Same,      // the unit its `unit_from` inputs share (ADD, SUB, LIM, PT1, ...)
  Integral,  // the unit of its `unit_from` input times s where the time connector `unit_time` is
             // fixed at 1 s (INT: Y = ∫X dt, rad/s -> rad); else that input's unit (Y = ∫X dt / TI)
  Derivative,  // divided by s where `unit_time` is fixed at 1 s (DIF: rad -> rad/s); else the input's
};

struct PinSpec {
  std::string_view name;
  PinDir dir = PinDir::In;
  DataType type = DataType::REAL;
  double init = 0;             // default of an input, initial value of an output
  std::string_view unit;       // physical unit of the value ("s", "rad/s", "N·m"), empty if none
  std::string_view doc;
  double min = -std::numeric_limits<double>::infinity();  // range a constant on this input must lie in
  double max = std::numeric_limits<double>::infinity();
  bool required = false;       // an input that has no sensible default and must be wired or set
  // A DCC time connector: a REAL in ms (DCC's time data type, docs/dcc.md). A value written on it
  // must carry its unit (10ms, 0.01s): DCC reads a bare number in ms, fbchart's s-based habit in s.
  bool time = false;
  UnitFlow unit_flow = UnitFlow::None;  // an output's unit, where `unit` is empty
  std::string_view unit_from{};         // the inputs it follows, by name: "X1 X2 X3 X4"
  std::string_view unit_time{};         // Integral/Derivative: the time connector that scales

  constexpr PinSpec unit_as(std::string_view inputs) const {
    PinSpec p = *this;
    p.unit_flow = UnitFlow::Same;
    p.unit_from = inputs;
    return p;
  }
  constexpr PinSpec unit_integral(std::string_view input, std::string_view time_pin) const {
    PinSpec p = *this;
    p.unit_flow = UnitFlow::Integral;
    p.unit_from = input;
    p.unit_time = time_pin;
    return p;
  }
  constexpr PinSpec unit_derivative(std::string_view input, std::string_view time_pin) const {
    PinSpec p = unit_integral(input, time_pin);
    p.unit_flow = UnitFlow::Derivative;
    return p;
  }
  constexpr PinSpec range(double lo, double hi) const { PinSpec p = *this; p.min = lo; p.max = hi; return p; }
  constexpr PinSpec need() const { PinSpec p = *this; p.required = true; return p; }
};

constexpr PinSpec in(std::string_view name, DataType t, double def, std::string_view unit, std::string_view doc) {
  return PinSpec{name, PinDir::In, t, def, unit, doc};
}
// A DCC time connector (PinSpec::time): REAL in ms, default def_ms, never negative.
constexpr PinSpec time_in(std::string_view name, double def_ms, std::string_view doc) {
  PinSpec p{name, PinDir::In, DataType::REAL, def_ms, "ms", doc, 0, std::numeric_limits<float>::max()};
  p.time = true;
  return p;
}
constexpr PinSpec out(std::string_view name, DataType t, std::string_view unit, std::string_view doc, double init = 0) {
  return PinSpec{name, PinDir::Out, t, init, unit, doc};
}

// What a block sees when it runs: its connectors (by declaration index), its
// state and TA, the sampling time of its runtime group. Each connector is a
// pointer straight to its value in the signal arrays, resolved once when the
// context is made: one load to find a value, nothing allocated or looked up.
class BlockIo {
 public:
  BlockIo(void* const* pins, void* state, double ta) : pins_(pins), state_(state), ta_(ta) {}

  bool boolean(int p) const { return *at<std::uint8_t>(p) != 0; }
  std::int16_t int16(int p) const { return *at<std::int16_t>(p); }
  std::int32_t dint(int p) const { return *at<std::int32_t>(p); }
  float real(int p) const { return *at<float>(p); }
  double lreal(int p) const { return *at<double>(p); }

  void set_bool(int p, bool v) const { *at<std::uint8_t>(p) = v ? 1 : 0; }
  void set_int(int p, std::int16_t v) const { *at<std::int16_t>(p) = v; }
  void set_dint(int p, std::int32_t v) const { *at<std::int32_t>(p) = v; }
  void set_real(int p, float v) const { *at<float>(p) = v; }
  void set_lreal(int p, double v) const { *at<double>(p) = v; }

  // Any type by its DataType: value<DataType::WORD>(p), put<DataType::WORD>(p, v).
  template <DataType T> typename cpp_type<T>::type value(int p) const { return *at<typename cpp_type<T>::type>(p); }
  template <DataType T> void put(int p, typename cpp_type<T>::type v) const {
    if constexpr (T == DataType::BOOL) *at<std::uint8_t>(p) = v ? 1 : 0;
    else *at<typename cpp_type<T>::type>(p) = v;
  }

  float ta() const { return static_cast<float>(ta_); }  // s, as REAL: free blocks compute in float
  // ms, as REAL: what a DCC block divides its time connectors (in ms) by. Exact for every
  // sampling time that is a whole number of µs below 16.7 s (the float holds it to 2^-24 relative).
  float ta_ms() const { return static_cast<float>(ta_ * 1000.0); }
  double ta_lreal() const { return ta_; }              // s, for the plant models

  template <class S> S& state() const { return *static_cast<S*>(state_); }

 private:
  template <class T> T* at(int p) const { return static_cast<T*>(pins_[p]); }
  void* const* pins_;
  void* state_;
  double ta_;
};

using BlockFn = void (*)(BlockIo&);

// A step whose definition a natively compiled chart can include and inline
// (engine/native.hpp): the header that defines it and its qualified C++ name.
// A step without one still runs natively, called through its pointer. A
// native step uses only basic IEEE operations and exact functions (the
// compiler folds constants with them) and never reads its own outputs.
struct NativeStep {
  BlockFn fn = nullptr;
  std::string_view header;    // "blocks/add.hpp", relative to the source tree
  std::string_view function;  // "fbc::blocks::add::two": callable as function(BlockIo&)
};

// What is known of a block instance's inputs before it runs: which hold a
// literal that nothing writes during a run (a value in the chart, a default,
// not a parameter or an interface input), and that literal.
class FixedInputs {
 public:
  FixedInputs(const std::uint8_t* fixed, const double* values) : fixed_(fixed), values_(values) {}
  bool fixed(int p) const { return fixed_[p] != 0; }
  double value(int p) const { return values_[p]; }
  // Fixed at exactly v, sign of zero included (x + 0 and x + (−0) differ for x = −0).
  bool fixed_at(int p, double v) const {
    return fixed(p) && value(p) == v && std::signbit(value(p)) == std::signbit(v);
  }

 private:
  const std::uint8_t* fixed_;
  const double* values_;
};

// A real-valued part of a block's state (count consecutive REAL or LREAL values
// at offset in its State), declared so analyses such as linearisation can
// perturb it. Logic state (flags, counters) is not declared.
struct StateVar {
  std::string_view name;
  std::size_t offset = 0;
  DataType type = DataType::REAL;  // REAL (float) or LREAL (double)
  std::size_t count = 1;
};

// Calls fn with each name of a space-separated list ("X1 X2 X3 X4", PinSpec::unit_from).
template <class Fn> void for_each_name(std::string_view list, Fn fn) {
  while (!list.empty()) {
    const std::size_t sp = list.find(' ');
    if (sp != 0) fn(list.substr(0, sp));
    if (sp == std::string_view::npos) break;
    list.remove_prefix(sp + 1);
  }
}

struct BlockType {
  std::string_view name;        // DCC type name: "INT", "ADD_I", ...
  std::string_view family;      // "arithmetic", "closed-loop", "drive", ... (docs grouping)
  std::string_view summary;     // one line
  std::string_view algorithm;   // the discrete algorithm, and any assumption made
  // The public text that confirms its connectors and algorithm (title, edition,
  // section), and what of them it leaves assumed; empty: all of it is assumed.
  std::string_view confirmed_by{};
  // For an assumed type (confirmed_by empty): what it rests on where that is more than its name,
  // such as DCC's naming table for a typed form of a known block. Empty: nothing but the name.
  std::string_view assumed_basis{};
  std::vector<PinSpec> pins;
  bool dcc_standard = true;     // false: simulation only (the drive/plant set)
  // Its numbered connectors (PLI20's A1..A20) are a fixed array, not generic inputs whose number a
  // chart sets (ADD's X1..Xn): every one of them exists in DCC and a port writes each.
  bool fixed_arrays = false;
  // A plant model integrates its inputs over the cycle that just ended, so
  // reading them as last written is its sampling (zero-order hold), not a
  // one-cycle delay: loops closed through it are not reported as feedback.
  bool plant = false;
  std::vector<StateVar> states{};  // its real-valued state; empty if it has none
  std::size_t state_size = 0;
  std::size_t state_align = 1;
  BlockFn init = nullptr;       // at reset, after the inputs hold their values
  BlockFn step = nullptr;       // every execution of the block's runtime group
  // Optional: a step for one instance that relies on its fixed inputs (an adder
  // whose X3 and X4 are 0 adds two numbers). It must give the same bits as
  // step; returning null keeps step.
  BlockFn (*specialize)(const FixedInputs&) = nullptr;
  // The steps above (step, and those specialize picks) that native code can inline.
  std::vector<NativeStep> native{};

  // True where input `pin` is one an output's unit follows (PinSpec::unit_from names it).
  bool unit_follows(std::string_view pin) const {
    bool found = false;
    for (const auto& p : pins) for_each_name(p.unit_from, [&](std::string_view n) { found = found || n == pin; });
    return found;
  }

  int pin_index(std::string_view pin) const {
    for (std::size_t k = 0; k < pins.size(); ++k)
      if (pins[k].name == pin) return static_cast<int>(k);
    return -1;
  }
};

// Binds a block's State struct and its reset/step functions into a BlockType.
// State must be trivially copyable: the run state is plain memory, copied and
// reset freely.
// The step with_state binds: a named function, so native code can name it too
// ("fbc::step_with<fbc::blocks::pt1::State, fbc::blocks::pt1::step>").
template <class State, void (*Step)(BlockIo&, State&)> void step_with(BlockIo& io) { Step(io, io.state<State>()); }

template <class State, void (*Init)(BlockIo&, State&), void (*Step)(BlockIo&, State&)>
BlockType with_state(BlockType t) {
  static_assert(std::is_trivially_copyable_v<State> && std::is_trivially_destructible_v<State>);
  t.state_size = sizeof(State);
  t.state_align = alignof(State);
  t.init = [](BlockIo& io) {
    State& s = *::new (&io.state<State>()) State{};
    Init(io, s);
  };
  t.step = step_with<State, Step>;
  return t;
}

template <void (*Step)(BlockIo&)>
BlockType stateless(BlockType t) {
  t.step = Step;
  return t;
}

// A file-scope object of this type registers a block type at start-up.
struct BlockRegistration {
  explicit BlockRegistration(BlockType t);
};

}  // namespace fbc
