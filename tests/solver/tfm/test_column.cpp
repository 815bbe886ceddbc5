// The 1D two-fluid column against analytic solutions: Haff's law (0D cooling, observed order of
// backward Euler and BDF2), mass conservation to round-off, hydrostatic packed bed, hindered
// settling of a uniform suspension (the Kynch upper shock).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ktgf/solver/tfm/column.hpp"

using namespace ktgf;
using namespace ktgf::solver::tfm;

namespace {

// Haff's law for (3/2) rho_s alpha dtheta/dt = -12 (1-e^2) g0 rho_s alpha^2 theta^1.5 / (d sqrt(pi)):
// theta(t) = theta0 / (1 + K sqrt(theta0) t / 2)^2,  K = 8 (1 - e^2) g0 alpha / (d sqrt(pi)).
double haff(double theta0, double alpha, double g0, double e, double d, double t) {
  const double K = 8 * (1 - e * e) * g0 * alpha / (d * std::sqrt(M_PI));
  const double s = 1 + K * std::sqrt(theta0) * t / 2;
  return theta0 / (s * s);
}

double hcs_error(TimeScheme scheme, double dt, double t_end, double alpha = 0.3) {
  ColumnSetup s;
  s.cells = 1;
  s.momentum = false;
  s.theta_equation = true;
  s.scheme = scheme;
  s.dt_max = dt;
  s.e = 0.8;
  s.d_p = 1e-3;
  s.closures.radial = radial_distribution::CarnahanStarling{};
  Column c(s);
  const double theta0 = 1.0;
  c.initialise({alpha}, theta0);
  c.run_until(t_end);
  const double g0 = (1 - alpha / 2) / std::pow(1 - alpha, 3);  // Carnahan-Starling
  return std::abs(c.theta()[0] - haff(theta0, alpha, g0, s.e, s.d_p, t_end)) /
         haff(theta0, alpha, g0, s.e, s.d_p, t_end);
}

}  // namespace

TEST(TfmColumn, HomogeneousCoolingFollowsHaffWithObservedOrders) {
  // t_end = 0.05 s is ~ 6 Haff times for these parameters: theta falls by a factor ~ 40.
  const double t_end = 0.05;
  const double be1 = hcs_error(TimeScheme::backward_euler, 1e-4, t_end);
  const double be2 = hcs_error(TimeScheme::backward_euler, 5e-5, t_end);
  const double bd1 = hcs_error(TimeScheme::bdf2, 1e-4, t_end);
  const double bd2 = hcs_error(TimeScheme::bdf2, 5e-5, t_end);
  const double order_be = std::log2(be1 / be2), order_bdf2 = std::log2(bd1 / bd2);
  EXPECT_NEAR(order_be, 1.0, 0.1) << be1 << " " << be2;
  EXPECT_NEAR(order_bdf2, 2.0, 0.1) << bd1 << " " << bd2;
  EXPECT_LT(bd2, 2e-4);
}

TEST(TfmColumn, Bdf2StiffCoolingStaysPositiveAndFollowsHaff) {
  // alpha_s = 0.6 (Carnahan-Starling g0 = 10.9): K = 8 (1 - 0.64) 10.9 0.6 / (1e-3 sqrt(pi)) = 1.06e4 1/s,
  // so K sqrt(theta0) dt = 5.3 at dt = 5e-4 s. After the first (backward-Euler) step theta ~ 0.05,
  // and BDF2's old-level part 2 q^1 - q^0 / 2 is negative: without the positivity fallback the
  // step clipped theta to 0, a fixed point of the cooling law (relative error 1 for ever).
  // Haff at t = 0.05 s: theta = 1 / (1 + 1.06e4 * 0.05 / 2)^2 = 1.4e-5.
  const double e_stiff = hcs_error(TimeScheme::bdf2, 5e-4, 0.05, 0.6);
  EXPECT_LT(e_stiff, 0.05);
  // and it converges: ten times smaller steps (K sqrt(theta0) dt = 0.53, the fallback acts at most
  // in the first steps) give more than ten times less error (measured 2.9e-2 -> 1.3e-3)
  EXPECT_LT(hcs_error(TimeScheme::bdf2, 5e-5, 0.05, 0.6), 0.1 * e_stiff);
}

TEST(TfmColumn, ThetaStaysNonNegativeForHugeSteps) {
  ColumnSetup s;
  s.cells = 1;
  s.momentum = false;
  s.theta_equation = true;
  s.dt_max = 10.0;  // thousands of Haff times in one step
  s.e = 0.0;
  Column c(s);
  c.initialise({0.5}, 100.0);
  c.run_until(100.0);
  EXPECT_GE(c.theta()[0], 0.0);
  EXPECT_TRUE(std::isfinite(c.theta()[0]));
}

