// x-periodic 2D two-fluid bed and its moving bottom/top walls (solver/tfm/grid2d.hpp periodic_x,
// moving_walls): the periodic 5-point operator commutes with a column shift and is symmetric; MG-PCG
// and MIC(0)-PCG solve periodic systems (odd and even nx, several levels) to the same answer; a
// bubbling box shifted by k columns gives the shifted solution; granular Couette flow between
// no-slip walls reaches the Lun et al. (1984) homogeneous simple-shear state (granular_temperature/
// lun_simple_shear*) with a uniform shear-stress profile (wall stresses = bulk); Johnson-Jackson walls
// are Galilean invariant (the slip is relative to the moving wall) and keep the profile symmetric.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ktgf/granular_temperature/lun_simple_shear.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"
#include "ktgf/solver/tfm/multigrid.hpp"

using namespace ktgf;
using namespace ktgf::solver::tfm;

namespace {

/// Random periodic-x operator: couplings in [0.5, 2] (x wraps), a Dirichlet top, zero-flux bottom.
Stencil5 periodic_operator(int nx, int ny, unsigned seed) {
  Stencil5 a;
  a.resize(nx, ny);
  a.periodic_x = true;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = std::size_t(i + nx * j), ce = std::size_t((i + 1) % nx + nx * j);
      const double t = u(rng);
      a.east[c] = t;
      a.diag[c] += t;
      a.diag[ce] += t;
      if (j + 1 < ny) {
        const double t2 = u(rng);
        a.north[c] = t2;
        a.diag[c] += t2;
        a.diag[c + std::size_t(nx)] += t2;
      } else {
        a.diag[c] += 2 * u(rng);
      }
    }
  return a;
}

