// Granular temperature transport and BDF2 on the 2D two-fluid grid (solver/tfm/grid2d.hpp):
//  * homogeneous cooling at rest against Haff's law written with the catalogue's dissipation
//    (exact solution of (3/2) rho_s alpha dtheta/dt = -c theta^(3/2)), with the observed order in
//    time of backward Euler (1) and BDF2 (2);
//  * a steady manufactured theta field with conduction and dissipation (adiabatic walls): observed
//    spatial order 2 on three grids;
//  * pure advection of a uniform theta in a bubbling box stays uniform (the theta advection uses the
//    continuity's own fluxes and time derivative), for BE and BDF2; theta >= 0 with all terms on.
#include <gtest/gtest.h>

#include <cmath>

#include "ktgf/solver/tfm/grid2d.hpp"
#include "support/grid2d_box.hpp"

using namespace ktgf;
using namespace ktgf::solver::tfm;

namespace {

Grid2DSetup box(int nx, int ny, double w, double h) { return test::theta_box(nx, ny, w, h); }

// gamma_s = c theta^(3/2) with c from the catalogue model at theta = 1 (dissipation/lun is exactly ~theta^1.5)
double dissipation_c(const Grid2DSetup& s, double alpha) {
  kinetic::State<double> st;
  st.alpha_s = alpha;
  st.rho_s = s.rho_s;
  st.d_p = s.d_p;
  st.theta = 1.0;
  st.e = s.e;
  st.alpha_max = s.alpha_max;
  st.g0 = std::visit([&](const auto& m) { return m(radial_distribution::Args<double>{alpha, s.alpha_max}); },
                     s.closures.base.radial);
  return std::visit(
      [&](const auto& m) -> double {
        if constexpr (std::is_same_v<std::decay_t<decltype(m)>, None>) return 0.0;
        else return m(st);
      },
      s.closures.base.dissipation);
}

double haff_error(TimeScheme scheme, int steps, double* theta_out = nullptr, double cooling_times = 2) {
  Grid2DSetup s = box(4, 4, 0.02, 0.02);
  s.g = 0.0;
  s.u_inlet = 0.0;
  s.scheme = scheme;
  s.closures.exchange = None{};
  s.theta_tol = 1e-14;
  s.theta_max_iter = 50;
  const double alpha = 0.3, th0 = 1e-2;
  const double c = dissipation_c(s, alpha);
  // theta(t) = th0 / (1 + c sqrt(th0) t / (3 rho_s alpha))^2; t_end = 2 cooling times
  const double tau = 3 * s.rho_s * alpha / (c * std::sqrt(th0));
  const double t_end = cooling_times * tau;
  s.dt_max = t_end / steps;
  Grid2D g(s);
  g.initialise(std::vector<double>(16, alpha), th0);
  for (int k = 0; k < steps; ++k) g.step(s.dt_max);
  const double exact = th0 / ((1 + t_end / tau) * (1 + t_end / tau));
  if (theta_out) *theta_out = g.theta()[5];
  for (double t : g.theta()) EXPECT_NEAR(t, g.theta()[0], 1e-13 * th0);  // uniform stays uniform (PCG round-off)
  EXPECT_LT(g.diagnostics().max_speed, 1e-12);                   // and at rest
  return std::abs(g.theta()[5] - exact) / exact;
}

}  // namespace

TEST(TfmGrid2DTheta, HomogeneousCoolingFollowsHaffsLawFirstOrderBackwardEuler) {
  const double e1 = haff_error(TimeScheme::backward_euler, 20), e2 = haff_error(TimeScheme::backward_euler, 40),
               e3 = haff_error(TimeScheme::backward_euler, 80);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  EXPECT_NEAR(p2, 1.0, 0.05) << e1 << " " << e2 << " " << e3;  // asymptotic order 1
  EXPECT_NEAR(p1, 1.0, 0.1);
  EXPECT_LT(e3, 4e-2);  // 80 steps over two cooling times (theta falls 9-fold): 2.7 % measured, ~ 1/steps
}

