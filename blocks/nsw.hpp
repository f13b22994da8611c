// NSW, NSW_I, NSW_D: the algorithm, inline so that natively compiled charts
// (engine/native.hpp) inline it too; nsw.cpp registers the types.
#pragma once

#include "blocks/typed.hpp"

namespace fbc::blocks::nsw {

enum : int { X0, X1, I, Y };

template <DataType T> void step(BlockIo& io) { put<T>(io, Y, get<T>(io, io.boolean(I) ? X1 : X0)); }

}  // namespace fbc::blocks::nsw
