// TEST_PROBE: a block that only the test binary has. It logs its ID at every
// execution, so tests can see the exact order the scheduler runs blocks in.
#include "tests/support/probe_block.hpp"

#include "engine/block_type.hpp"

namespace fbc::testing {

ProbeLog& probe_log() {
  static ProbeLog log;
  return log;
}

namespace {

enum ProbePin : int { kProbeId, kProbeX, kProbeY, kProbeN };

struct ProbeState {
  std::int32_t n;
};

void probe_reset(BlockIo&, ProbeState& s) { s.n = 0; }

void probe_step(BlockIo& io, ProbeState& s) {
  ProbeLog& log = probe_log();
  if (log.size < log.ids.size()) log.ids[log.size++] = io.dint(kProbeId);
  io.set_real(kProbeY, io.real(kProbeX));  // pass-through, so a probe can sit in a data path
  io.set_dint(kProbeN, ++s.n);
}

const BlockRegistration probe_registration{with_state<ProbeState, probe_reset, probe_step>({
    .name = "TEST_PROBE",
    .family = "test",
    .summary = "test-only: logs its ID at every execution, passes X to Y, counts executions in N",
    .algorithm = "log(ID); Y = X; N = N + 1",
    .pins = {in("ID", DataType::DINT, 0, "", "id written to the log"), in("X", DataType::REAL, 0, "", "input"),
             out("Y", DataType::REAL, "", "Y = X"), out("N", DataType::DINT, "", "executions since reset")},
    .dcc_standard = false,
})};

}  // namespace
}  // namespace fbc::testing
