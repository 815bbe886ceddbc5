// Deposition and interpolation kernels of the CFD-DEM coupling: totals conserved exactly
// (round-off) for cell and hat kernels, walled and periodic axes, cell and face fields;
// interpolation exact for linear fields where the theory says so (hat with integer half-width:
// partition of unity with zero first moment; CIC on faces up to the walls).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "ktgf/solver/coupling/kernel.hpp"

using namespace ktgf::solver;
using namespace ktgf::solver::coupling;

namespace {

std::vector<Kernel> kernels() {
  return {Kernel::parse("cell", 1), Kernel::parse("hat", 1), Kernel::parse("hat", 2), Kernel::parse("hat", 3)};
}

Grid<1> column(bool periodic) {
  Grid<1> g;
  g.axis[0] = Axis{0.1, 0.02, 12, periodic};
  g.depth = 3e-4;
  return g;
}

}  // namespace

TEST(Kernel, WeightsSumToOneEverywhere) {
  std::mt19937_64 rng(3);
  for (const bool per : {false, true}) {
    const Grid<1> g = column(per);
    std::uniform_real_distribution<double> u(g.axis[0].lo, g.axis[0].hi());
    for (const auto& k : kernels())
      for (const Location l : {Location::cell, Location::face})
        for (int t = 0; t < 500; ++t) {
          const Stencil1 s = stencil1(k, g.axis[0], l, u(rng));
          double sum = 0;
          for (int q = 0; q < s.n; ++q) {
            EXPECT_GE(s.w[std::size_t(q)], 0.0);
            EXPECT_GE(s.idx[std::size_t(q)], 0);
            EXPECT_LT(s.idx[std::size_t(q)], g.axis[0].nodes(l));
            sum += s.w[std::size_t(q)];
          }
          EXPECT_NEAR(sum, 1.0, 4e-16) << k.name();
        }
  }
}

// Deposit random particle volumes and forces: the node totals (density x control volume) equal
// the particle totals to round-off, walls included (folded kernels).
TEST(Kernel, DepositionConservesVolumeAndForceExactly) {
  std::mt19937_64 rng(11);
  for (const bool per : {false, true}) {
    const Grid<1> g = column(per);
    std::uniform_real_distribution<double> u(g.axis[0].lo, g.axis[0].hi()), uf(-1e-3, 2e-3), ur(1e-4, 4e-4);
    const std::size_t n = 400;
    std::vector<std::array<double, 1>> x(n);
    std::vector<double> vol(n), force(n);
    double vt = 0, ft = 0;
    for (std::size_t i = 0; i < n; ++i) {
      x[i][0] = (i < 20) ? g.axis[0].lo + 1e-5 * double(i) : u(rng);  // some hugging the bottom wall
      const double r = ur(rng);
      vol[i] = 4.0 / 3.0 * M_PI * r * r * r;
      force[i] = uf(rng);
      vt += vol[i];
      ft += force[i];
    }
    for (const auto& k : kernels())
      for (const Location l : {Location::cell, Location::face}) {
        const Grid<1>::Loc loc{l};
        std::vector<Stencil<1>> st(n);
        for (std::size_t i = 0; i < n; ++i) st[i] = stencil<1>(k, g, loc, x[i]);
        std::vector<double> ev, ef;
        deposit_density<1>(g, loc, st, vol, ev);
        deposit_density<1>(g, loc, st, force, ef);
        double sv = 0, sf = 0;
        for (std::size_t f = 0; f < ev.size(); ++f) {
          sv += ev[f] * g.volume(loc, int(f));
          sf += ef[f] * g.volume(loc, int(f));
        }
        EXPECT_NEAR(sv / vt - 1, 0.0, 1e-14) << k.name() << " periodic " << per;
        EXPECT_NEAR(sf / ft - 1, 0.0, 1e-13) << k.name() << " periodic " << per;
      }
  }
}

