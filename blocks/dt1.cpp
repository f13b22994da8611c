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
                 "quotient. Set (S = 1): Y = SV and YPT = X - SV·T1/TD, the smoothing state at which the output equation "
                 "gives SV (so Y goes on from SV when S falls); with TD = 0 both outputs hold while S = 1.",
    .confirmed_by = "Beschreibung der DCC-Standardbausteine, Funktionshandbuch 07/2016 (6SL3097-4AQ00-0AP4), 8.4 DT1, "
                    "p. 343: connectors X, TD, T1, SV, S, Y, YPT; TD >= 0, T1 >= TA internally; S = 1 sets Y = SV and "
                    "the smoothing output, both hold with TD = 0. Assumed: the discrete form, YPT's set value (the "
                    "page's formula is a picture that could not be read), the time unit ms (as PT1's, 02/2012 7.11)",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             time_in("TD", 1000, "derivative action time, TD >= 0"),
             time_in("T1", 0, "smoothing time constant, limited to T1 >= TA"),
             in("SV", DataType::REAL, 0, "", "setting value of Y"),
             in("S", DataType::BOOL, 0, "", "set: 1 sets Y = SV (both outputs hold while TD = 0)"),
             out("Y", DataType::REAL, "", "output").unit_derivative("X", "TD"),
             out("YPT", DataType::REAL, "", "output of the smoothing stage").unit_as("X")},
    .states = {{"ypt", offsetof(State, ypt)}},
    .native = {{step_with<State, step>, "blocks/dt1.hpp",
                "fbc::step_with<fbc::blocks::dt1::State, fbc::blocks::dt1::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::dt1
