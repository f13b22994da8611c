// LIM, LIM_I, LIM_D: the algorithm, inline so that natively compiled charts
// (engine/native.hpp) inline it too; lim.cpp registers the types.
#pragma once

#include "blocks/limit.hpp"
#include "blocks/typed.hpp"

namespace fbc::blocks::lim {

enum : int { X, LU, LL, Y, QU, QL };

template <DataType T> void step(BlockIo& io) {
  const auto r = limit(get<T>(io, X), get<T>(io, LU), get<T>(io, LL));
  put<T>(io, Y, r.y);
  io.set_bool(QU, r.qu);
  io.set_bool(QL, r.ql);
}

}  // namespace fbc::blocks::lim
