// NSW, NSW_I, NSW_D: the algorithm, inline so that natively compiled charts
// (engine/native.hpp) inline it too; nsw.cpp registers the types.
#pragma once

#include "blocks/typed.hpp"

namespace fbc::blocks::nsw {

enum : int { X0, X1, I, Y };

// Both inputs are read and one value picked, not one connector: native code then selects in a
// register instead of loading through a pointer it picked (issue 19, the DEML loop).
template <DataType T> void step(BlockIo& io) {
  const auto x0 = get<T>(io, X0), x1 = get<T>(io, X1);
  put<T>(io, Y, io.boolean(I) ? x1 : x0);
}

}  // namespace fbc::blocks::nsw