// Hand case: CIC on cells, particle at 30 % of the way from centre 3 to centre 4 -> weights 0.7, 0.3.
TEST(Kernel, CloudInCellHandWeights) {
  const Grid<1> g = column(false);
  const double x = g.axis[0].node(Location::cell, 3) + 0.3 * 0.02;
  const Stencil1 s = stencil1(Kernel::parse("hat", 1), g.axis[0], Location::cell, x);
  ASSERT_EQ(s.n, 2);
  EXPECT_EQ(s.idx[0], 3);
  EXPECT_EQ(s.idx[1], 4);
  EXPECT_NEAR(s.w[0], 0.7, 1e-14);
  EXPECT_NEAR(s.w[1], 0.3, 1e-14);
  // cell kernel: the containing cell
  const Stencil1 c = stencil1(Kernel::parse("cell", 1), g.axis[0], Location::cell, x);
  EXPECT_EQ(c.n, 1);
  EXPECT_EQ(c.idx[0], 3);
  // wall fold: a cell-centred hat(2) near the bottom wall keeps all its weight inside
  const Stencil1 w = stencil1(Kernel::parse("hat", 2), g.axis[0], Location::cell, g.axis[0].lo + 0.001);
  for (int q = 0; q < w.n; ++q) EXPECT_LE(w.idx[std::size_t(q)], 2);
}

TEST(Kernel, InterpolationExactForLinearFields) {
  std::mt19937_64 rng(5);
  const double a = 3.7, b = -12.5;
  for (const bool per : {false, true})
    for (const auto& k : kernels()) {
      if (k.type == KernelType::cell) continue;  // the cell kernel is exact for constants only
      const Grid<1> g = column(per);
      const Axis& ax = g.axis[0];
      for (const Location l : {Location::cell, Location::face}) {
        std::vector<double> field(std::size_t(ax.nodes(l)));
        for (int i = 0; i < ax.nodes(l); ++i) field[std::size_t(i)] = a + b * ax.node(l, i);
        // away from walls and the periodic seam by the support: exact
        const double m = k.support(ax.h) + ax.h;
        std::uniform_real_distribution<double> u(ax.lo + m, ax.hi() - m);
        for (int t = 0; t < 300; ++t) {
          const double x = u(rng);
          const Stencil<1> s = stencil<1>(k, g, Grid<1>::Loc{l}, std::array<double, 1>{x});
          EXPECT_NEAR(s.interpolate(field), a + b * x, 1e-13) << k.name();
        }
        // CIC on faces of a walled axis: exact up to the walls
        if (!per && l == Location::face && k.half_width == 1) {
          std::uniform_real_distribution<double> uw(ax.lo, ax.hi());
          for (int t = 0; t < 300; ++t) {
            const double x = uw(rng);
            const Stencil<1> s = stencil<1>(k, g, Grid<1>::Loc{l}, std::array<double, 1>{x});
            EXPECT_NEAR(s.interpolate(field), a + b * x, 1e-13);
          }
        }
      }
    }
}

// Constants are reproduced by every kernel everywhere (weights sum to 1).
TEST(Kernel, InterpolationExactForConstants) {
  const Grid<1> g = column(false);
  std::vector<double> field(std::size_t(g.axis[0].nodes(Location::cell)), 2.5);
  for (const auto& k : kernels())
    for (double x = g.axis[0].lo; x <= g.axis[0].hi(); x += 0.0013) {
      const Stencil<1> s = stencil<1>(k, g, Grid<1>::Loc{Location::cell}, std::array<double, 1>{x});
      EXPECT_NEAR(s.interpolate(field), 2.5, 1e-14);
    }
}

