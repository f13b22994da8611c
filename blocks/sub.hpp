// SUB, SUB_I, SUB_D: the algorithm, inline so that natively compiled charts
// (engine/native.hpp) inline it too; sub.cpp registers the types.
#pragma once

#include "blocks/typed.hpp"

namespace fbc::blocks::sub {

enum : int { X1, X2, Y, QF };

template <DataType T> void step(BlockIo& io) {
  if constexpr (T == DataType::REAL) {
    put<T>(io, Y, io.real(X1) - io.real(X2));
  } else {
    const auto r = saturate<T>(std::int64_t{get<T>(io, X1)} - get<T>(io, X2));
    put<T>(io, Y, r.value);
    io.set_bool(QF, r.overflow);
  }
}

}  // namespace fbc::blocks::sub
