// The 2D two-fluid bed (solver/tfm/grid2d.hpp): the MIC(0)-PCG pressure solver against a known
// solution, a gas column at rest stays at rest with the hydrostatic pressure, solids mass is
// conserved to round-off in a bubbling box, and a 2D packed bed uniform in x gives the 1D
// column's pressure drop.
#include <gtest/gtest.h>

#include <cmath>

#include "ktgf/solver/tfm/column.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"
#include "support/grid2d_box.hpp"

using namespace ktgf;
using namespace ktgf::solver::tfm;

TEST(TfmGrid2D, PcgSolvesVariableCoefficientPoissonToKnownSolution) {
  // A = sum over faces of T_f (x_c - x_nb) with coefficients spanning 6 decades (the bed/freeboard
  // contrast of the pressure equation) plus a Dirichlet row on the top; b = A x_true.
  const int nx = 23, ny = 71;
  Stencil5 a;
  a.resize(nx, ny);
  auto coef = [](int i, int j) { return std::pow(10.0, 3.0 * std::sin(0.37 * i + 0.11 * j * j)); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = std::size_t(i + nx * j);
      if (i + 1 < nx) {
        const double t = coef(i, j);
        a.east[c] = t;
        a.diag[c] += t;
        a.diag[c + 1] += t;
      }
      if (j + 1 < ny) {
        const double t = coef(j, i);
        a.north[c] = t;
        a.diag[c] += t;
        a.diag[c + std::size_t(nx)] += t;
      } else {
        a.diag[c] += 2 * coef(i, i);  // p = 0 on the top face
      }
    }
  std::vector<double> x_true(std::size_t(nx * ny)), b(x_true.size()), x(x_true.size(), 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) x_true[std::size_t(i + nx * j)] = 1e4 * (1 - double(j) / ny) + std::cos(0.5 * i);
  a.apply(x_true, b);
  Pcg5 pcg;
  const int it = pcg.solve(a, b, x, 1e-12);
  double err = 0;
  for (std::size_t c = 0; c < x.size(); ++c) err = std::max(err, std::abs(x[c] - x_true[c]));
  EXPECT_LT(err, 1e-5) << "iterations " << it;  // 1e-9 of the 1e4 solution scale
  EXPECT_LT(it, nx * ny / 2);  // well inside CG's finite-termination bound (n iterations)
  // warm start from the solution: no iteration
  EXPECT_EQ(pcg.solve(a, b, x, 1e-8), 0);
}

namespace {

Grid2DSetup small_setup(int nx, int ny, double width, double height) {
  Grid2DSetup s;
  s.nx = nx;
  s.ny = ny;
  s.width = width;
  s.height = height;
  return s;
}

}  // namespace

TEST(TfmGrid2D, GasColumnAtRestStaysAtRestWithHydrostaticPressure) {
  Grid2DSetup s = small_setup(8, 40, 0.1, 0.5);
  s.u_inlet = 0.0;
  s.alpha_floor = 1e-14;  // the floor's solids weight (floor x rho_s/rho_g of the gas) below the tolerance
  Grid2D g(s);
  g.initialise(std::vector<double>(std::size_t(8 * 40), 0.0), 0.0);
  g.run_until(0.2);
  const auto d = g.diagnostics();
  // the projection residual is 1e-10 of the inlet-flux scale; at rest the velocities are its echo
  EXPECT_LT(d.max_speed, 1e-9);  // gas, and solids wherever alpha_s > 1e-6 (none here)
  for (int j = 0; j < s.ny; ++j) {
    const double p_exact = s.rho_g * s.g * (s.height - (j + 0.5) * g.dy());
    for (int i = 0; i < s.nx; ++i) EXPECT_NEAR(g.pressure()[g.cell(i, j)], p_exact, 1e-9 * s.rho_g * s.g * s.height);
  }
}