std::vector<double> random_vector(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

/// Column shift by k (periodic): out(i, j) = in(i - k, j).
std::vector<double> shift_cells(const std::vector<double>& v, int nx, int ny, int k) {
  std::vector<double> o(v.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) o[std::size_t((i + k) % nx + nx * j)] = v[std::size_t(i + nx * j)];
  return o;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

TEST(TfmGrid2DPeriodic, StencilCommutesWithColumnShiftAndIsSymmetric) {
  const int nx = 7, ny = 5, k = 3;
  const Stencil5 a = periodic_operator(nx, ny, 11);
  Stencil5 b = a;  // the shifted operator: every coefficient moves with its cell
  b.diag = shift_cells(a.diag, nx, ny, k);
  b.east = shift_cells(a.east, nx, ny, k);
  b.north = shift_cells(a.north, nx, ny, k);
  const auto x = random_vector(std::size_t(nx * ny), 5), y = random_vector(std::size_t(nx * ny), 6);
  std::vector<double> ax(x.size()), bx(x.size()), ay(x.size());
  a.apply(x, ax);
  b.apply(shift_cells(x, nx, ny, k), bx);
  const auto ax_shifted = shift_cells(ax, nx, ny, k);
  for (std::size_t c = 0; c < x.size(); ++c) EXPECT_NEAR(bx[c], ax_shifted[c], 1e-14) << c;
  a.apply(y, ay);
  EXPECT_NEAR(dot(ax, y), dot(x, ay), 1e-13 * std::abs(dot(ax, y)));
  // the wrap coupling is really there: a field on column nx-1 only acts on column 0
  std::vector<double> e(x.size(), 0.0), ae(x.size());
  e[std::size_t(nx - 1)] = 1.0;
  a.apply(e, ae);
  EXPECT_DOUBLE_EQ(ae[0], -a.east[std::size_t(nx - 1)]);
}

TEST(TfmGrid2DPeriodic, MultigridAndMic0AgreeOnPeriodicSystems) {
  for (const auto& [nx, ny] : {std::pair{2, 10}, std::pair{7, 9}, std::pair{16, 16}, std::pair{33, 17}}) {
    const Stencil5 a = periodic_operator(nx, ny, unsigned(nx * 100 + ny));
    const auto b = random_vector(std::size_t(nx * ny), unsigned(nx));
    std::vector<double> x1(b.size(), 0.0), x2(b.size(), 0.0), r(b.size());
    Pcg5 pcg;
    pcg.solve(a, b, x1, 1e-12);
    MultigridOptions o;
    o.coarsest_cells = 4;  // force a hierarchy on these small grids
    MultigridPcg5 mg(o);
    const int it = mg.solve(a, b, x2, 1e-12);
    EXPECT_GE(mg.levels(), 3u) << nx << "x" << ny;
    EXPECT_LT(it, 40) << nx << "x" << ny;  // measured 9 .. 21
    a.apply(x2, r);
    double res = 0, bn = 0, diff = 0, xn = 0;
    for (std::size_t c = 0; c < b.size(); ++c) {
      res += (r[c] - b[c]) * (r[c] - b[c]);
      bn += b[c] * b[c];
      diff = std::max(diff, std::abs(x1[c] - x2[c]));
      xn = std::max(xn, std::abs(x1[c]));
    }
    EXPECT_LT(std::sqrt(res / bn), 1e-11) << nx << "x" << ny;
    EXPECT_LT(diff / xn, 1e-9) << nx << "x" << ny;
  }
}

TEST(TfmGrid2DPeriodic, MultigridPreconditionerIsSymmetricPositiveOnPeriodicOddGrid) {
  const int nx = 7, ny = 12;
  const Stencil5 a = periodic_operator(nx, ny, 3);
  MultigridOptions o;
  o.coarsest_cells = 4;
  MultigridPcg5 mg(o);
  mg.setup(a);
  ASSERT_GE(mg.levels(), 3u);
  const auto x = random_vector(std::size_t(nx * ny), 1), y = random_vector(std::size_t(nx * ny), 2);
  std::vector<double> mx, my;
  mg.precondition(x, mx);
  mg.precondition(y, my);
  EXPECT_NEAR(dot(y, mx), dot(x, my), 1e-12 * std::abs(dot(y, mx)));
  EXPECT_GT(dot(y, my), 0.0);
  EXPECT_GT(dot(x, mx), 0.0);
}

namespace {

Grid2DSetup periodic_box(PressureSolver ps) {
  Grid2DSetup s;
  s.nx = 8;
  s.ny = 16;
  s.width = 0.04;
  s.height = 0.08;
  s.u_inlet = 0.2;
  s.periodic_x = true;
  s.pressure_solver = ps;
  s.theta_mode = ThetaMode::transport;
  s.pressure_tol = 1e-12;
  s.theta_tol = 1e-12;
  return s;
}

std::vector<double> box_alpha(int nx, int ny) {
  std::vector<double> a(std::size_t(nx * ny), 0.0);
  for (int j = 0; j < ny / 2; ++j)
    for (int i = 0; i < nx; ++i) a[std::size_t(i + nx * j)] = 0.5 + 0.05 * std::sin(2 * M_PI * (i + 0.5) / nx + 0.3 * j);
  return a;
}

}  // namespace

TEST(TfmGrid2DPeriodic, ShiftedBubblingBoxGivesShiftedSolutionWithBothSolvers) {
  for (PressureSolver ps : {PressureSolver::multigrid, PressureSolver::mic0}) {
    const Grid2DSetup s = periodic_box(ps);
    const int k = 3;
    Grid2D g1(s), g2(s);
    const auto a0 = box_alpha(s.nx, s.ny);
    g1.initialise(a0, 1e-3);
    g2.initialise(shift_cells(a0, s.nx, s.ny, k), 1e-3);
    for (int n = 0; n < 30; ++n) {
      g1.step(2e-4);
      g2.step(2e-4);
    }
    const auto a1 = shift_cells(g1.alpha_s(), s.nx, s.ny, k), t1 = shift_cells(g1.theta(), s.nx, s.ny, k);
    const auto p1 = shift_cells(g1.pressure(), s.nx, s.ny, k);
    double da = 0, dt = 0, dp = 0, var = 0, pmax = 0, tmax = 0;
    for (std::size_t c = 0; c < a1.size(); ++c) {
      da = std::max(da, std::abs(a1[c] - g2.alpha_s()[c]));
      dt = std::max(dt, std::abs(t1[c] - g2.theta()[c]));
      dp = std::max(dp, std::abs(p1[c] - g2.pressure()[c]));
      var = std::max(var, std::abs(g1.alpha_s()[c] - a0[c]));
      pmax = std::max(pmax, std::abs(p1[c]));
      tmax = std::max(tmax, std::abs(t1[c]));
    }
    EXPECT_GT(var, 1e-4);  // the bed has moved: a real test
    EXPECT_LT(da, 1e-9);
    EXPECT_LT(dt, 1e-8 * tmax);
    EXPECT_LT(dp, 1e-8 * pmax);
    // periodic mass: the solids inventory is kept (no side walls, closed bottom and top for the solids)
    double m0 = 0, m1 = 0;
    for (std::size_t c = 0; c < a0.size(); ++c) m0 += a0[c], m1 += g1.alpha_s()[c];
    EXPECT_NEAR(m1, m0, 1e-11 * m0);
  }
}

TEST(TfmGrid2DPeriodic, MultigridAndMic0GiveTheSamePeriodicBed) {
  Grid2D g1(periodic_box(PressureSolver::multigrid)), g2(periodic_box(PressureSolver::mic0));
  const auto a0 = box_alpha(8, 16);
  g1.initialise(a0, 1e-3);
  g2.initialise(a0, 1e-3);
  for (int n = 0; n < 30; ++n) {
    g1.step(2e-4);
    g2.step(2e-4);
  }
  double d = 0;
  for (std::size_t c = 0; c < a0.size(); ++c) d = std::max(d, std::abs(g1.alpha_s()[c] - g2.alpha_s()[c]));
  EXPECT_LT(d, 1e-8);  // both solve to 1e-12; the difference is the solver tolerance, amplified over 30 steps
}

namespace {

struct Couette {
  Grid2DSetup s;
  double gamma = 100.0, alpha = 0.3, theta_lun = 0, tau_lun = 0;
};

Couette couette(bool jj, double shift = 0.0) {
  Couette c;
  Grid2DSetup& s = c.s;
  s.nx = 3;  // odd: the red-black colours meet across the wrap
  s.ny = 12;
  s.height = 0.024;
  s.width = s.height / s.ny * s.nx;
  s.d_p = 1e-3;
  s.e = 0.9;
  s.g = 0;
  s.periodic_x = s.moving_walls = true;
  s.drag = false;
  s.solids_no_slip = true;
  s.solids_johnson_jackson = jj;
  s.u_wall_bottom = shift - 0.5 * c.gamma * s.height;
  s.u_wall_top = shift + 0.5 * c.gamma * s.height;
  s.theta_mode = ThetaMode::transport;
  s.theta_tol = 1e-12;
  s.theta_max_iter = 50;
  s.pressure_tol = 1e-12;
  s.cfl = 1e6;
  s.dt_max = 0.04 / c.gamma;
  s.closures.base.radial = radial_distribution::CarnahanStarling{};
  s.closures.base.friction_pressure = None{};
  s.closures.friction_viscosity = None{};
  s.closures.shear_viscosity = shear_viscosity::Lun{};  // alpha_lun 1.6, as LunSimpleShear's a_lun default
  s.closures.conductivity = conductivity::Lun{};
  s.closures.exchange = None{};
  granular_temperature::Args<double> ga;
  ga.alpha_s = c.alpha, ga.rho_s = s.rho_s, ga.d_p = s.d_p, ga.e = s.e, ga.shear_rate = c.gamma;
  ga.g0 = radial_distribution::CarnahanStarling{}(radial_distribution::Args<double>{c.alpha, s.alpha_max});
  c.theta_lun = granular_temperature::LunSimpleShearTheta{}(ga);
  c.tau_lun = granular_temperature::LunSimpleShearShearStress{}(ga);
  return c;
}

Grid2D start(const Couette& c, double shift = 0.0) {
  Grid2D g(c.s);
  const int nx = c.s.nx, ny = c.s.ny;
  std::vector<double> u(std::size_t((nx + 1) * ny)), v(std::size_t(nx * (ny + 1)), 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i <= nx; ++i) u[std::size_t(i + (nx + 1) * j)] = shift + c.gamma * ((j + 0.5) * g.dy() - 0.5 * c.s.height);
  const auto nc = std::size_t(nx * ny);
  g.initialise(std::vector<double>(nc, c.alpha), std::vector<double>(nc, 0.5 * c.theta_lun), u, v, u, v);
  return g;
}

}  // namespace

TEST(TfmGrid2DPeriodic, CouetteNoSlipReachesLun1984HomogeneousShear) {
  const Couette c = couette(false);
  Grid2D g = start(c);
  g.run_until(300.0 / c.gamma);  // from theta = theta_Lun / 2
  for (double t : g.theta()) EXPECT_NEAR(t, c.theta_lun, 1e-8 * c.theta_lun);
  for (double a : g.alpha_s()) EXPECT_NEAR(a, c.alpha, 1e-10);
  const auto tau = g.shear_stress_profile(true);
  ASSERT_EQ(tau.size(), std::size_t(c.s.ny + 1));
  // the walls carry the bulk stress: x-momentum balance, and the value is Lun's tau = mu_s gamma
  for (double t : tau) EXPECT_NEAR(t, c.tau_lun, 1e-8 * c.tau_lun);
}

TEST(TfmGrid2DPeriodic, CouetteJohnsonJacksonIsGalileanInvariantSymmetricAndXUniform) {
  const double V = 0.7;  // both walls and the initial profile moved by V
  const Couette c0 = couette(true), c1 = couette(true, V);
  Grid2D g0 = start(c0), g1 = start(c1, V);
  g0.run_until(200.0 / c0.gamma);
  g1.run_until(200.0 / c0.gamma);
  const int nx = c0.s.nx, ny = c0.s.ny;
  const auto NXF = std::size_t(nx + 1);
  double th_max = 0;
  for (double t : g0.theta()) th_max = std::max(th_max, t);
  for (std::size_t k = 0; k < g0.theta().size(); ++k) {
    EXPECT_NEAR(g1.theta()[k], g0.theta()[k], 1e-9 * th_max);
    EXPECT_NEAR(g1.alpha_s()[k], g0.alpha_s()[k], 1e-11);
  }
  for (std::size_t f = 0; f < g0.u_s().size(); ++f) EXPECT_NEAR(g1.u_s()[f] - V, g0.u_s()[f], 1e-9);
  // partial slip: the wall-row solids lag the wall
  const double slip = g0.u_s()[0] - c0.s.u_wall_bottom;
  EXPECT_GT(slip, 1e-3 * c0.gamma * c0.s.height);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = g0.cell(i, j), m = g0.cell(i, ny - 1 - j);
      EXPECT_NEAR(g0.theta()[c], g0.theta()[m], 1e-9 * th_max);  // even
      EXPECT_NEAR(g0.theta()[c], g0.theta()[g0.cell(0, j)], 1e-10 * th_max);  // x-uniform (round-off of the PCG sums: 2e-12 measured)
      const std::size_t f = std::size_t(i) + NXF * std::size_t(j), fm = std::size_t(i) + NXF * std::size_t(ny - 1 - j);
      EXPECT_NEAR(g0.u_s()[f], -g0.u_s()[fm], 1e-9);  // odd
    }
  // the wall stresses of the two walls are equal (symmetry), and near the bulk (steadying)
  const auto tau = g0.shear_stress_profile(true);
  EXPECT_NEAR(tau.front(), tau.back(), 1e-9 * std::abs(tau.front()));
  EXPECT_NEAR(tau.front(), tau[std::size_t(ny / 2)], 0.05 * std::abs(tau.front()));
}