// 2D tensor-product grid (for the 2D gas): weights sum to 1 and bilinear fields are exact for CIC.
TEST(Kernel, TensorProductGrid2D) {
  Grid<2> g;
  g.axis[0] = Axis{0.0, 0.01, 8, true};
  g.axis[1] = Axis{0.0, 0.02, 10, false};
  g.depth = 0.005;
  const Grid<2>::Loc loc{Location::cell, Location::face};
  std::vector<double> field(std::size_t(g.nodes(loc)));
  for (int j = 0; j < g.axis[1].nodes(Location::face); ++j)
    for (int i = 0; i < g.axis[0].nodes(Location::cell); ++i)
      field[std::size_t(i + 8 * j)] = 1 + 2 * g.axis[0].node(Location::cell, i) - 3 * g.axis[1].node(Location::face, j);
  const Stencil<2> s = stencil<2>(Kernel::parse("hat", 1), g, loc, std::array<double, 2>{0.037, 0.111});
  double sum = 0;
  for (int q = 0; q < s.n; ++q) sum += s.w[std::size_t(q)];
  EXPECT_EQ(s.n, 4);
  EXPECT_NEAR(sum, 1.0, 1e-15);
  EXPECT_NEAR(s.interpolate(field), 1 + 2 * 0.037 - 3 * 0.111, 1e-13);
  double vt = 0;
  for (int f = 0; f < g.nodes(loc); ++f) vt += g.volume(loc, f);
  EXPECT_NEAR(vt, 0.08 * 0.2 * 0.005, 1e-16);
}

// The in-place builder (tensor_into / stencil_into, used by the couplings' per-step stencils) into
// a stencil left dirty by a previous, wider one: the points and weights are exactly the tensor
// product of the per-axis stencils w_x(p) * w_y(q), flat index p * n_y + q, node i_x + nx_nodes i_y
// (written out here from stencil1), so nothing of the old content survives.
TEST(Kernel, InPlaceTensorProductOverwritesADirtyStencil) {
  Grid<2> g;
  g.axis[0] = Axis{0.0, 0.01, 8, false};
  g.axis[1] = Axis{0.0, 0.02, 10, false};
  const Grid<2>::Loc loc{Location::face, Location::cell};
  Stencil<2> s;
  stencil_into<2>(s, Kernel::parse("hat", 3), g, loc, {0.041, 0.093});
  ASSERT_EQ(s.n, 36);
  for (const auto& [x, y] : {std::pair{0.037, 0.111}, std::pair{0.0001, 0.1999}, std::pair{0.08, 0.0}}) {
    const Kernel k = Kernel::parse("hat", 1);
    stencil_into<2>(s, k, g, loc, {x, y});
    const Stencil1 sx = stencil1(k, g.axis[0], Location::face, x), sy = stencil1(k, g.axis[1], Location::cell, y);
    ASSERT_EQ(s.n, sx.n * sy.n);
    double sum = 0;
    for (int p = 0; p < sx.n; ++p)
      for (int q = 0; q < sy.n; ++q) {
        const auto f = std::size_t(p * sy.n + q);
        EXPECT_EQ(s.idx[f], sx.idx[std::size_t(p)] + 9 * sy.idx[std::size_t(q)]) << x << " " << y;
        EXPECT_EQ(s.w[f], sx.w[std::size_t(p)] * sy.w[std::size_t(q)]) << x << " " << y;  // bit-identical
        sum += s.w[f];
      }
    EXPECT_NEAR(sum, 1.0, 1e-15);
    const Stencil<2> fresh = stencil<2>(k, g, loc, std::array<double, 2>{x, y});
    ASSERT_EQ(fresh.n, s.n);
    for (int q = 0; q < s.n; ++q) {
      EXPECT_EQ(fresh.idx[std::size_t(q)], s.idx[std::size_t(q)]);
      EXPECT_EQ(fresh.w[std::size_t(q)], s.w[std::size_t(q)]);
    }
  }
}

TEST(Kernel, BadKernelNamesTheKey) {
  EXPECT_THROW(Kernel::parse("gauss", 1), std::invalid_argument);
  try {
    Kernel::parse("hat", 9);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kernel.half_width_cells"), std::string::npos);
  }
}