TEST(TfmGrid2D, SolidsMassConservedToRoundOffInBubblingBox) {
  // a small bubbling bed (inlet 0.3 m/s, 4x U_mf): solids cannot leave, fluxes telescope
  Grid2DSetup s = small_setup(10, 40, 0.05, 0.2);
  s.u_inlet = 0.3;
  Grid2D g(s);
  const std::vector<double> a = test::bubbling_fill(g);
  g.initialise(a, 1e-4);
  const double m0 = g.diagnostics().solids_mass;
  double worst = 0, maxdiv = 0;
  for (int k = 1; k <= 30; ++k) {
    g.run_until(0.01 * k);
    const auto d = g.diagnostics();
    worst = std::max(worst, std::abs(d.solids_mass / m0 - 1));
    maxdiv = std::max(maxdiv, d.max_divergence);
    EXPECT_LE(d.max_alpha, s.alpha_max);
    EXPECT_GE(d.min_alpha, -1e-7);  // undershoot of the solids-pressure correction at the bed surface
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_LT(maxdiv, 1e-8);  // alpha_g + alpha_s = 1 kept to the projection tolerance
  EXPECT_GT(g.diagnostics().max_speed, 0.05);  // the bed is moving (not a trivially quiet test)
}

TEST(TfmGrid2D, UniformInXPackedBedMatchesTheOneDimensionalColumn) {
  // Packed bed below U_mf, no wall shear (free slip for both phases): the 2D solution is uniform
  // in x and the pressure drop between two rows equals the 1D column's (same closures, grid, dt).
  const int ny = 60;
  const double H = 0.3, U = 0.01, alpha0 = 0.55;
  ColumnSetup c1;
  c1.cells = ny;
  c1.height = H;
  c1.rho_g = 1.2;
  c1.mu_g = 1.8e-5;
  c1.d_p = 5e-4;
  c1.alpha_max = 0.63;
  c1.u_inlet = U;
  c1.dt_max = 2e-4;
  c1.closures.kinetic_pressure = None{};
  Column col(c1);
  col.initialise(std::vector<double>(std::size_t(ny), alpha0), 0.0);
  col.run_until(1.0);

  Grid2DSetup s = small_setup(4, ny, 0.02, H);
  s.rho_g = c1.rho_g;
  s.mu_g = c1.mu_g;
  s.d_p = c1.d_p;
  s.alpha_max = c1.alpha_max;
  s.u_inlet = U;
  s.dt_max = 2e-4;
  s.gas_no_slip = false;
  s.closures.base.kinetic_pressure = None{};
  s.closures.base.friction_pressure = frictional::JohnsonJacksonPressure{};
  s.closures.shear_viscosity = None{};
  s.closures.friction_viscosity = None{};
  Grid2D g(s);
  g.initialise(std::vector<double>(std::size_t(4 * ny), alpha0), 0.0);
  g.run_until(1.0);
  const int lo = 2, hi = 40;
  const double dp1 = col.pressure()[lo] - col.pressure()[hi], dp2 = g.row_pressure(lo) - g.row_pressure(hi);
  // both are still creeping at t = 1 s (u_s ~ 1e-4 m/s) along slightly different compaction paths
  // (the 1D column's exact face system vs the 2D projection; alpha fluxes upwind of the predicted vs
  // the previous velocity): 0.4 % in dp, 5e-4 in alpha measured; Ergun's sensitivity is ~5 dalpha/alpha
  EXPECT_NEAR(dp2, dp1, 1e-2 * dp1);
  for (int j = 0; j < 50; ++j) EXPECT_NEAR(g.row_alpha(j), col.alpha_s()[std::size_t(j)], 1e-3) << "row " << j;
  // uniform in x inside the bed (the dilute top rows, where settling solids land on the compacting
  // bed, are unstable to the round-off asymmetry of the x-ordered MIC sweep)
  for (int j = 0; j < 50; ++j)
    for (int i = 1; i < 4; ++i) EXPECT_NEAR(g.alpha_s()[g.cell(i, j)], g.alpha_s()[g.cell(0, j)], 1e-6) << "row " << j;
}
