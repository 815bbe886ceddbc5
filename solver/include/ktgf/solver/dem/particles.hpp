// DEM particle storage, structure of arrays: one contiguous array per component.
// 3D: spheres (I = 2/5 m R^2). 2D: discs of unit thickness (m = rho pi R^2, I = 1/2 m R^2).
#pragma once
#include <array>
#include <cstddef>
#include <numbers>
#include <vector>

#include "ktgf/solver/common/vec.hpp"

namespace ktgf::solver::dem {

template <int D>
struct Particles {
  static constexpr int S = spin_dim<D>;
  std::array<std::vector<double>, D> x, v, f;  ///< position [m], velocity [m/s], force [N]
  std::array<std::vector<double>, S> w, t;     ///< angular velocity [rad/s], torque [N m]
  std::vector<double> r, m, inv_m, inv_i;      ///< radius, mass, 1/m, 1/I
  std::vector<int> type;                       ///< user tag (e.g. colour of a binary bed)

  [[nodiscard]] std::size_t size() const noexcept { return r.size(); }

  /// Reorder every per-particle array: the particle in slot s is the one that was in slot
  /// order[s] (a permutation of 0..size()-1). A new per-particle array must be added here
  /// (the test Particles.PermuteMovesEveryArray counts the members).
  template <class Index>
  void permute(const std::vector<Index>& order) {
    std::vector<double> tmp(order.size());
    auto move = [&](std::vector<double>& a) {
      for (std::size_t s = 0; s < order.size(); ++s) tmp[s] = a[std::size_t(order[s])];
      a.swap(tmp);
    };
    for (int k = 0; k < D; ++k) {
      move(x[k]);
      move(v[k]);
      move(f[k]);
    }
    for (int k = 0; k < S; ++k) {
      move(w[k]);
      move(t[k]);
    }
    move(r);
    move(m);
    move(inv_m);
    move(inv_i);
    std::vector<int> ty(order.size());
    for (std::size_t s = 0; s < order.size(); ++s) ty[s] = type[std::size_t(order[s])];
    type.swap(ty);
  }

  /// Volume (3D) or area (2D) of a particle of radius `radius`.
  static constexpr double measure(double radius) noexcept {
    if constexpr (D == 3) return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
    else return std::numbers::pi * radius * radius;
  }
  static constexpr double inertia_factor = (D == 3) ? 0.4 : 0.5;

  /// Append a particle of radius `radius` and density `rho` at `pos` with velocity `vel`.
  std::size_t add(const Vec<D>& pos, const Vec<D>& vel, double radius, double rho, int tag = 0) {
    for (int k = 0; k < D; ++k) {
      x[k].push_back(pos[k]);
      v[k].push_back(vel[k]);
      f[k].push_back(0.0);
    }
    for (int k = 0; k < S; ++k) {
      w[k].push_back(0.0);
      t[k].push_back(0.0);
    }
    const double mass = rho * measure(radius);
    r.push_back(radius);
    m.push_back(mass);
    inv_m.push_back(1.0 / mass);
    inv_i.push_back(1.0 / (inertia_factor * mass * radius * radius));
    type.push_back(tag);
    return r.size() - 1;
  }
  [[nodiscard]] Vec<D> pos(std::size_t i) const noexcept {
    Vec<D> p;
    for (int k = 0; k < D; ++k) p[k] = x[k][i];
    return p;
  }
  [[nodiscard]] Vec<D> vel(std::size_t i) const noexcept {
    Vec<D> p;
    for (int k = 0; k < D; ++k) p[k] = v[k][i];
    return p;
  }
  [[nodiscard]] Spin<D> spin(std::size_t i) const noexcept {
    Spin<D> p;
    for (int k = 0; k < S; ++k) p[k] = w[k][i];
    return p;
  }
};

}  // namespace ktgf::solver::dem