namespace {

// Hindered settling velocity of a uniform suspension in a closed column, from the steady
// force balance of the two phases (independent of the solver's time stepping):
//   mixture: dp/dx = -(alpha_g rho_g + alpha rho_s) g;  solids: beta (u_g - u_s) = alpha alpha_g (rho_s - rho_g) g,
//   zero net volume flux: u_g = -alpha u_s / alpha_g  =>  u_s = -alpha alpha_g^2 (rho_s - rho_g) g / beta(|u_s|/alpha_g).
// Solved by bisection on |u_s| (beta grows with slip, so the residual is monotone).
template <class Drag>
double settling_velocity(const Drag& drag, const ColumnSetup& s, double alpha) {
  const double ag = 1 - alpha;
  auto residual = [&](double w) {  // w = -u_s > 0
    const double beta = drag(drag::Args<double>{alpha, s.rho_g, s.mu_g, s.d_p, w / ag});
    return w * beta - alpha * ag * ag * (s.rho_s - s.rho_g) * s.g;
  };
  double lo = 0, hi = 100;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0 ? hi : lo) = mid;
  }
  return -0.5 * (lo + hi);
}

}  // namespace

TEST(TfmColumn, BatchSedimentationConservesMassAndTheUpperShockFallsAtTheHinderedVelocity) {
  ColumnSetup s;
  s.cells = 200;
  s.height = 0.5;
  s.d_p = 1e-4;  // Stokes-regime glass in air: u_t ~ 0.6 m/s
  s.closures.drag = drag::WenYu{};
  s.closures.kinetic_pressure = None{};
  s.dt_max = 2e-4;
  Column c(s);
  const double alpha0 = 0.1, h0 = 0.4;
  std::vector<double> a(200);
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = (double(k) + 0.5) * c.dx() < h0 ? alpha0 : 0.0;
  c.initialise(a, 0.0);
  const double m0 = c.diagnostics().solids_mass;
  const double u_hs = settling_velocity(drag::WenYu{}, s, alpha0);
  const double t = 0.25 * h0 / std::abs(u_hs);  // the shock has fallen a quarter of the bed
  c.run_until(t);
  const auto d = c.diagnostics();
  EXPECT_NEAR(d.solids_mass / m0 - 1, 0.0, 1e-13) << "solids mass drift";
  EXPECT_GE(d.min_alpha, -1e-14);
  const double h_num = c.interface_height(0.5 * alpha0), h_exact = h0 + u_hs * t;
  // the TVD front spreads over ~3 cells; the start-up of the velocity takes ~ u_t/g
  EXPECT_NEAR(h_num, h_exact, 3 * c.dx() + std::abs(u_hs) * std::abs(u_hs) / s.g) << "u_hs = " << u_hs;
}

TEST(TfmColumn, CompactingBedComesToRestSupportedByItsFrictionalPressure) {
  // A column filled with solids at alpha_s = 0.55 compacts under its weight until the frictional
  // pressure carries the buoyant weight: dP_f/dx = -alpha_s (rho_s - rho_g) g, and the gas is
  // hydrostatic, dp/dx = -rho_g g.
  ColumnSetup s;
  s.cells = 50;
  s.height = 0.2;
  s.closures.kinetic_pressure = None{};
  s.dt_max = 1e-4;
  Column c(s);
  c.initialise(std::vector<double>(50, 0.55), 0.0);
  const double m0 = c.diagnostics().solids_mass;
  c.run_until(2.0);
  const auto d = c.diagnostics();
  EXPECT_NEAR(d.solids_mass / m0 - 1, 0.0, 1e-13);
  EXPECT_LT(d.max_alpha, s.alpha_max);
  const auto& a = c.alpha_s();
  const frictional::JohnsonJacksonPressure pf;
  auto P = [&](double x) {
    frictional::Args<double> f;
    f.alpha_s = x;
    f.alpha_min = s.alpha_min_friction;
    f.alpha_max = s.alpha_max;
    return pf(f);
  };
  int checked = 0;
  for (std::size_t f = 1; f < a.size(); ++f) {
    if (a[f - 1] < s.alpha_min_friction + 0.02 || a[f] < s.alpha_min_friction + 0.02) continue;  // the bed surface
    ++checked;
    EXPECT_LT(std::abs(c.u_s()[f]), 1e-5) << "face " << f;
    const double af = 0.5 * (a[f - 1] + a[f]);
    const double dPdx = (P(a[f]) - P(a[f - 1])) / c.dx();
    EXPECT_NEAR(dPdx / (-af * (s.rho_s - s.rho_g) * s.g), 1.0, 1e-3) << "face " << f;
    const double dpdx = (c.pressure()[f] - c.pressure()[f - 1]) / c.dx();
    // the bed still creeps (|u_s| ~ 1e-6 m/s): its drag on the gas is ~ 0.3% of the gas weight
    EXPECT_NEAR(dpdx / (-s.rho_g * s.g), 1.0, 5e-3) << "face " << f;
  }
  EXPECT_GT(checked, 40);
}

