// Neighbour search: linked cells build a Verlet pair list with a skin; the list is rebuilt
// when some particle has moved more than skin/2 since the last build. Tangential history
// (one vector per pair) is carried over from the old list to the new one.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ktgf/solver/dem/domain.hpp"
#include "ktgf/solver/dem/particles.hpp"

namespace ktgf::solver::dem {

template <int D>
class NeighbourList {
 public:
  explicit NeighbourList(double skin = 0.0) : skin_(skin) {}

  void set_skin(double s) noexcept { skin_ = s; }
  [[nodiscard]] double skin() const noexcept { return skin_; }

  /// Rebuild the pair list (pairs i < j with |d| < r_i + r_j + skin). Positions on periodic
  /// axes are wrapped into the box first. Keeps the history of pairs present in both lists.
  /// threads > 1 (OpenMP builds): the cell sweep is split over that many threads (fewer for
  /// small systems); the list, its order included, is the same for every thread count.
  void build(Particles<D>& p, const Domain<D>& dom, int threads = 1);
  /// True when a rebuild is due (max displacement since the last build > skin/2).
  [[nodiscard]] bool needs_rebuild(const Particles<D>& p) const noexcept;
  /// Same, and under Lees-Edwards shear: displacements are measured relative to the shear flow
  /// at the build positions, plus the shear-rate term; pair distances then change by less than
  /// 2 max|peculiar displacement| + shear_rate t (2 r_max + skin), rebuild when that exceeds the skin.
  [[nodiscard]] bool needs_rebuild(const Particles<D>& p, const Domain<D>& dom) const noexcept;
  /// The same test on particles [lo, hi) only (the engine runs it per block, fused with the
  /// drift; the OR over all blocks is needs_rebuild(p, dom)).
  [[nodiscard]] bool needs_rebuild(const Particles<D>& p, const Domain<D>& dom, std::size_t lo,
                                   std::size_t hi) const noexcept;
  /// Brute-force pair list (all pairs within r_i + r_j + skin), sorted, for tests.
  [[nodiscard]] static std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force(const Particles<D>& p,
                                                                                       const Domain<D>& dom,
                                                                                       double skin);

  std::vector<std::uint32_t> first, second;     ///< pair (first[k], second[k])
  /// Per pair: the tangential spring (components 0..D-1), the rolling spring (D..D+S-1), and
  /// the dashpot forces of the last step for the energy books (normal D+S, tangential
  /// D+S+1..2D+S, rolling 2D+S+1..2D+2S; see Engine::Dash).
  static constexpr int history_size = 2 * (D + spin_dim<D>) + 1;
  std::array<std::vector<double>, history_size> history;
  /// Bit k set: history component k is used and carried over a rebuild (the engine clears the
  /// bits of the terms its contact model has not: their arrays then stay empty). Default: all.
  std::uint32_t history_used = (1u << history_size) - 1u;
  [[nodiscard]] bool uses_history(int k) const noexcept { return (history_used >> k) & 1u; }
  /// Renumber the particles: particle i is now new_of_old[i] (Engine's spatial sort, right after
  /// a build). Each pair keeps first < second: a pair whose order flips has its oriented history
  /// negated (springs and dashpot forces of i relative to j; the normal dashpot force, a scalar
  /// of the pair, stays); the build positions follow the particles.
  void renumber(const std::vector<std::uint32_t>& new_of_old);
  /// The particles in cell order at the last build (old index of each new slot: a stable sort
  /// by cell, z-major, then y, then x). Valid until the next build.
  [[nodiscard]] const std::vector<std::size_t>& cell_order() const noexcept { return items_; }
  double reach = 0.0;  ///< extra reach beyond contact [m] (cohesion cut-off): pairs within r_i + r_j + reach + skin
  std::vector<std::uint8_t> touching;           ///< 1 while the pair is in contact (collision counting)
  std::size_t builds = 0;

 private:
  /// Any particle in [lo, hi) moved more than skin/2 since the last build (no shear).
  [[nodiscard]] bool displaced_beyond_half_skin(const Particles<D>& p, std::size_t lo, std::size_t hi) const noexcept;
  double skin_;
  double le_shift0_ = 0.0;  ///< dom.le_shift_total at the last build
  double cutoff_ = 0.0;     ///< 2 r_max + skin at the last build
  std::array<std::vector<double>, D> x0_;  ///< positions at the last build
  // scratch kept between builds (the previous list, the cell sort)
  std::vector<std::uint32_t> second_prev_;
  std::array<std::vector<double>, history_size> hist_prev_;
  std::vector<std::uint8_t> touch_prev_;
  std::vector<std::size_t> cell_of_, start_, items_;
};

}  // namespace ktgf::solver::dem
