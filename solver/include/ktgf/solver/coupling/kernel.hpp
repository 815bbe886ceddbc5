// Deposition and interpolation kernels of the Euler-Lagrange coupling, for a Cartesian gas grid
// of any dimension G (1D column now, the 2D two-fluid grid later) under a DEM of dimension D.
//
//   Grid<G>: one Axis per grid direction (origin, spacing, cell count, periodic or walled), the
//   particle coordinate each grid axis follows, and `depth`, the measure of the box across the
//   directions the grid does not resolve (the column's cross-section in 1D, the slab depth of a
//   pseudo-2D bed), so that a control volume is depth * prod(control lengths).
//   Fields live at cell centres or at faces, per axis (a staggered 2D grid has u at (face, cell)).
//
//   Kernels (weights w_i >= 0 of the nodes a particle touches, sum w_i = 1 to round-off):
//   - cell: the node whose control volume holds the particle centre (the containing cell for
//     cell-centred fields, the nearest face for face fields). Noisy when d_p ~ cell size.
//   - hat:  triangle of half-width m cells (m integer, 1 <= m <= max_half_width), w_i ~
//     max(0, 1 - |x_i - x| / (m h)); m = 1 is cloud-in-cell (linear interpolation). For integer m
//     the unnormalised weights are a partition of unity (sum = m) with zero first moment, so
//     interpolation with the same weights is exact for linear fields wherever the support stays
//     inside the axis (and, for face fields with m = 1, up to the walls).
//   At a wall the part of the kernel beyond the wall is folded back onto its mirror node (cells:
//   -1 -> 0, -2 -> 1; faces: -1 -> 1), so nothing is lost: the deposited total equals the particle
//   total exactly (up to round-off) in every case. Periodic axes wrap.
//   Deposition and interpolation use the same stencil (the "matching" interpolation): the
//   interphase transfer is then conservative and the particle sees the field its own kernel built.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "ktgf/solver/dem/particles.hpp"

