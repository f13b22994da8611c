// AVA, AVA_I, AVA_D: the algorithm, inline so that natively compiled charts
// (engine/native.hpp) inline it too; ava.cpp registers the types.
#pragma once

#include <cmath>

#include "blocks/typed.hpp"

namespace fbc::blocks::ava {

enum : int { X, Y, SN, QF };

template <DataType T> void step(BlockIo& io) {
  const value_t<T> x = get<T>(io, X);
  io.set_bool(SN, x < 0);
  if constexpr (T == DataType::REAL) {
    put<T>(io, Y, std::fabs(x));
  } else {
    const auto r = saturate<T>(x < 0 ? -std::int64_t{x} : std::int64_t{x});  // |MIN| does not fit
    put<T>(io, Y, r.value);
    io.set_bool(QF, r.overflow);
  }
}

}  // namespace fbc::blocks::ava
