// ADD, ADD_I, ADD_D: the algorithm, inline so that natively compiled charts
// (engine/native.hpp) inline it too; add.cpp registers the types.
#pragma once

#include "blocks/typed.hpp"

namespace fbc::blocks::add {

enum : int { X1, X2, X3, X4, Y, QF };

template <DataType T> void step(BlockIo& io) {
  if constexpr (T == DataType::REAL) {
    put<T>(io, Y, io.real(X1) + io.real(X2) + io.real(X3) + io.real(X4));
  } else {
    const std::int64_t s = std::int64_t{get<T>(io, X1)} + get<T>(io, X2) + get<T>(io, X3) + get<T>(io, X4);
    const auto r = saturate<T>(s);
    put<T>(io, Y, r.value);
    io.set_bool(QF, r.overflow);
  }
}

// X3 = X4 = +0, as most adders in a chart have them: (X1 + X2) + 0 gives the
// same bits as ((X1 + X2) + 0) + 0 (adding +0 turns −0 into +0; a second time
// changes nothing) with one dependent add fewer.
inline void two(BlockIo& io) { put<DataType::REAL>(io, Y, (io.real(X1) + io.real(X2)) + 0.0f); }

}  // namespace fbc::blocks::add
