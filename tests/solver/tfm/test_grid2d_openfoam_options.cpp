// OpenFOAM-compatibility options of the 2D two-fluid grid (solver/tfm/grid2d.hpp):
//  * g0_alpha_limit: the radial distribution at min(alpha_s, limit) (OpenFOAM's SinclairJackson g0 at
//    min(alpha, alphaMinFriction)): the shared solids-pressure helper and the theta equation's
//    dissipation use the capped g0 (hand values), the default is bit-identical to a limit >= alpha_max,
//    the scene key is validated;
//  * fluctuation_exchange/van_wachem_js (J1 - J2, OpenFOAM's Theta-equation exchange): selected in a
//    bubbling box it runs finite and raises the bed theta over viscous damping alone (J2 >= 0 is an
//    added source).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ktgf/harness/run.hpp"
#include "support/scene_run.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"
#include "support/grid2d_box.hpp"

using namespace ktgf;
using namespace ktgf::solver::tfm;
namespace harness = ktgf::harness;

namespace {

constexpr double kPi = 3.141592653589793;

// Sinclair-Jackson / Lun g0 = 1 / (1 - (alpha/alpha_max)^(1/3)), by hand
double g0_hand(double a, double amax) { return 1.0 / (1.0 - std::cbrt(a / amax)); }

Grid2DSetup box(int nx, int ny, double w, double h) { return test::theta_box(nx, ny, w, h); }

using test::bubbling_fill;

// One backward-Euler step of homogeneous cooling at rest, alpha_s uniform: returns theta^{n+1} and dt.
double cooling_step(double alpha, double limit, double* dt_out) {
  Grid2DSetup s = box(4, 4, 0.02, 0.02);
  s.g = 0.0;
  s.u_inlet = 0.0;
  s.closures.exchange = None{};
  s.theta_tol = 1e-14;
  s.theta_max_iter = 50;
  s.dt_max = 4e-4;
  s.g0_alpha_limit = limit;
  Grid2D g(s);
  g.initialise(std::vector<double>(16, alpha), 1e-2);
  *dt_out = g.step(s.dt_max);
  EXPECT_LT(g.diagnostics().max_speed, 1e-12);  // at rest: the uniform (frictional) pressure has no gradient
  return g.theta()[5];
}

// (3/2) rho alpha (theta - theta0)/dt = -c theta^(3/2), c = 12 (1 - e^2) g0 rho alpha^2 / (d sqrt(pi)), by Newton
double cooling_hand(const Grid2DSetup& s, double alpha, double g0, double dt, double th0) {
  const double c = 12 * (1 - s.e * s.e) * g0 * s.rho_s * alpha * alpha / (s.d_p * std::sqrt(kPi));
  const double m = 1.5 * s.rho_s * alpha / dt;
  double x = th0;
  for (int k = 0; k < 100; ++k) x -= (m * (x - th0) + c * std::pow(x, 1.5)) / (m + 1.5 * c * std::sqrt(x));
  return x;
}

std::string error_of(const harness::json& user) { return ktgf::test::scene_error(user); }

}  // namespace

TEST(TfmG0AlphaLimit, G0ArgumentCapsValueAndSlope) {
  const Dual<double> above = g0_argument(Dual<double>{0.58, 1.0}, 0.5);
  EXPECT_EQ(above.v, 0.5);
  EXPECT_EQ(above.d, 0.0);  // OpenFOAM's min(alpha, alphaMinFriction): constant above the cap
  const Dual<double> below = g0_argument(Dual<double>{0.4, 1.0}, 0.5);
  EXPECT_EQ(below.v, 0.4);
  EXPECT_EQ(below.d, 1.0);
  EXPECT_EQ(g0_argument(0.3, std::numeric_limits<double>::infinity()), 0.3);
}

