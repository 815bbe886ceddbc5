// Internal helpers of the 2D two-fluid bed (grid2d*.cpp), not part of the public interface.
#pragma once
#include <algorithm>
#include <cmath>

namespace ktgf::solver::tfm::detail {

// van Leer limited upwind value at the face between cells (lo, hi) of a 1D line `at(k)`, k in [0, n).
// periodic: the far upwind index is not clamped (`at` wraps its argument itself).
template <class At>
double tvd(At&& at, int n, int lo, bool positive, bool periodic = false) {
  const int hi = lo + 1;
  const int up = positive ? lo : hi, down = positive ? hi : lo, upup = positive ? lo - 1 : hi + 1;
  const double qu = at(up), d1 = at(down) - qu, d0 = qu - at(periodic ? upup : std::clamp(upup, 0, n - 1));
  double phi = 0;
  if (d1 * d0 > 0) {
    const double r = d0 / d1;
    phi = (r + std::abs(r)) / (1 + std::abs(r));
  }
  return qu + 0.5 * phi * d1;
}

}  // namespace ktgf::solver::tfm::detail
