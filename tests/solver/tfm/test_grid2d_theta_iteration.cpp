// The theta transport's iteration choice (Grid2DSetup::theta_iteration, grid2d_theta.cpp): the
// linearised form (a fixed number of Picard passes, no convergence test) against the converged one.
//  * stiff cooling (10 cooling times per step): theta stays >= 0 and finite, BE and BDF2;
//  * observed order in time (self-convergence on a dt ladder) of a non-uniform theta relaxing by
//    lagged conduction (kappa ~ sqrt(theta)) and Newton-linearised dissipation: BE 1, BDF2 2 with one
//    pass per step (BDF2 through the extrapolated linearisation point);
//  * a short bubbling box: the linearised form's distance from the converged one is below the
//    converged form's own time-discretisation error (the distance between dt and dt/2);
//  * the scene keys theta_iteration / theta_passes / theta_tol: bad values rejected by name.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ktgf/harness/run.hpp"
#include "support/scene_run.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"
#include "support/grid2d_box.hpp"

using namespace ktgf;
using namespace ktgf::solver::tfm;
using harness::json;

namespace {

Grid2DSetup box(int nx, int ny, double w, double h) { return test::theta_box(nx, ny, w, h); }

Grid2DSetup linearised(Grid2DSetup s, int passes = 1) {
  s.theta_iteration = ThetaIteration::linearised;
  s.theta_passes = passes;
  return s;
}

// A resting box (no gravity, no kinetic pressure, so the solids stay at rest) with a non-uniform
// theta: conduction with the lagged kappa(theta) ~ sqrt(theta) and the linearised dissipation
// ~ theta^1.5 are the nonlinear terms. e = 0.99 and d_p = 1 mm put the cooling time (~0.15 s) and
// the conduction time across the box (~0.1 s) in the same range, so both lags matter.
std::vector<double> relaxing_box(const Grid2DSetup& base, TimeScheme scheme, int steps, double t_end) {
  Grid2DSetup s = base;
  s.g = 0.0;
  s.u_inlet = 0.0;
  s.e = 0.99;
  s.d_p = 1e-3;
  s.scheme = scheme;
  s.closures.base.kinetic_pressure = None{};
  s.closures.exchange = None{};
  s.dt_max = t_end / steps;
  Grid2D g(s);
  const double alpha = 0.3, T0 = 1e-2, A = 0.6;
  std::vector<double> th(std::size_t(s.nx * s.ny));
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i) {
      const double x = (i + 0.5) * g.dx(), y = (j + 0.5) * g.dy();
      th[g.cell(i, j)] = T0 * (1 + A * std::cos(M_PI * x / s.width) * std::cos(M_PI * y / s.height));
    }
  const std::size_t nf = std::size_t(s.nx + 1) * std::size_t(s.ny), nyf = std::size_t(s.nx) * std::size_t(s.ny + 1);
  g.initialise(std::vector<double>(th.size(), alpha), th, std::vector<double>(nf, 0.0), std::vector<double>(nyf, 0.0),
               std::vector<double>(nf, 0.0), std::vector<double>(nyf, 0.0));
  for (int k = 0; k < steps; ++k) g.step(s.dt_max);
  EXPECT_NEAR(g.time(), t_end, 1e-12);
  return g.theta();
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t c = 0; c < a.size(); ++c) m = std::max(m, std::abs(a[c] - b[c]));
  return m;
}

// observed order from three runs at dt, dt/2, dt/4 (no reference needed)
double self_order(const Grid2DSetup& s, TimeScheme scheme, int steps, double t_end) {
  const auto a = relaxing_box(s, scheme, steps, t_end), b = relaxing_box(s, scheme, 2 * steps, t_end),
             c = relaxing_box(s, scheme, 4 * steps, t_end);
  return std::log2(max_diff(a, b) / max_diff(b, c));
}

}  // namespace

namespace {

// homogeneous cooling at rest, dt = 10 cooling times (c sqrt(theta0) dt / (3 rho_s alpha) = 10), 20
// steps; returns theta at the end, asserting theta >= 0, finite and falling at every step
double stiff_cooling(Grid2DSetup s, TimeScheme scheme) {
  s.g = 0.0;
  s.scheme = scheme;
  s.closures.exchange = None{};
  // tau = 3 rho_s alpha / (c sqrt(theta0)), c = gamma_s(theta = 1) of dissipation/lun at alpha 0.3
  const double alpha = 0.3, th0 = 1e-2;
  const double g0 = 1.0 / (1.0 - std::cbrt(alpha / s.alpha_max));
  const double c = 12 * (1 - s.e * s.e) * g0 * s.rho_s * alpha * alpha / (s.d_p * std::sqrt(M_PI));
  const double tau = 3 * s.rho_s * alpha / (c * std::sqrt(th0));
  s.dt_max = 10 * tau;
  Grid2D g(s);
  g.initialise(std::vector<double>(16, alpha), th0);
  double prev = th0;
  for (int k = 0; k < 20; ++k) {
    g.step(s.dt_max);
    for (double t : g.theta()) {
      EXPECT_TRUE(std::isfinite(t));
      EXPECT_GE(t, 0.0);
    }
    EXPECT_LE(g.theta()[5], prev * (1 + 1e-12));  // cooling only: never rises
    prev = g.theta()[5];
  }
  return g.theta()[5];
}

}  // namespace

