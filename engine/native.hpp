// Native charts: a chart's runtime groups written out as C++, built into a
// shared library by the C++ compiler and flags fbchart itself was built with,
// and run by a Context in place of its loop over the blocks. Blocks whose type
// has a NativeStep are inlined: values pass in registers from block to block,
// as in a chart written by hand. Any other block is called through its step
// pointer, as the interpreter does. Same code, same compiler, same flags: the
// results are bit-identical to the interpreter's (tests/engine/test_native.cpp).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/context.hpp"

namespace fbc {

struct NativeOptions {
  std::string compiler;         // empty: $FBCHART_CXX, else the compiler fbchart was built with
  std::string flags;            // empty: $FBCHART_NATIVE_FLAGS, else fbchart's own optimisation flags
  std::size_t blocks_per_function = 256;  // at most, in one function: keeps the compiler's time linear
  // A function of more code than this gets half as many blocks, until it fits: the compiler's
  // time per block grows with a function's size (32 straight-line blocks are about 10 KiB; a run
  // of like blocks, one loop, stays whole).
  std::size_t bytes_per_function = 10 * 1024;
  // Generated code of more than 512 KiB (or of more than this) is written as several C++ files
  // of equal shares (whole functions), one per compiler that may run at once (`jobs`), or more
  // files of at most this size each (a compiler's memory goes with its file), compiled at once,
  // then linked: a compiler's time goes with its file's size, and each file costs its headers
  // again (0.2 s precompiled, 0.7 s parsed).
  std::size_t bytes_per_file = 2 * 1024 * 1024;
  std::size_t jobs = 0;  // compilers at once; 0: as many as fbchart may use CPUs (its affinity mask)
  // A chart of every block inlined, at most kTickLoopMaxGroups groups and this much code also gets
  // one loop over many ticks (Context::run_ticks), its groups inline in it: the values a group
  // carries from one tick to its next (an integrator's output read at the group's start) stay in
  // registers instead of going through memory each tick. 0: none.
  std::size_t bytes_per_tick_loop = 32 * 1024;
  std::string keep_source;      // non-empty: also write the generated C++ to this file (all files, in order)
  // Where built libraries are kept for the next run with the same source, compiler, flags and
  // fbchart headers. Empty: $FBCHART_NATIVE_CACHE, else $XDG_CACHE_HOME/fbchart/native, else
  // ~/.cache/fbchart/native. "off": build every time. A folder that cannot be written is not used.
  std::string cache_dir;
  // With fbchart's own compiler and flags, its headers as precompiled when it was built (by
  // CMakeLists.txt, beside them when installed): about 0.5 s less a compile. false: parse them.
  bool precompiled_headers = true;
  // Unset: every signal is computed and stored, as the interpreter does. Set:
  // the signals the run reads (its traces, metrics). An output of an inlined
  // block that no block reads, that is no output of the chart and is not
  // listed is left out, as a compiler drops a result nobody uses: its slot
  // keeps its initial value (a limiter's QU and QL next to a used Y, say).
  std::optional<std::vector<Slot>> observed;
};

// The compiler could not be run, or failed; what() holds its command and first lines of output.
struct NativeBuildError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The generated C++ of ctx's chart, with the steps ctx bound: its files one after the other.
std::string native_source(const Context& ctx, const NativeOptions& options = {});

// The outputs native code built with options leaves out (see NativeOptions::observed).
std::vector<Slot> unobserved_outputs(const Context& ctx, const NativeOptions& options);

// A loaded library of one compiled chart's groups. Immutable: any number of
// contexts of that chart can run on it, from any number of threads.
class NativeCode {
 public:
  NativeCode(const NativeCode&) = delete;
  NativeCode& operator=(const NativeCode&) = delete;
  ~NativeCode();

  const CompiledChart* chart() const { return chart_; }
  const std::vector<BlockFn>& steps() const { return steps_; }  // as bound when generated
  const std::vector<NativeGroupFn>& groups() const { return groups_; }
  NativeTicksFn ticks() const { return ticks_; }  // the loop over many ticks, or null (bytes_per_tick_loop)
  // The slots that loop holds in locals: read in a group before the group writes them.
  const std::vector<Slot>& carried() const { return carried_; }
  std::size_t inlined() const { return inlined_; }  // blocks compiled in
  std::size_t called() const { return called_; }    // blocks called through their step pointer
  const std::vector<Slot>& left_out() const { return left_out_; }  // unobserved_outputs() when built
  double build_seconds() const { return build_s_; }  // generating, and compiling or finding in the cache
  bool from_cache() const { return from_cache_; }      // the library was built by an earlier run
  bool precompiled_headers() const { return precompiled_; }  // compiled (or to be) with them
  const std::string& command() const { return command_; }     // the compiler and its flags, no file
  const std::string& library_path() const { return library_path_; }  // in the cache; else removed once loaded

 private:
  friend std::shared_ptr<const NativeCode> build_native(const Context&, const NativeOptions&);
  NativeCode() = default;
  void* library_ = nullptr;
  std::shared_ptr<const CompiledChart> keep_;
  const CompiledChart* chart_ = nullptr;
  std::vector<BlockFn> steps_;
  std::vector<NativeGroupFn> groups_;
  NativeTicksFn ticks_ = nullptr;
  std::vector<Slot> carried_;
  std::vector<Slot> left_out_;
  std::size_t inlined_ = 0, called_ = 0;
  double build_s_ = 0;
  bool from_cache_ = false;
  bool precompiled_ = false;
  std::string command_;
  std::string library_path_;
};

// Generates, compiles and loads the native code of ctx's chart. Throws
// NativeBuildError. Takes seconds (the C++ compiler runs): build once, run many.
std::shared_ptr<const NativeCode> build_native(const Context& ctx, const NativeOptions& options = {});

}  // namespace fbc