TEST(TfmG0AlphaLimit, SolidsPressureHelperUsesTheCappedG0_HandValue) {
  // Lun pressure rho alpha theta (1 + 2(1+e) alpha g0) at alpha 0.58, theta 1e-3, e 0.8, rho 2500,
  // alpha_max 0.62, cap 0.5: g0 = 1/(1 - cbrt(0.5/0.62)) = 14.452238; p = 2500 * 0.58 * 1e-3 * (1 + 3.6 * 0.58
  // * 14.452238) = 45.205597 Pa; slope at fixed g0: 2500 * 1e-3 * (1 + 7.2 * 0.58 * 14.452238) = 153.381369 Pa
  Grid2DSetup s;
  s.rho_s = 2500;
  s.e = 0.8;
  s.alpha_max = 0.62;
  s.g0_alpha_limit = 0.5;
  const radial_distribution::Lun rdf{};
  const solids_pressure::Lun kin{};
  const Dual<double> capped = solids_pressure_with_slope(rdf, kin, None{}, s, Dual<double>{0.58, 1.0}, 1e-3);
  EXPECT_NEAR(g0_hand(0.5, 0.62), 14.452238, 1e-6);
  EXPECT_NEAR(capped.v, 45.205597, 1e-5);
  EXPECT_NEAR(capped.d, 153.381369, 1e-5);
  // uncapped: g0(0.58) = 45.485181 and its slope dg0/dalpha enter
  s.g0_alpha_limit = std::numeric_limits<double>::infinity();
  const Dual<double> free_ = solids_pressure_with_slope(rdf, kin, None{}, s, Dual<double>{0.58, 1.0}, 1e-3);
  const double g = g0_hand(0.58, 0.62);
  EXPECT_NEAR(free_.v, 2500 * 0.58 * 1e-3 * (1 + 3.6 * 0.58 * g), 1e-9);
  EXPECT_GT(free_.d, 10 * capped.d);
  // below the cap the limit changes nothing
  s.g0_alpha_limit = 0.5;
  const Dual<double> low = solids_pressure_with_slope(rdf, kin, None{}, s, Dual<double>{0.45, 1.0}, 1e-3);
  s.g0_alpha_limit = std::numeric_limits<double>::infinity();
  const Dual<double> low_free = solids_pressure_with_slope(rdf, kin, None{}, s, Dual<double>{0.45, 1.0}, 1e-3);
  EXPECT_EQ(low.v, low_free.v);
  EXPECT_EQ(low.d, low_free.d);
}

TEST(TfmG0AlphaLimit, ThetaEquationDissipatesWithTheCappedG0) {
  // homogeneous cooling at alpha 0.58, one backward-Euler step: the solver's theta is the hand solution
  // with g0(0.5) = 14.45 when capped, with g0(0.58) = 45.49 (the default) when not
  const Grid2DSetup s = box(4, 4, 0.02, 0.02);
  double dt = 0;
  const double capped = cooling_step(0.58, 0.5, &dt);
  EXPECT_LT(std::abs(capped - cooling_hand(s, 0.58, g0_hand(0.5, 0.62), dt, 1e-2)) / capped, 1e-9);
  const double free_ = cooling_step(0.58, std::numeric_limits<double>::infinity(), &dt);
  EXPECT_LT(std::abs(free_ - cooling_hand(s, 0.58, g0_hand(0.58, 0.62), dt, 1e-2)) / free_, 1e-9);
  EXPECT_GT(capped, 1.3 * free_);  // three times weaker dissipation
}

TEST(TfmG0AlphaLimit, DefaultIsBitIdenticalToALimitAtAlphaMax) {
  // every g0 site (pressure, shear and bulk viscosity, theta terms, Johnson-Jackson walls) at
  // alpha_s <= alpha_max - 1e-6
  auto run = [](double limit) {
    Grid2DSetup s = box(10, 40, 0.05, 0.2);
    s.u_inlet = 0.3;
    s.solids_johnson_jackson = true;
    s.closures.bulk_viscosity = bulk_viscosity::Lun{};
    s.g0_alpha_limit = limit;
    Grid2D g(s);
    g.initialise(bubbling_fill(g), 1e-4);
    g.run_until(0.05);
    return g;
  };
  const Grid2D a = run(std::numeric_limits<double>::infinity()), b = run(0.62);
  ASSERT_EQ(a.steps(), b.steps());
  for (std::size_t c = 0; c < a.alpha_s().size(); ++c) {
    ASSERT_EQ(a.alpha_s()[c], b.alpha_s()[c]);
    ASSERT_EQ(a.theta()[c], b.theta()[c]);
  }
  for (std::size_t f = 0; f < a.v_s().size(); ++f) ASSERT_EQ(a.v_s()[f], b.v_s()[f]);
  // and the cap at 0.5 acts in the packed bed (0.51-0.55 initially)
  const Grid2D c = run(0.5);
  double diff = 0;
  for (std::size_t k = 0; k < a.theta().size(); ++k) diff = std::max(diff, std::abs(a.theta()[k] - c.theta()[k]));
  EXPECT_GT(diff, 0.0);
}

TEST(TfmG0AlphaLimit, SceneKeyIsValidatedWithItsNameAndValue) {
  for (double bad : {0.0, -0.1, 0.7}) {
    const std::string e = error_of({{"scene", "tfm_bubbling_bed"}, {"g0_alpha_limit", bad}});
    EXPECT_NE(e.find("g0_alpha_limit"), std::string::npos) << e;
    EXPECT_NE(e.find("(0, alpha_max = 0.62]"), std::string::npos) << e;
  }
  const std::string e = error_of({{"scene", "tfm_bubbling_bed"}, {"g0_alpha_limit", "half"}});
  EXPECT_NE(e.find("g0_alpha_limit: expected a number or null, got a string"), std::string::npos) << e;
}