TEST(TfmColumn, PackedBedBelowMinimumFluidisationHasTheErgunPressureDrop) {
  // Gidaspow drag is Ergun for alpha_s > 0.2, so the pressure drop across the packed bed is
  // sum over faces of [150 alpha^2 mu U / (alpha_g^3 d^2) + 1.75 alpha rho_g U^2 / (alpha_g^3 d) + rho_g g] dx
  // (Ergun 1952 at the local voidage, plus the gas head).
  ColumnSetup s;
  s.cells = 60;
  s.height = 0.3;
  s.u_inlet = 0.02;  // U_mf of 0.5 mm sand in air is ~ 0.1 m/s (Wen-Yu)
  s.closures.drag = drag::Gidaspow{};
  s.closures.kinetic_pressure = None{};
  s.dt_max = 2e-4;
  Column c(s);
  std::vector<double> a(60, 0.55);
  c.initialise(a, 0.0);
  c.run_until(1.0);
  const auto& al = c.alpha_s();
  // between the centres of cells 2 and 40, inside the packed bed (its surface is near cell 57)
  double ergun = 0;
  for (std::size_t f = 3; f <= 40; ++f) {
    const double x = 0.5 * (al[f - 1] + al[f]), e = 1 - x, U = s.u_inlet;
    ergun += (150 * x * x * s.mu_g * U / (e * e * e * s.d_p * s.d_p) + 1.75 * x * s.rho_g * U * U / (e * e * e * s.d_p) +
              s.rho_g * s.g) *
             c.dx();
  }
  const double dp = c.pressure()[2] - c.pressure()[40];
  EXPECT_NEAR(dp / ergun, 1.0, 1e-3);
  for (std::size_t f = 1; f <= 50; ++f) EXPECT_LT(std::abs(c.u_s()[f]), 1e-4) << "face " << f;
}

TEST(TfmColumn, ExactlyEmptyFreeboardCellsStayFiniteWithTheDefaultClosures) {
  // A bed under a freeboard whose cells hold exactly alpha_s = 0 (the natural state above a bed),
  // default closures (Lun g0, Lun kinetic pressure, Johnson-Jackson friction, Gidaspow drag). The
  // implicit fraction correction needs G = dp_s/dalpha_s = rho_s theta (1 + 4(1+e) alpha g0 +
  // 2(1+e) alpha^2 g0') in every cell; at alpha_s = 0 its limit is rho_s theta. Before the fix the
  // dual-number G was NaN there (g0' of Lun is +inf at 0, times alpha^2 = 0) and the first step
  // turned the whole column NaN. Settling (closed) and gas-through (above U_mf), theta frozen and
  // transported.
  for (const double u_in : {0.0, 0.25}) {
    for (const bool theta_eq : {false, true}) {
      ColumnSetup s;
      s.cells = 40;
      s.height = 0.4;
      s.u_inlet = u_in;
      s.theta_equation = theta_eq;
      Column c(s);
      std::vector<double> a(40, 0.0);
      for (std::size_t k = 0; k < 20; ++k) a[k] = 0.45;  // bed below, a[20..39] = 0 exactly
      c.initialise(a, 1e-3);
      const double m0 = c.diagnostics().solids_mass;
      auto all_finite = [](const std::vector<double>& v) {
        for (double x : v)
          if (!std::isfinite(x)) return false;
        return true;
      };
      for (int n = 0; n < 20; ++n) {
        c.step(1e-3);
        const std::string where = "u_inlet " + std::to_string(u_in) + ", theta_equation " +
                                  std::to_string(theta_eq) + ", step " + std::to_string(n + 1);
        ASSERT_TRUE(all_finite(c.alpha_s())) << where;
        ASSERT_TRUE(all_finite(c.theta())) << where;
        ASSERT_TRUE(all_finite(c.pressure())) << where;
        ASSERT_TRUE(all_finite(c.u_s())) << where;
        ASSERT_TRUE(all_finite(c.u_g())) << where;
        const auto d = c.diagnostics();
        ASSERT_GE(d.min_alpha, -1e-14) << where;
        ASSERT_LT(d.max_alpha, s.alpha_max) << where;
        for (double t : c.theta()) ASSERT_GE(t, 0.0) << where;
        ASSERT_NEAR(d.solids_mass / m0 - 1, 0.0, 1e-13) << where;
      }
      // a settling bed lifts nothing: the upper freeboard (x > 0.3 m) is still exactly empty
      if (u_in == 0.0) {
        for (std::size_t k = 30; k < 40; ++k) EXPECT_EQ(c.alpha_s()[k], 0.0) << "cell " << k;
      }
    }
  }
}