TEST(TfmGrid2DTheta, HomogeneousCoolingFollowsHaffsLawSecondOrderBdf2) {
  const double e1 = haff_error(TimeScheme::bdf2, 20), e2 = haff_error(TimeScheme::bdf2, 40),
               e3 = haff_error(TimeScheme::bdf2, 80);
  const double p2 = std::log2(e2 / e3);
  // the first step is backward Euler (a local O(dt^2) error, global order 2 kept)
  EXPECT_NEAR(p2, 2.0, 0.15) << e1 << " " << e2 << " " << e3;
  EXPECT_GT(std::log2(e1 / e2), 1.7);
  EXPECT_LT(e3, 1e-3);
}

TEST(TfmGrid2DTheta, Bdf2StiffCoolingStaysPositive) {
  // 20 steps over 200 cooling times: c sqrt(theta) dt / (3 rho_s alpha) = 10 per step. After the
  // first (backward-Euler) step q^1 < q^0 / 4, so BDF2's old-level part 2 q^1 - q^0 / 2 is negative;
  // without the positivity fallback theta was clipped to 0 there and stayed 0 (error 1).
  // Haff at 200 cooling times: theta0 / 201^2 = 2.5e-7.
  double th = 0;
  const double e_bdf2 = haff_error(TimeScheme::bdf2, 20, &th, 200);
  const double e_be = haff_error(TimeScheme::backward_euler, 20, nullptr, 200);
  EXPECT_GT(th, 0.0);
  EXPECT_LT(e_bdf2, 0.5) << e_bdf2 << " (backward Euler " << e_be << ")";
  EXPECT_LE(e_bdf2, e_be * 1.0001);  // no worse than backward Euler with the same steps
}