TEST(TfmGrid2DThetaIteration, LinearisedStiffCoolingStaysNonNegativeAndFinite) {
  // one linearised pass per step with the Newton sink; BDF2's extrapolated start clipped at 0.
  // Haff at 200 cooling times: th0 / 201^2 = 2.5e-7. At 10 cooling times per step neither form is
  // accurate (measured: BE converged 4.7e-7, linearised 6.9e-7; BDF2 converged 2.65e-7, linearised
  // 2.2e-7); what must hold is positivity, monotone cooling, and the cooling itself: within a
  // factor 3 of Haff (no dissipation would leave th0, 4e4 times Haff; a clip to 0 would give 0).
  const double haff = 1e-2 / (201.0 * 201.0);
  for (TimeScheme scheme : {TimeScheme::backward_euler, TimeScheme::bdf2}) {
    const double tl = stiff_cooling(linearised(box(4, 4, 0.02, 0.02)), scheme);
    EXPECT_GT(tl, haff / 3) << int(scheme);
    EXPECT_LT(tl, haff * 3) << int(scheme);
  }
}

TEST(TfmGrid2DThetaIteration, LinearisedBackwardEulerIsFirstOrderInTime) {
  const Grid2DSetup s = linearised(box(8, 8, 0.02, 0.02));
  const double p = self_order(s, TimeScheme::backward_euler, 10, 0.1);  // 10 / 20 / 40 steps: 1.02 measured
  EXPECT_NEAR(p, 1.0, 0.15);
}

TEST(TfmGrid2DThetaIteration, LinearisedBdf2IsSecondOrderInTime) {
  const Grid2DSetup s = linearised(box(8, 8, 0.02, 0.02));
  // 40 / 80 / 160 steps: measured 2.06; without the extrapolated start (one pass from theta^n, an
  // O(dt^2) local lagging error) 1.35 on the same ladder, falling towards 1
  const double p = self_order(s, TimeScheme::bdf2, 40, 0.1);
  EXPECT_NEAR(p, 2.0, 0.2);
}

TEST(TfmGrid2DThetaIteration, ConvergedFormHasTheSameOrders) {
  // the reference for the two tests above: the Picard passes converged to 1e-13
  Grid2DSetup s = box(8, 8, 0.02, 0.02);
  s.theta_tol = 1e-13;
  s.theta_max_iter = 100;
  EXPECT_NEAR(self_order(s, TimeScheme::backward_euler, 10, 0.1), 1.0, 0.15);
  EXPECT_NEAR(self_order(s, TimeScheme::bdf2, 40, 0.1), 2.0, 0.2);
}

TEST(TfmGrid2DThetaIteration, LinearisedLaggingErrorIsBelowTheTimeStepError) {
  // the lagging error of one pass (O(dt^2) per step) against the converged form's own BE time
  // error, measured as the distance between the converged runs at dt and dt/2 (which is ~ half its
  // error at dt): the cheap form must cost less accuracy than halving the step would gain
  Grid2DSetup s = box(8, 8, 0.02, 0.02);
  s.theta_tol = 1e-13;
  s.theta_max_iter = 100;
  const auto conv = relaxing_box(s, TimeScheme::backward_euler, 10, 0.1);
  const auto conv2 = relaxing_box(s, TimeScheme::backward_euler, 20, 0.1);
  const auto lin = relaxing_box(linearised(s), TimeScheme::backward_euler, 10, 0.1);
  EXPECT_LT(max_diff(lin, conv), max_diff(conv, conv2)) << max_diff(lin, conv) << " " << max_diff(conv, conv2);
}

