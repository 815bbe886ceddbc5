// Garzo-Dufty (1999) shear viscosity: dilute Chapman-Enskog and elastic Enskog limits, a hand
// calculation (MFiX GD_99 dimensional form, written out here), parts, MFiX gas switch, derivatives,
// batch == scalar, and typed generic checks over the Garzo-Dufty and GTSH shear viscosities.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ktgf/shear_viscosity/garzo_dufty.hpp"
#include "ktgf/shear_viscosity/gtsh.hpp"
#include "support/closure_checks.hpp"
#include "support/kinetic_checks.hpp"

using namespace ktgf;
using namespace ktgf::shear_viscosity;

namespace {
using test::kin::cs;
using test::kin::state;
}  // namespace

TEST(GarzoDuftyShear, DiluteElasticLimitIsChapmanEnskog) {
  const GarzoDufty mu;
  for (double th : {1e-6, 0.01, 10.0}) {
    auto s = state(1e-9, th, 1.0, 1.0);
    const double ce = 5.0 / 96.0 * 2500 * 5e-4 * std::sqrt(M_PI * th);
    EXPECT_NEAR(mu(s) / ce, 1.0, 1e-7);
  }
}

TEST(GarzoDuftyShear, ElasticLimitIsEnskog_Chapman1970) {
  // e = 1: c* = zeta0* = 0, eta* = (1 + 8/5 phi chi)^2 / chi + 768/(25 pi) phi^2 chi (Enskog, Chapman & Cowling)
  const GarzoDufty mu;
  for (double a : {0.05, 0.3, 0.55}) {
    const double g = cs(a);
    auto s = state(a, 0.2, 1.0, g);
    const double eta0 = 5.0 / 96.0 * 2500 * 5e-4 * std::sqrt(M_PI * 0.2);
    const double enskog = eta0 * (std::pow(1 + 1.6 * a * g, 2) / g + 768.0 / (25 * M_PI) * a * a * g);
    EXPECT_NEAR(mu(s) / enskog, 1.0, 1e-13);
  }
}

TEST(GarzoDuftyShear, HandCalculation_MFiXGD99Form) {
  // alpha_s = 0.3, rho_s = 2500, d = 5e-4, theta = 0.1, e = 0.8, chi = CS(0.3) = 2.4781341
  // c* = 32 (0.2)(1 - 1.28) / (81 - 13.6 + 30 * 0.64 * 0.2) = -1.792 / 71.24 = -0.02515441
  // zeta0* = 5/12 chi (0.36)(1 + 3c*/32) = 0.37084352 ; nu_eta* = chi (1 - 0.01)(1 - c*/64) = 2.45431703
  // gamma* = (4/5)(32/pi)(0.09) chi (1.8)(1 - c*/32) = 3.27394340
  // eta_k* = (1 - 0.4*1.8*(1-2.4)*0.3 chi)/(nu_eta* - zeta0*/2) = 0.77103063
  // eta* = eta_k* (1 + 0.8*0.3*chi*1.8) + 0.6 gamma* = 3.56082655
  // eta0 = 5 m sqrt(theta/pi)/(16 d^2), m = pi/6 d^3 rho_s  -> 0.03649083 Pa s ; mu_s = 0.12993751 Pa s
  const GarzoDufty mu;
  const double m = M_PI / 6 * std::pow(5e-4, 3) * 2500;
  const double eta0 = 5 * m * std::sqrt(0.1 / M_PI) / (16 * 25e-8);
  EXPECT_NEAR(eta0, 0.03649082823, 1e-10);
  EXPECT_NEAR(mu(state(0.3, 0.1, 0.8, cs(0.3))), 0.1299375099645, 1e-12);
  EXPECT_NEAR(kinetic::garzo_dufty::c_star(0.8), -1.792 / 71.24, 1e-15);
}

TEST(GarzoDuftyShear, KineticPlusCollisionalIsTotal) {
  const GarzoDufty mu;
  auto s = state(0.2, 0.5, 0.7, cs(0.2));
  EXPECT_NEAR(mu.kinetic_part(s) + mu.collisional_part(s), mu(s), 1e-15 * mu(s));
  EXPECT_GT(mu.kinetic_part(s), 0.0);
  EXPECT_GT(mu.collisional_part(s), 0.0);
  // dilute: all kinetic
  auto d = state(1e-8, 0.5, 0.7, 1.0);
  EXPECT_LT(mu.collisional_part(d) / mu(d), 1e-6);
}

TEST(GarzoDuftyShear, MFiXGasSwitch) {
  GarzoDufty paper, mfix;
  mfix.mfix_gas_switch = 1.0;
  auto s = state(0.1, 0.01, 0.9, cs(0.1));
  EXPECT_EQ(mfix(s), paper(s));  // beta = 0: no modification
  s.beta = 5000.0;
  // Mu_star = eta0 n m chi theta / (n m chi theta + 2 beta eta0 /(rho_s alpha_s)), by hand:
  const double eta0 = 5.0 / 96.0 * 2500 * 5e-4 * std::sqrt(M_PI * 0.01);
  const double nmct = 2500 * 0.1 * cs(0.1) * 0.01;
  const double mu_star = eta0 * nmct / (nmct + 2 * 5000.0 * eta0 / (2500 * 0.1));
  EXPECT_NEAR(mfix(s) / paper(s), mu_star / eta0, 1e-13);
  EXPECT_LT(mfix(s), paper(s));
}

TEST(GarzoDuftyShear, DerivativesMatchFiniteDifference) {
  const GarzoDufty mu;
  for (double th : {1e-6, 0.1, 100.0})
    EXPECT_TRUE(test::derivative_matches(
        [&](Dual<double> t) { return mu(state<Dual<double>>(0.3, t, 0.8, cs(0.3))); }, th));
  for (double e : {0.1, 0.6, 0.95})
    EXPECT_TRUE(test::derivative_matches(
        [&](Dual<double> ee) { return mu(state<Dual<double>>(0.3, 0.1, ee, cs(0.3))); }, e));
}

// ---- typed generic checks over the Garzo-Dufty-family shear viscosities of this helper ----------
template <class M> class GdGtshShear : public ::testing::Test {};
using Models = ::testing::Types<GarzoDufty, Gtsh>;
TYPED_TEST_SUITE(GdGtshShear, Models);

TYPED_TEST(GdGtshShear, FiniteNonNegativeOverGrid) { test::kin::expect_finite_non_negative_over_grid(TypeParam{}); }

TYPED_TEST(GdGtshShear, BatchIsBitIdenticalToScalar) { test::kin::expect_batch_bit_identical(TypeParam{}, 1.5); }

TYPED_TEST(GdGtshShear, ThetaDerivativeMatchesFiniteDifference) {
  test::kin::expect_theta_derivative_matches(TypeParam{}, 0.25, {1e-5, 0.05, 30.0}, 1e-6);
}

TYPED_TEST(GdGtshShear, FloatAgreesWithDouble) { test::kin::expect_float_agrees(TypeParam{}, 0.0); }
