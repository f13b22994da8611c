// NCM, NCM_I, NCM_D: the algorithm, inline so that natively compiled charts
// (engine/native.hpp) inline it too; ncm.cpp registers the types.
#pragma once

#include "blocks/typed.hpp"

namespace fbc::blocks::ncm {

enum : int { X1, X2, QU, QE, QL };

template <DataType T> void step(BlockIo& io) {
  const value_t<T> x1 = get<T>(io, X1), x2 = get<T>(io, X2);
  io.set_bool(QU, x1 > x2);
  io.set_bool(QE, x1 == x2);
  io.set_bool(QL, x1 < x2);
}

}  // namespace fbc::blocks::ncm