namespace {

// Steady manufactured theta at rest: theta_e = T0 (1 + A cos(pi x/W) cos(pi y/H)), zero normal
// gradient on all walls; source S = gamma(theta_e) - div(kappa(theta_e) grad theta_e) with
// kappa = k1 sqrt(theta) (conductivity/gidaspow at fixed alpha: both parts ~ sqrt(theta)).
double mms_theta_error(int n) {
  const double W = 0.04, H = 0.06, T0 = 1e-2, A = 0.5, alpha = 0.35;
  Grid2DSetup s = box(n, n, W, H);
  s.g = 0.0;
  s.closures.exchange = None{};
  s.dt_max = 10.0;  // steady state: the implicit steps converge it, the discrete steady state is dt-free
  s.theta_tol = 1e-13;
  s.theta_max_iter = 100;
  const double c = dissipation_c(s, alpha);
  kinetic::State<double> st;
  st.alpha_s = alpha, st.rho_s = s.rho_s, st.d_p = s.d_p, st.theta = 1.0, st.e = s.e, st.alpha_max = s.alpha_max;
  st.g0 = radial_distribution::Lun{}(radial_distribution::Args<double>{alpha, s.alpha_max});
  const double k1 = conductivity::Gidaspow{}(st);
  const double kx = M_PI / W, ky = M_PI / H;
  auto exact = [&](double x, double y) { return T0 * (1 + A * std::cos(kx * x) * std::cos(ky * y)); };
  Grid2D probe(s);
  std::vector<double> src(std::size_t(n * n)), ex(src.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * probe.dx(), y = (j + 0.5) * probe.dy();
      const double t = exact(x, y);
      const double tx = -T0 * A * kx * std::sin(kx * x) * std::cos(ky * y);
      const double ty = -T0 * A * ky * std::cos(kx * x) * std::sin(ky * y);
      const double lap = -(kx * kx + ky * ky) * (t - T0);
      const double div = k1 * (std::sqrt(t) * lap + 0.5 / std::sqrt(t) * (tx * tx + ty * ty));
      src[probe.cell(i, j)] = c * std::pow(t, 1.5) - div;
      ex[probe.cell(i, j)] = t;
    }
  // the solids at rest need the kinetic pressure gradient balanced: solids momentum source = grad p_s(theta_e)
  const double pi1 = solids_pressure::Lun{}(st);
  std::vector<double> fx(std::size_t((n + 1) * n), 0.0), fy(std::size_t(n * (n + 1)), 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = i * probe.dx(), y = (j + 0.5) * probe.dy();
      fx[std::size_t(i + (n + 1) * j)] = pi1 * (-T0 * A * kx * std::sin(kx * x) * std::cos(ky * y));
    }
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * probe.dx(), y = j * probe.dy();
      fy[std::size_t(i + n * j)] = pi1 * (-T0 * A * ky * std::cos(kx * x) * std::sin(ky * y));
    }
  s.sources = [src, fx, fy](const Grid2D&, double, double, Grid2DSources& o) {
    if (o.granular_energy.empty()) o.granular_energy = src, o.solids_x = fx, o.solids_y = fy;
  };
  Grid2D g(s);
  g.initialise(std::vector<double>(std::size_t(n * n), alpha), T0);
  double last = 0;
  for (int k = 0; k < 400; ++k) {
    g.step(s.dt_max);
    double ch = 0;
    for (std::size_t c2 = 0; c2 < ex.size(); ++c2) ch += g.theta()[c2];
    if (k > 5 && std::abs(ch - last) < 1e-14 * std::abs(ch)) break;
    last = ch;
  }
  EXPECT_LT(g.diagnostics().max_speed, 1e-3 * std::sqrt(T0)) << n;  // at rest up to the O(h^2) force residual
  double e2 = 0;
  for (std::size_t k = 0; k < ex.size(); ++k) e2 += (g.theta()[k] - ex[k]) * (g.theta()[k] - ex[k]);
  return std::sqrt(e2 / double(ex.size())) / T0;
}

}  // namespace

TEST(TfmGrid2DTheta, ManufacturedSteadyThetaWithConductionSecondOrderInSpace) {
  const double e8 = mms_theta_error(8), e16 = mms_theta_error(16), e32 = mms_theta_error(32);
  const double p1 = std::log2(e8 / e16), p2 = std::log2(e16 / e32);
  EXPECT_NEAR(p1, 2.0, 0.2) << e8 << " " << e16 << " " << e32;
  EXPECT_NEAR(p2, 2.0, 0.1);
}

namespace {

void uniform_theta_stays_uniform(TimeScheme scheme) {
  Grid2DSetup s = box(10, 40, 0.05, 0.2);
  s.u_inlet = 0.3;
  s.scheme = scheme;
  // pure advection: no production, dissipation, exchange, conduction, compression
  s.closures.base.kinetic_pressure = None{};
  s.closures.base.dissipation = None{};
  s.closures.shear_viscosity = None{};
  s.closures.conductivity = None{};
  s.closures.exchange = None{};
  Grid2D g(s);
  const std::vector<double> a = test::bubbling_fill(g);
  g.initialise(a, 2e-3);
  g.run_until(0.2);
  // cells of the initial bed: the projection/correction tolerances, not the advection, set the level.
  // Cells of the initially empty freeboard that solids have since reached (alpha_s > 1e-3; with the
  // full solids stress the splash reaches rows 23-24 by t = 0.2 s) went through the empty state, where
  // the accumulation takes max(alpha_s, alpha_floor) (grid2d_theta.cpp): measured 1.7e-9 to 4.5e-8.
  double worst = 0, worst_filled = 0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    if (g.alpha_s()[c] <= 1e-3) continue;
    const double dev = std::abs(g.theta()[c] / 2e-3 - 1);
    double& w = a[c] > 0 ? worst : worst_filled;
    w = std::max(w, dev);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_filled, 1e-6);
  EXPECT_GT(g.diagnostics().max_speed, 0.05);
}

}  // namespace