namespace ktgf::solver::coupling {

enum class Location { cell, face };

/// One grid direction: nodes at lo + (i + 1/2) h (cells, i < cells) or lo + i h (faces, i <= cells;
/// i < cells when periodic, face `cells` being face 0).
struct Axis {
  double lo = 0.0;
  double h = 1.0;
  int cells = 1;
  bool periodic = false;
  [[nodiscard]] int nodes(Location l) const noexcept { return (l == Location::cell || periodic) ? cells : cells + 1; }
  [[nodiscard]] double node(Location l, int i) const noexcept { return lo + (i + (l == Location::cell ? 0.5 : 0.0)) * h; }
  [[nodiscard]] double hi() const noexcept { return lo + cells * h; }
  /// Control length of node i: h, except the two wall faces of a walled axis (h/2).
  [[nodiscard]] double control(Location l, int i) const noexcept {
    if (l == Location::face && !periodic && (i == 0 || i == cells)) return 0.5 * h;
    return h;
  }
  /// Map an unfolded node index to a stored one (wrap or mirror at the walls).
  [[nodiscard]] int fold(Location l, int i) const noexcept {
    if (periodic) {
      i %= cells;
      return i < 0 ? i + cells : i;
    }
    if (l == Location::cell) {
      while (i < 0 || i >= cells) i = (i < 0) ? -1 - i : 2 * cells - 1 - i;
    } else {
      while (i < 0 || i > cells) i = (i < 0) ? -i : 2 * cells - i;
    }
    return i;
  }
};

enum class KernelType { cell, hat };

struct Kernel {
  static constexpr int max_half_width = 4;
  static constexpr int max_points = 2 * max_half_width;  ///< nodes touched per axis
  KernelType type = KernelType::cell;
  int half_width = 1;  ///< hat: half-width in cells
  /// Parse "cell" / "hat" with the half-width; throws std::invalid_argument naming the value.
  static Kernel parse(const std::string& type, int half_width) {
    Kernel k;
    if (type == "cell") k.type = KernelType::cell;
    else if (type == "hat") k.type = KernelType::hat;
    else throw std::invalid_argument("kernel.type = '" + type + "': not one of cell, hat");
    if (k.type == KernelType::hat && (half_width < 1 || half_width > max_half_width))
      throw std::invalid_argument("kernel.half_width_cells = " + std::to_string(half_width) + ": must be in [1, " +
                                  std::to_string(max_half_width) + "]");
    k.half_width = half_width;
    return k;
  }
  [[nodiscard]] std::string name() const {
    return type == KernelType::cell ? std::string("cell") : "hat(" + std::to_string(half_width) + " cells)";
  }
  /// Support half-width [m] on an axis of spacing h (cell: h/2, the control volume).
  [[nodiscard]] double support(double h) const noexcept { return type == KernelType::cell ? 0.5 * h : half_width * h; }
};

/// Nodes and weights along one axis.
struct Stencil1 {
  std::array<int, Kernel::max_points> idx{};
  std::array<double, Kernel::max_points> w{};
  int n = 0;
};

/// Stencil of position x on axis a for fields at location l (weights sum to 1).
inline Stencil1 stencil1(const Kernel& k, const Axis& a, Location l, double x) noexcept {
  Stencil1 s;
  const double off = (l == Location::cell) ? 0.5 : 0.0;
  if (!a.periodic) x = std::fmin(std::fmax(x, a.lo), a.hi());
  const double u = (x - a.lo) / a.h - off;  // position in node units
  if (k.type == KernelType::cell) {
    int i = (l == Location::cell) ? int(std::floor(u + 0.5)) : int(std::lround(u));
    if (!a.periodic) i = (l == Location::cell) ? std::min(std::max(i, 0), a.cells - 1) : std::min(std::max(i, 0), a.cells);
    s.idx[0] = a.fold(l, i);
    s.w[0] = 1.0;
    s.n = 1;
    return s;
  }
  const int m = k.half_width;
  const int first = int(std::floor(u)) - m + 1;
  double sum = 0;
  for (int i = first; i < first + 2 * m; ++i) {
    const double t = 1.0 - std::fabs(double(i) - u) / m;
    if (t <= 0) continue;
    s.idx[std::size_t(s.n)] = a.fold(l, i);
    s.w[std::size_t(s.n)] = t;
    sum += t;
    ++s.n;
  }
  for (int q = 0; q < s.n; ++q) s.w[std::size_t(q)] /= sum;
  return s;
}

/// A G-dimensional gas grid under a D-dimensional DEM.
template <int G>
struct Grid {
  std::array<Axis, G> axis{};
  std::array<int, G> particle_axis{};  ///< particle coordinate followed by each grid axis
  double depth = 1.0;                  ///< measure across the unresolved directions [m^(3-G)] (3D DEM)
  using Loc = std::array<Location, G>;
  [[nodiscard]] int nodes(const Loc& l) const noexcept {
    int n = 1;
    for (int g = 0; g < G; ++g) n *= axis[std::size_t(g)].nodes(l[std::size_t(g)]);
    return n;
  }
  /// Control volume of flat node `flat` (axis 0 fastest) [m^3].
  [[nodiscard]] double volume(const Loc& l, int flat) const noexcept {
    double v = depth;
    for (int g = 0; g < G; ++g) {
      const int n = axis[std::size_t(g)].nodes(l[std::size_t(g)]);
      v *= axis[std::size_t(g)].control(l[std::size_t(g)], flat % n);
      flat /= n;
    }
    return v;
  }
};

/// Tensor-product stencil (flat indices, axis 0 fastest).
template <int G>
struct Stencil {
  static constexpr int max_points = [] {
    int n = 1;
    for (int g = 0; g < G; ++g) n *= Kernel::max_points;
    return n;
  }();
  std::array<int, max_points> idx{};
  std::array<double, max_points> w{};
  int n = 0;
  /// sum_i w_i field[i]
  [[nodiscard]] double interpolate(const std::vector<double>& field) const noexcept {
    double s = 0;
    for (int q = 0; q < n; ++q) s += w[std::size_t(q)] * field[std::size_t(idx[std::size_t(q)])];
    return s;
  }
  /// field[i] += w_i amount
  void deposit(double amount, std::vector<double>& field) const noexcept {
    for (int q = 0; q < n; ++q) field[std::size_t(idx[std::size_t(q)])] += w[std::size_t(q)] * amount;
  }
};

/// Tensor product of per-axis stencils a[g] (axis g of `grid` at location loc[g]) written into s
/// in place (no temporaries: s is overwritten, entries beyond s.n are left as they were). Order:
/// the points of axis 0 outermost, each later axis expanding every earlier point (flat index
/// p * n_g + q), weights w_0 * w_1 * ... multiplied in axis order.
template <int G>
void tensor_into(Stencil<G>& s, const std::array<const Stencil1*, G>& a, const Grid<G>& grid,
                 const typename Grid<G>::Loc& loc) noexcept {
  s.n = 1;
  s.w[0] = 1.0;
  s.idx[0] = 0;
  int stride = 1;
  for (int g = 0; g < G; ++g) {
    const Stencil1& s1 = *a[std::size_t(g)];
    const int m = s1.n;
    // expand from the back so that point p is read before its slots p * m + q are written
    for (int p = s.n - 1; p >= 0; --p) {
      const int ip = s.idx[std::size_t(p)];
      const double wp = s.w[std::size_t(p)];
      for (int q = m - 1; q >= 0; --q) {
        s.idx[std::size_t(p * m + q)] = ip + stride * s1.idx[std::size_t(q)];
        s.w[std::size_t(p * m + q)] = wp * s1.w[std::size_t(q)];
      }
    }
    s.n *= m;
    stride *= grid.axis[std::size_t(g)].nodes(loc[std::size_t(g)]);
  }
}

/// Stencil of position x written into s in place (see tensor_into).
template <int G>
void stencil_into(Stencil<G>& s, const Kernel& k, const Grid<G>& grid, const typename Grid<G>::Loc& loc,
                  const std::array<double, G>& x) noexcept {
  std::array<Stencil1, G> s1;
  std::array<const Stencil1*, G> a{};
  for (int g = 0; g < G; ++g) {
    s1[std::size_t(g)] = stencil1(k, grid.axis[std::size_t(g)], loc[std::size_t(g)], x[std::size_t(g)]);
    a[std::size_t(g)] = &s1[std::size_t(g)];
  }
  tensor_into<G>(s, a, grid, loc);
}

template <int G>
Stencil<G> stencil(const Kernel& k, const Grid<G>& grid, const typename Grid<G>::Loc& loc,
                   const std::array<double, G>& x) noexcept {
  Stencil<G> s;
  stencil_into<G>(s, k, grid, loc, x);
  return s;
}

/// Stencil of particle i (its coordinates along the grid axes).
template <int G, int D>
Stencil<G> stencil(const Kernel& k, const Grid<G>& grid, const typename Grid<G>::Loc& loc, const dem::Particles<D>& p,
                   std::size_t i) noexcept {
  std::array<double, G> x{};
  for (int g = 0; g < G; ++g) x[std::size_t(g)] = p.x[std::size_t(grid.particle_axis[std::size_t(g)])][i];
  return stencil<G>(k, grid, loc, x);
}

/// Deposit per-particle amounts a_i with their stencils and divide by the control volumes:
/// field = sum_i w_i a_i / V_node (a density). The node totals field * V sum to sum_i a_i exactly
/// up to round-off.
template <int G>
void deposit_density(const Grid<G>& grid, const typename Grid<G>::Loc& loc, const std::vector<Stencil<G>>& st,
                     const std::vector<double>& amount, std::vector<double>& field) {
  field.assign(std::size_t(grid.nodes(loc)), 0.0);
  for (std::size_t i = 0; i < st.size(); ++i) st[i].deposit(amount[i], field);
  for (std::size_t f = 0; f < field.size(); ++f) field[f] /= grid.volume(loc, int(f));
}

}  // namespace ktgf::solver::coupling
