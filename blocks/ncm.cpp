// NCM, NCM_I, NCM_D: numeric comparator.
#include "blocks/typed.hpp"

namespace fbc::blocks {
namespace {

enum : int { X1, X2, QU, QE, QL };

template <DataType T> void step(BlockIo& io) {
  const value_t<T> x1 = get<T>(io, X1), x2 = get<T>(io, X2);
  io.set_bool(QU, x1 > x2);
  io.set_bool(QE, x1 == x2);
  io.set_bool(QL, x1 < x2);
}

std::vector<PinSpec> pins(DataType t) {
  return {in("X1", t, 0, "", "input 1"), in("X2", t, 0, "", "input 2"), out("QU", DataType::BOOL, "", "X1 > X2"),
          out("QE", DataType::BOOL, "", "X1 = X2"), out("QL", DataType::BOOL, "", "X1 < X2")};
}

constexpr std::string_view kAlgo = "Exactly one of QU (X1 > X2), QE (X1 = X2), QL (X1 < X2) is 1.";

const TypedRegistration reg{{"NCM", "NCM_I", "NCM_D"},
                            {step<DataType::REAL>, step<DataType::INT>, step<DataType::DINT>},
                            {.family = "comparison",
                             .summary = "Numeric comparator: QU = X1 > X2, QE = X1 = X2, QL = X1 < X2",
                             .real_algorithm = "Exactly one of QU (X1 > X2), QE (X1 = X2), QL (X1 < X2) is 1; the "
                                               "values are compared exactly as float32 (+0.0 = -0.0).",
                             .int_algorithm = kAlgo},
                            pins};

}  // namespace
}  // namespace fbc::blocks