namespace {

// The bubbling box of test_grid2d_theta.cpp (10 x 40, inflow 0.3 m/s, every theta term on) to
// t_end; `refine` divides the step (dt_max and the Courant number).
Grid2D bubbling_box(Grid2DSetup s, double t_end, double refine = 1) {
  s.u_inlet = 0.3;
  s.dt_max /= refine;
  s.cfl /= refine;
  Grid2D g(s);
  const std::vector<double> a = test::bubbling_fill(g);
  g.initialise(a, 1e-4);
  g.run_until(t_end);
  return g;
}

// solids-volume weighted theta difference, relative to the weighted mean theta of b
double weighted_theta_diff(const Grid2D& a, const Grid2D& b) {
  double num = 0, den = 0;
  for (std::size_t c = 0; c < a.theta().size(); ++c) {
    num += b.alpha_s()[c] * std::abs(a.theta()[c] - b.theta()[c]);
    den += b.alpha_s()[c] * b.theta()[c];
  }
  return num / den;
}

}  // namespace

TEST(TfmGrid2DThetaIteration, LinearisedAgreesWithConvergedInABubblingBoxWithinTheTimeStepError) {
  // 0.05 s (~100 steps, before the flow becomes chaotic): the distance of the one-pass form from the
  // converged one (theta_tol 1e-10) must be below the converged form's own time-discretisation
  // error, measured as its distance to the run at half the step (BE: ~ half its error at dt)
  Grid2DSetup s = box(10, 40, 0.05, 0.2);
  s.theta_tol = 1e-10;
  s.theta_max_iter = 100;
  const double t = 0.05;
  const Grid2D conv = bubbling_box(s, t), half = bubbling_box(s, t, 2), lin = bubbling_box(linearised(s), t);
  ASSERT_EQ(lin.steps(), conv.steps());
  const double lag = weighted_theta_diff(lin, conv), step_err = weighted_theta_diff(half, conv);
  EXPECT_LT(lag, step_err) << lag << " " << step_err;
  for (double th : lin.theta()) {
    ASSERT_TRUE(std::isfinite(th));
    ASSERT_GE(th, 0.0);
  }
  EXPECT_EQ(lin.diagnostics().theta_iterations, 1);
  // the loose conduction solve of the bubbling scene's default (theta_solve_tol 1e-6): its
  // distance from the 1e-12 solve must be far below the pass's own lagging error (a tenth)
  Grid2DSetup loose = linearised(s);
  loose.theta_solve_tol = 1e-6;
  const Grid2D lin6 = bubbling_box(loose, t);
  EXPECT_LT(weighted_theta_diff(lin6, lin), 0.1 * lag) << weighted_theta_diff(lin6, lin) << " " << lag;
  EXPECT_LT(lin6.diagnostics().theta_linear_iterations, lin.diagnostics().theta_linear_iterations);
}

TEST(TfmGrid2DThetaIteration, ConvergedFormWithTheForcedSolveTolerancesStaysConverged) {
  // converged passes: the early conduction solves are loose (1e-3 of the previous change, at most
  // 1e-4), so a stop at theta_tol must still mean a converged step: theta_tol 1e-8 against 1e-12
  // (whose forcing ends at the 1e-12 floor) over 40 steps of the bubbling box
  Grid2DSetup s = box(10, 40, 0.05, 0.2);
  s.theta_tol = 1e-8;
  s.theta_max_iter = 100;
  Grid2DSetup tight = s;
  tight.theta_tol = 1e-12;
  const Grid2D a = bubbling_box(s, 0.02), b = bubbling_box(tight, 0.02);
  EXPECT_LT(weighted_theta_diff(a, b), 1e-6);  // 100 theta_tol: the Picard remainder of 40 steps
}

namespace {

std::string error_of(const harness::json& user) { return ktgf::test::scene_error(user); }

}  // namespace

TEST(TfmGrid2DThetaIteration, BadSceneValuesAreRejectedWithTheKeyNamed) {
  const json base = {{"scene", "tfm_bubbling_bed"}, {"nx", 4}, {"ny", 8}, {"t_end", 0.01}, {"t_start_stats", 0.0},
                     {"theta", "transport"}};
  json a = base;
  a["theta_iteration"] = "newton";
  EXPECT_NE(error_of(a).find("theta_iteration: 'newton'"), std::string::npos) << error_of(a);
  json b = base;
  b["theta_passes"] = 0;
  EXPECT_NE(error_of(b).find("theta_passes"), std::string::npos) << error_of(b);
  json c = base;
  c["theta_passes"] = 1.5;
  EXPECT_NE(error_of(c).find("theta_passes"), std::string::npos) << error_of(c);
  json d = base;
  d["theta_tol"] = -1e-6;
  EXPECT_NE(error_of(d).find("theta_tol"), std::string::npos) << error_of(d);
  json ok = base;
  ok["theta_iteration"] = "linearised";
  ok["theta_passes"] = 2;
  EXPECT_EQ(error_of(ok), "");
}
