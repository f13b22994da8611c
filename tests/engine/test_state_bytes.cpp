// A block state must hold no byte its block leaves undefined: states are
// compared and copied byte for byte (native code against the interpreter,
// snapshots). A state struct with padding that a block fills by copying a whole
// temporary gets whatever the stack held there, and the interpreter and native
// code leave different things on the stack (MECH_RIGID's substep count did,
// under ASan). Each block type is stepped twice from here, once over a stack
// filled with 0x00 and once over one filled with 0xA5: its state bytes must agree.
#include <catch2/catch.hpp>

#include <cstring>

#include "engine/registry.hpp"
#include "tests/support/block_harness.hpp"

using namespace fbc;
using namespace fbc::testing;

#ifdef __SANITIZE_ADDRESS__
// ASan's run-time switch for frames on its fake stack (detect_stack_use_after_return):
// there each function's frame comes from a pool of its own size, out of reach of a fill.
extern "C" int __asan_option_detect_stack_use_after_return;
#endif

namespace {

// Frames on the real stack while it lives.
class RealStack {
 public:
#ifdef __SANITIZE_ADDRESS__
  RealStack() : saved_(__asan_option_detect_stack_use_after_return) { __asan_option_detect_stack_use_after_return = 0; }
  ~RealStack() { __asan_option_detect_stack_use_after_return = saved_; }

 private:
  int saved_;
#endif
};

// Fills the stack below the caller with `byte`, where the next call's frames will be.
[[gnu::noinline]] void fill_stack(unsigned char byte) {
  unsigned char area[16 * 1024];
  std::memset(area, byte, sizeof area);
  asm volatile("" : : "r"(area) : "memory");  // the fill is not optimised away
}

[[gnu::noinline]] void step_over(BlockHarness& h, unsigned char byte) {
  fill_stack(byte);
  h.step();
}

}  // namespace

TEST_CASE("block states hold only the bytes their blocks define: stacks filled differently give the same states",
          "[blocks]") {
  [[maybe_unused]] const RealStack real_stack;
  int stateful = 0;
  for (const BlockType* t : BlockRegistry::global().all()) {
    if (t->state_size == 0) continue;
    INFO(t->name);
    ++stateful;
    fill_stack(0x00);
    BlockHarness a(t->name, 1e-3);
    fill_stack(0xA5);
    BlockHarness b(t->name, 1e-3);
    if (a.state_bytes() != b.state_bytes()) FAIL("state bytes differ after reset");
    for (int k = 0; k < 5; ++k) {
      step_over(a, 0x00);
      step_over(b, 0xA5);
      if (a.state_bytes() != b.state_bytes()) FAIL("state bytes differ after step " << k);
    }
  }
  CHECK(stateful >= 20);
}
