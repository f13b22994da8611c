// INT: integrator with limits and setting, the SINAMICS free block's algorithm (in int.hpp).
#include "blocks/int.hpp"

namespace fbc::blocks::integrator {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "INT",
    .family = "closed-loop",
    .summary = "Integrator with limits and setting",
    .algorithm = "Y(n) = Y(n-1) + (TA/TI)·X(n) in REAL, TI limited to TI >= TA. S = 1 sets Y = SV (tracking while "
                 "S stays 1, integrating from SV when S falls). Y is limited to LL <= Y <= LU; QU / QL are 1 while "
                 "Y is at LU / LL. If LL >= LU then Y = LU and both flags are 1. Y(-1) = 0 after reset.",
    .confirmed_by = "SINAMICS S110 Function Manual 06/2012 (6SL3097-4AB10-0BP4), free function block INT, 7.3.8.23: "
                    "connectors and algorithm",
    .pins = {in("X", DataType::REAL, 0, "", "input"), in("LU", DataType::REAL, kRealMax, "", "upper limit"),
             in("LL", DataType::REAL, -kRealMax, "", "lower limit"),
             time_in("TI", 1000, "integration time constant, limited to TI >= TA"),
             in("SV", DataType::REAL, 0, "", "setting value"), in("S", DataType::BOOL, 0, "", "set: 1 sets Y = SV"),
             out("Y", DataType::REAL, "", "output").unit_integral("X", "TI"), out("QU", DataType::BOOL, "", "Y is at the upper limit"),
             out("QL", DataType::BOOL, "", "Y is at the lower limit")},
    .states = {{"y", offsetof(State, y)}},
    .native = {{step_with<State, step>, "blocks/int.hpp",
                "fbc::step_with<fbc::blocks::integrator::State, fbc::blocks::integrator::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::integrator