TEST(TfmColumn, TraceSolidsAboveABedCarryOnlyTheThetaTheyReceiveAndTheirCompressionHeating) {
  // Bubbling-onset bed (u_inlet 0.25 m/s, ~2.5 U_mf of 0.5 mm sand) under an exactly empty
  // freeboard, default closures, theta transported, 0.5 s. Bound, by hand, for a trace cell
  // (alpha_s < 1e-6 after the step) from the terms the column's theta equation holds there:
  //   (3/2) rho_s [(alpha theta)' - alpha theta + (dt/dx) (F_+ theta_+ - F_- theta_-)]
  //       = -dt p_s' div u_s - dt gamma_s',          alpha' = alpha - (dt/dx) (F_+ - F_-),
  // F the continuity's solids fluxes, theta_+- their face values (van Leer, between the two
  // cells of the face, so <= Theta = max theta^n over cells k-2..k+2), p_s = rho_s alpha theta
  // (1 + 2(1+e) alpha g0) -> rho_s alpha theta (the correction is < 1e-5 at alpha_s < 1e-6),
  // gamma_s >= 0 (a sink). No other production in 1D (no shear, no fluctuation exchange). The
  // inertia (alpha theta)' is taken with alpha' floored at alpha_floor (so p_s/rho_s over it is
  // alpha' / max(alpha', alpha_floor) theta'). With the upwind outflow value this gives, backward
  // Euler, compression implicit in theta':
  //   theta' <= Theta / (1 - (2/3) dt max(-div u_s, 0) alpha' / max(alpha', alpha_floor)) = C Theta.
  // (The ghost velocities above a bed converge at up to 1e4 s^-1, so the floor matters there.)
  // Test: theta' <= 2 C Theta (the factor 2 is a margin for the van Leer outflow value, which may
  // lie below the cell's own theta). Measured: max theta' / (C Theta) = 1.000 with the fix; 535
  // before it (theta 176 m^2/s^2 at alpha_s 1.7e-10, t = 0.284 s, next to a cell at theta 0.29):
  // the alpha theta flux was a separate TVD value of the product, whose limiter took the upwind
  // value where the one of alpha_s took the empty downwind value.
  ColumnSetup s;
  s.cells = 40;
  s.height = 0.4;
  s.u_inlet = 0.25;
  s.theta_equation = true;
  Column c(s);
  std::vector<double> a(40, 0.0);
  for (std::size_t k = 0; k < 20; ++k) a[k] = 0.45;  // a[20..39] = 0 exactly
  c.initialise(a, 1e-3);
  int trace_samples = 0;
  double worst = 0, worst_t = 0, worst_theta = 0;
  while (c.time() < 0.5) {
    const std::vector<double> theta_n = c.theta();
    const double dt = c.step(1e-3);
    const auto &al = c.alpha_s(), &th = c.theta(), &us = c.u_s();
    for (std::size_t k = 0; k < al.size(); ++k) {
      if (!(al[k] < 1e-6)) continue;
      ++trace_samples;
      double big = 0;
      for (std::size_t j = (k >= 2 ? k - 2 : 0); j <= std::min(k + 2, al.size() - 1); ++j) big = std::max(big, theta_n[j]);
      const double div = (us[k + 1] - us[k]) / c.dx();
      const double C = 1.0 / (1.0 - (2.0 / 3.0) * dt * std::max(-div, 0.0) * al[k] / std::max(al[k], s.alpha_floor));
      ASSERT_GT(C, 0.0);
      const double r = big > 0 ? th[k] / (C * big) : (th[k] > 0 ? 1e300 : 0.0);
      if (r > worst) {
        worst = r;
        worst_t = c.time();
        worst_theta = th[k];
      }
    }
  }
  EXPECT_GT(trace_samples, 1000);  // the bed did lift trace solids into the freeboard
  EXPECT_LE(worst, 2.0) << "theta " << worst_theta << " m^2/s^2 at t = " << worst_t << " s";
}
