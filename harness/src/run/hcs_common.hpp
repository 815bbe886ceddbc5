// Shared by the homogeneous-cooling scenes (dem_hcs soft, dem_hcs_hard event-driven): the
// periodic box of n particles of diameter d at solid fraction alpha_s (area fraction in 2D) and
// the simple cubic (square) lattice start.
#pragma once
#include <cmath>
#include <cstddef>

#include "ktgf/solver/dem/domain.hpp"
#include "ktgf/solver/dem/particles.hpp"
#include "scene.hpp"

namespace ktgf::harness::run {

/// Sets `dom` to the periodic box [0, l]^D holding n particles of diameter d at fraction alpha,
/// and calls add(x) for the n lattice sites (centres of a side^D lattice, side = ceil(n^(1/D)),
/// filled along x, then y, then z). Returns l. Throws Error("alpha_s: ...") when the lattice
/// spacing is not larger than d.
template <int D, class Add>
double hcs_lattice_start(std::size_t n, double alpha, double d, solver::dem::Domain<D>& dom, Add&& add) {
  const double r = d / 2;
  const double vol = double(n) * solver::dem::Particles<D>::measure(r) / alpha;
  const double l = D == 3 ? std::cbrt(vol) : std::sqrt(vol);
  for (int k = 0; k < D; ++k) {
    dom.lo[k] = 0;
    dom.hi[k] = l;
    dom.periodic[k] = true;
  }
  const auto side = std::size_t(std::ceil((D == 3 ? std::cbrt(double(n)) : std::sqrt(double(n))) - 1e-9));
  const double a = l / double(side);
  if (a <= d) throw Error("alpha_s: too dense for the lattice start");
  for (std::size_t q = 0; q < n; ++q) {
    solver::Vec<D> x;
    std::size_t rest = q;
    for (int k = 0; k < D; ++k) {
      x[k] = (double(rest % side) + 0.5) * a;
      rest /= side;
    }
    add(x);
  }
  return l;
}

}  // namespace ktgf::harness::run
