// Garzo-Dufty (1999) and GTSH (2012) bulk viscosity: Lun et al. (1984) limit, hand value, gas-free GTSH
// identity, MFiX switch, typed generic checks (finiteness grid, batch == scalar, d/dtheta).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ktgf/bulk_viscosity/garzo_dufty.hpp"
#include "ktgf/bulk_viscosity/gtsh.hpp"
#include "support/closure_checks.hpp"
#include "support/kinetic_checks.hpp"

using namespace ktgf;
using namespace ktgf::bulk_viscosity;

namespace {
using test::kin::cs;
using test::kin::state;
double lun(double a, double th, double e) {  // Lun et al. (1984): (4/3) a^2 rho d g0 (1+e) sqrt(theta/pi)
  return 4.0 / 3.0 * a * a * 2500 * 5e-4 * cs(a) * (1 + e) * std::sqrt(th / M_PI);
}
}  // namespace

TEST(GarzoDuftyBulk, ElasticLimitIsLun1984Enskog) {
  const GarzoDufty lam;
  for (double a : {0.01, 0.3, 0.6}) EXPECT_NEAR(lam(state(a, 0.4, 1.0, cs(a))) / lun(a, 0.4, 1.0), 1.0, 1e-14);
}

TEST(GarzoDuftyBulk, InelasticIsLunTimesSonineFactor) {
  // gamma* = (128/(5 pi)) phi^2 chi (1+e)(1 - c*/32): Lun's value times (1 - c*/32).
  // e = 0.8: c* = -0.0251544 -> factor 1.000786 ; lambda = (4/3)(0.09)(2500)(5e-4)(2.4781341)(1.8)sqrt(0.1/pi) * 1.000786
  const GarzoDufty lam;
  const double c = -1.792 / 71.24;
  EXPECT_NEAR(lam(state(0.3, 0.1, 0.8, cs(0.3))), lun(0.3, 0.1, 0.8) * (1 - c / 32), 1e-14);
  EXPECT_NEAR(lam(state(0.3, 0.1, 0.8, cs(0.3))), 0.1194689061985, 1e-12);  // MFiX-form, by hand (python)
}

TEST(GarzoDuftyBulk, ZeroInTheDiluteLimit) {
  const GarzoDufty lam;
  EXPECT_LT(lam(state(1e-8, 1.0, 0.9, 1.0)), 1e-15);
}

TEST(GarzoDuftyBulk, MFiXGasSwitchScalesLikeShear) {
  GarzoDufty paper, mfix;
  mfix.mfix_gas_switch = 1.0;
  auto s = state(0.1, 0.01, 0.9, cs(0.1));
  s.beta = 5000.0;
  const double eta0 = 5.0 / 96.0 * 2500 * 5e-4 * std::sqrt(M_PI * 0.01);
  const double nmct = 2500 * 0.1 * cs(0.1) * 0.01;
  EXPECT_NEAR(mfix(s) / paper(s), nmct / (nmct + 2 * 5000.0 * eta0 / 250.0), 1e-13);
}

TEST(GtshBulk, GasFreeIsGarzoDuftyExactly) {
  const Gtsh gt;
  const GarzoDufty gd;
  for (double e : {0.0, 0.4, 0.8, 1.0}) {
    auto s = state(0.35, 0.05, e, cs(0.35));
    s.mu_g = 0.0;
    EXPECT_LT(test::rel_diff(gt(s), gd(s)), 1e-14);
    s.mu_g = 1.8e-5;  // no slip: a2 unchanged too
    EXPECT_LT(test::rel_diff(gt(s), gd(s)), 1e-14);
  }
}

TEST(GtshBulk, SlipShiftsA2AndTheBulkViscosity) {
  // e = 0.9 (a2 < 0): slip drives a2 -> 0 from below, so (1 - a2/16) decreases towards 1
  const Gtsh gt;
  auto s = state(0.3, 1e-6, 0.9, cs(0.3));
  const double still = gt(s);
  s.slip = 3.0;
  const double a2 = kinetic::gtsh::a2(s);
  EXPECT_GT(a2, 0.5 * kinetic::garzo_dufty::c_star(0.9));
  EXPECT_LT(a2, 0.0);
  EXPECT_LT(gt(s), still);
  EXPECT_NEAR(gt(s), lun(0.3, 1e-6, 0.9) * (1 - a2 / 16), 1e-14 * still);
}

template <class M> class GdGtshBulk : public ::testing::Test {};
using Models = ::testing::Types<GarzoDufty, Gtsh>;
TYPED_TEST_SUITE(GdGtshBulk, Models);

TYPED_TEST(GdGtshBulk, FiniteNonNegativeOverGrid) { test::kin::expect_finite_non_negative_over_grid(TypeParam{}); }

TYPED_TEST(GdGtshBulk, BatchIsBitIdenticalToScalar) { test::kin::expect_batch_bit_identical(TypeParam{}, 0.7); }

TYPED_TEST(GdGtshBulk, ThetaDerivativeMatchesFiniteDifference) { test::kin::expect_theta_derivative_matches(TypeParam{}, 0.3, {1e-6, 0.02, 50.0}); }

TYPED_TEST(GdGtshBulk, FloatAgreesWithDouble) { test::kin::expect_float_agrees(TypeParam{}, 0.5); }
