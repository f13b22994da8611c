// The DCC limiting rule shared by LIM, INT, PIC: LL <= Y <= LU with a flag at
// each limit; crossed limits (LL >= LU) give LU with both flags.
#pragma once

namespace fbc::blocks {

template <class T> struct Limited {
  T y;
  bool qu, ql;  // at (or beyond) the upper / lower limit
};

template <class T> Limited<T> limit(T x, T lu, T ll) {
  if (x < lu && x > ll) [[likely]] return {x, false, false};  // the usual case first, one branch (implies ll < lu)
  if (ll >= lu) return {lu, true, true};
  if (x >= lu) return {lu, true, false};
  if (x <= ll) return {ll, false, true};
  return {x, false, false};
}

}  // namespace fbc::blocks
