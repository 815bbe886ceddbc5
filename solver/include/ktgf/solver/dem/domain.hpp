// The DEM domain: per-axis periodicity (with the box [lo, hi)) and plane walls.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "ktgf/solver/common/vec.hpp"

namespace ktgf::solver::dem {

/// A plane wall {x : (x - point) . normal = 0}; particles live on the side the unit normal points to.
template <int D>
struct Wall {
  Vec<D> point{};
  Vec<D> normal{};
  double e = 0.9;   ///< particle-wall normal restitution
  double mu = 0.0;  ///< particle-wall friction coefficient (tangential model permitting)
};

template <int D>
struct Domain {
  Vec<D> lo{}, hi{};
  std::array<bool, D> periodic{};
  std::vector<Wall<D>> walls;

  /// Lees-Edwards sliding boundaries (homogeneous simple shear u_x = shear_rate * (y - lo_y)):
  /// the periodic images at y +- L_y are displaced by +-le_offset along x and move at
  /// +-shear_rate L_y along x. Active when shear_rate != 0 (needs x and y periodic). le_offset
  /// is the accumulated shear_rate L_y t, kept in [0, L_x) by advance_shear().
  double shear_rate = 0.0;
  double le_offset = 0.0;
  double le_shift_total = 0.0;  ///< unwrapped shear_rate L_y t (for the neighbour-rebuild test)

  [[nodiscard]] double length(int k) const noexcept { return hi[k] - lo[k]; }
  [[nodiscard]] bool sheared() const noexcept { return D >= 2 && shear_rate != 0.0; }
  /// x-velocity jump of the image one box up, shear_rate L_y [m/s].
  [[nodiscard]] double le_velocity() const noexcept { return shear_rate * (hi[1] - lo[1]); }
  /// Advance the Lees-Edwards offset by one time step.
  void advance_shear(double dt) noexcept {
    if (!sheared()) return;
    const double lx = hi[0] - lo[0];
    le_offset += le_velocity() * dt;
    le_shift_total += le_velocity() * dt;
    le_offset -= lx * std::floor(le_offset / lx);
  }
  /// Minimum-image separation along periodic axes (in place). Valid for |d| < 3L/2, which
  /// holds between neighbour rebuilds (positions are wrapped at each rebuild and move less
  /// than the skin before the next); a compare instead of a division in the pair loop.
  /// Returns the y image index s in {-1, 0, 1} used under Lees-Edwards (d += s (offset, L_y)):
  /// the partner's image velocity is then v + s shear_rate L_y e_x (0 without shear).
  [[gnu::always_inline]] int minimum_image(Vec<D>& d) const noexcept {
    if (sheared()) return minimum_image_le(d);
    for (int k = 0; k < D; ++k)
      if (periodic[k]) {
        const double l = hi[k] - lo[k];
        if (d[k] > 0.5 * l) d[k] -= l;
        else if (d[k] < -0.5 * l) d[k] += l;
      }
    return 0;
  }
  /// minimum_image under Lees-Edwards shear (out of line: the pair loop inlines the plain case).
  int minimum_image_le(Vec<D>& d) const noexcept {
    int s = 0;
    const double ly = hi[1] - lo[1], lx = hi[0] - lo[0];
    if (d[1] > 0.5 * ly) s = -1;
    else if (d[1] < -0.5 * ly) s = 1;
    d[1] += s * ly;
    d[0] += s * le_offset;
    d[0] -= lx * std::nearbyint(d[0] / lx);
    for (int k = 2; k < D; ++k)
      if (periodic[k]) {
        const double l = hi[k] - lo[k];
        if (d[k] > 0.5 * l) d[k] -= l;
        else if (d[k] < -0.5 * l) d[k] += l;
      }
    return s;
  }
  /// Bring particle coordinates (and, under Lees-Edwards, its x velocity) into the box: a
  /// crossing of the y boundary shifts x by -+le_offset and v_x by -+shear_rate L_y.
  void wrap_particle(double* xs[D], double& vx) const noexcept {
    if (sheared()) {
      const double ly = hi[1] - lo[1];
      double s = -std::floor((*xs[1] - lo[1]) / ly);  // images to add
      if (*xs[1] + s * ly >= hi[1]) s -= 1;         // round-off at the upper edge
      if (s != 0) {
        *xs[1] = std::max(lo[1], *xs[1] + s * ly);
        *xs[0] += s * le_offset;
        vx += s * le_velocity();
      }
    }
    for (int k = 0; k < D; ++k)
      if (k != 1 || !sheared()) *xs[k] = wrap(k, *xs[k]);
  }
  /// Wrap a coordinate into [lo, hi) on a periodic axis.
  [[nodiscard]] double wrap(int k, double x) const noexcept {
    if (!periodic[k]) return x;
    const double l = hi[k] - lo[k];
    double y = x - l * std::floor((x - lo[k]) / l);
    if (y >= hi[k]) y -= l;  // round-off at the upper edge
    return y;
  }
  /// Volume (3D) or area (2D) of the box.
  [[nodiscard]] double measure() const noexcept {
    double v = 1;
    for (int k = 0; k < D; ++k) v *= hi[k] - lo[k];
    return v;
  }
};

}  // namespace ktgf::solver::dem
