// DT1: differentiator with first-order smoothing (the algorithm is in dt1.hpp).
#include "blocks/dt1.hpp"

namespace fbc::blocks::dt1 {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "DT1",
    .family = "closed-loop",
    .summary = "Differentiator with smoothing: Y = X · TD·s / (1 + T1·s)",
    .algorithm = "YPT(n) = YPT(n-1) + (TA/T1)·(X(n) - YPT(n-1)) (the PT1 smoothing stage); "
                 "Y(n) = (TD/T1)·(X(n) - YPT(n-1)), which is (YPT(n) - YPT(n-1))·TD/TA computed without the "
                 "float32 cancellation of the difference; in REAL. TD >= 0 and T1 >= TA internally. YPT(-1) = 0 "
                 "after reset. Assumption: the smoothing stage is the PT1 of this library and Y its difference "
                 "quotient.",
    .confirmed_by = "Description of the DCC standard blocks, Function Manual 07/2016, 8.4: connectors TD, T1, Y, YPT, "
                    "TD >= 0, T1 >= TA; the discrete form is assumed",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             in("TD", DataType::REAL, 1, "s", "derivative action time, TD >= 0").range(0, kRealMax),
             in("T1", DataType::REAL, 0, "s", "smoothing time constant, limited to T1 >= TA").range(0, kRealMax),
             out("Y", DataType::REAL, "", "output"), out("YPT", DataType::REAL, "", "output of the smoothing stage")},
    .states = {{"ypt", offsetof(State, ypt)}},
    .native = {{step_with<State, step>, "blocks/dt1.hpp",
                "fbc::step_with<fbc::blocks::dt1::State, fbc::blocks::dt1::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::dt1