TEST(TfmGrid2DTheta, UniformThetaStaysUniformUnderAdvectionBackwardEuler) {
  uniform_theta_stays_uniform(TimeScheme::backward_euler);
}
TEST(TfmGrid2DTheta, UniformThetaStaysUniformUnderAdvectionBdf2) { uniform_theta_stays_uniform(TimeScheme::bdf2); }

TEST(TfmGrid2DTheta, BubblingBoxWithAllTermsKeepsThetaNonNegativeAndFinite) {
  Grid2DSetup s = box(10, 40, 0.05, 0.2);
  s.u_inlet = 0.3;
  Grid2D g(s);
  const std::vector<double> a = test::bubbling_fill(g);
  g.initialise(a, 1e-4);
  const double m0 = g.diagnostics().solids_mass;
  for (int k = 1; k <= 20; ++k) {
    g.run_until(0.01 * k);
    for (double t : g.theta()) {
      ASSERT_TRUE(std::isfinite(t));
      ASSERT_GE(t, 0.0);
    }
  }
  const auto d = g.diagnostics();
  EXPECT_NEAR(d.solids_mass, m0, 1e-12 * m0);
  EXPECT_GT(d.mean_theta, 0.0);
  EXPECT_LT(d.theta_iterations, s.theta_max_iter);  // the Picard passes converge
}

namespace {

Grid2D jj_box(bool jj, double specularity, double e_wall, double t_end) {
  Grid2DSetup s = box(10, 40, 0.05, 0.2);
  s.u_inlet = 0.3;
  s.solids_johnson_jackson = jj;
  s.specularity = specularity;
  s.e_wall = e_wall;
  Grid2D g(s);
  const std::vector<double> a = test::bubbling_fill(g);
  g.initialise(a, 1e-4);
  g.run_until(t_end);
  return g;
}

}  // namespace

TEST(TfmGrid2DTheta, JohnsonJacksonWallWithZeroSpecularityAndElasticWallIsFreeSlipAdiabatic) {
  // phi' = 0: tau_w = 0 and no slip generation; e_w = 1: no collisional loss -> the free-slip,
  // adiabatic wall exactly (the JJ terms add zeros)
  const Grid2D a = jj_box(false, 0.0, 1.0, 0.1), b = jj_box(true, 0.0, 1.0, 0.1);
  ASSERT_EQ(a.steps(), b.steps());
  for (std::size_t c = 0; c < a.alpha_s().size(); ++c) {
    EXPECT_EQ(a.alpha_s()[c], b.alpha_s()[c]);
    EXPECT_EQ(a.theta()[c], b.theta()[c]);
  }
}

TEST(TfmGrid2DTheta, JohnsonJacksonWallLossCoolsAndSpecularityHoldsTheWallSolids) {
  const Grid2D free_ = jj_box(false, 0.0, 1.0, 0.15);
  const Grid2D lossy = jj_box(true, 0.0, 0.2, 0.15);  // inelastic wall collisions, no shear
  EXPECT_LT(lossy.diagnostics().mean_theta, free_.diagnostics().mean_theta);
  // phi' = 1: the wall shear slows the solids on the wall faces relative to the free-slip bed
  const Grid2D rough = jj_box(true, 1.0, 1.0, 0.15);
  auto wall_speed = [](const Grid2D& g) {
    double s = 0;
    for (int j = 1; j < g.ny(); ++j)
      for (int i : {0, g.nx() - 1}) s += std::abs(g.v_s()[std::size_t(i + g.nx() * j)]) * g.alpha_s()[g.cell(i, j)];
    return s;
  };
  EXPECT_LT(wall_speed(rough), wall_speed(free_));
  for (double t : rough.theta()) EXPECT_GE(t, 0.0);
}