TEST(TfmG0AlphaLimit, SceneRunsWithTheOpenFoamOptions) {
  // tiny bed, theta transport, the OpenFOAM exchange and the cap: completes, theta finite and positive
  const harness::RunOutput out = harness::run_scene(harness::resolve_scene(
      {{"scene", "tfm_bubbling_bed"}, {"nx", 4}, {"ny", 40}, {"width", 0.01}, {"height", 0.1}, {"d_p", 1e-3},
       {"u_inlet", 1.2}, {"bed_height", 0.04}, {"t_end", 0.02}, {"t_start_stats", 0.01}, {"sample_dt", 0.002},
       {"probe_heights", {0.01}}, {"theta", "transport"}, {"g0_alpha_limit", 0.5},
       {"closures", {{"fluctuation_exchange", "fluctuation_exchange/van_wachem_js"}}}}));
  ASSERT_TRUE(out.summary["complete"].get<bool>());
  EXPECT_EQ(out.summary["config"]["g0_alpha_limit"].get<double>(), 0.5);
  const double th = out.summary["results"]["theta_mean_in_bed"].get<double>();
  EXPECT_TRUE(std::isfinite(th));
  EXPECT_GT(th, 0.0);
  // the theta Picard passes are reported (series column and the window mean), within [1, theta_max_iter]
  EXPECT_NE(out.series_csv.find(",theta_iterations"), std::string::npos);
  const double it = out.summary["results"]["theta_iterations_mean"].get<double>();
  EXPECT_GE(it, 1.0);
  EXPECT_LE(it, 20.0);
}

TEST(TfmBetaSlipExchange, RaisesTheBedThetaOverViscousDampingAlone) {
  // J2 = beta^2 d slip^2 / (4 alpha rho sqrt(pi theta)) >= 0 adds to the sources of the theta equation:
  // the time-mean bed theta with J1 - J2 exceeds the one with the damping J1 alone
  auto run = [](const ExchangeModel& ex, double* iters) {
    Grid2DSetup s = box(10, 40, 0.05, 0.2);
    s.u_inlet = 0.3;
    s.closures.exchange = ex;
    Grid2D g(s);
    g.initialise(bubbling_fill(g), 1e-4);
    double sum = 0;
    int n = 0, worst = 0;
    for (int k = 1; k <= 20; ++k) {
      g.run_until(0.01 * k);
      for (double t : g.theta()) {
        EXPECT_TRUE(std::isfinite(t));
        EXPECT_GE(t, 0.0);
      }
      worst = std::max(worst, g.diagnostics().theta_iterations);
      if (k > 5) {
        sum += g.diagnostics().mean_theta;
        ++n;
      }
    }
    *iters = worst;
    return sum / n;
  };
  double it_damp = 0, it_js = 0;
  const double damp = run(fluctuation_exchange::ViscousDamping{}, &it_damp);
  const double js = run(fluctuation_exchange::VanWachemJs{}, &it_js);
  EXPECT_GT(js, damp) << js << " " << damp << " it " << it_js << " " << it_damp;
  EXPECT_GT(damp, 0.0);
  EXPECT_LT(it_js, Grid2DSetup{}.theta_max_iter);  // the Newton-linearised J2 lets the Picard passes converge
}

TEST(TfmBetaSlipExchange, TraceSolidsInTheFreeboardStayCoolAndThePicardConverges) {
  // A freeboard holding trace solids, alpha_s = 1e-20 below alpha_floor (1e-8), where the drag beta is
  // taken at the floor. J2 = beta^2 d slip^2 / (4 alpha rho sqrt(pi theta)) must use the same alpha_s, or
  // it is 1e12 x the damping 3 beta that should balance it (the Picard iterate then grew x3 per pass).
  // Bound by hand: dilute J1 = J2 gives theta^1.5 = (beta/alpha) d slip^2 / (12 rho_s sqrt(pi)), with
  // Wen-Yu beta/alpha = 0.75 C_D rho_g slip / d; at slip 1 m/s (above any slip here; u_inlet 0.3 m/s),
  // Re = 1.16 * 1 * 3e-4 / 1.84e-5 = 18.9, C_D = 24/Re (1 + 0.15 Re^0.687) = 2.70, beta/alpha = 7830 s^-1,
  // theta^1.5 = 7830 * 3e-4 / (12 * 2500 * 1.7725) = 4.4e-5, theta = 1.25e-3 m^2/s^2 < 1e-2.
  Grid2DSetup s = box(10, 40, 0.05, 0.2);
  s.u_inlet = 0.3;
  s.closures.exchange = fluctuation_exchange::VanWachemJs{};
  ASSERT_EQ(s.theta_iteration, ThetaIteration::converged);
  Grid2D g(s);
  auto a = bubbling_fill(g);
  for (double& x : a)
    if (x == 0.0) x = 1e-20;
  g.initialise(a, 1e-4);
  for (int k = 1; k <= 10; ++k) {
    g.run_until(0.002 * k);
    EXPECT_LT(g.diagnostics().theta_iterations, s.theta_max_iter) << "t " << g.time();
    double worst = 0;
    for (double t : g.theta()) worst = std::max(worst, t);
    EXPECT_LT(worst, 1e-2) << "t " << g.time();
  }
}
