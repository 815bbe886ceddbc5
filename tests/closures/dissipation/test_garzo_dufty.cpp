// Garzo-Dufty (1999) and GTSH (2012) collisional dissipation: zero at e = 1, Lun et al. (1984) form with
// the Sonine factor, GTSH gas-free identity, first-order (div u) coefficient, typed generic checks.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ktgf/dissipation/garzo_dufty.hpp"
#include "ktgf/dissipation/gtsh.hpp"
#include "support/closure_checks.hpp"
#include "support/kinetic_checks.hpp"

using namespace ktgf;
using namespace ktgf::dissipation;

namespace {
using test::kin::cs;
using test::kin::state;
double lun(double a, double th, double e) {  // 12 (1-e^2) g0 rho_s a^2 theta^1.5 / (d sqrt(pi))
  return 12 * (1 - e * e) * cs(a) * 2500 * a * a * std::pow(th, 1.5) / (5e-4 * std::sqrt(M_PI));
}
}  // namespace

TEST(GarzoDuftyDissipation, ZeroForElasticSpheres) {
  const GarzoDufty g;
  const Gtsh gt;
  for (double a : {0.0, 0.1, 0.5}) {
    EXPECT_EQ(g(state(a, 0.3, 1.0, cs(a))), 0.0);
    auto s = state(a, 0.3, 1.0, cs(a));
    s.slip = 2.0;
    EXPECT_EQ(gt(s), 0.0);
    EXPECT_EQ(g.first_order_coefficient(state(a, 0.3, 1.0, cs(a))), 0.0);
  }
}

TEST(GarzoDuftyDissipation, HandValue_LunTimesSonineFactor) {
  // alpha_s = 0.3, theta = 0.1, e = 0.8: Lun = 12 * 0.36 * 2.4781341 * 2500 * 0.09 * 0.1^1.5 / (5e-4 sqrt(pi)) = 85828.3 W/m^3
  // times (1 + 3 c*/32) = 1 - 0.0023582 -> 85747.36 W/m^3
  const GarzoDufty g;
  const double c = -1.792 / 71.24;
  EXPECT_NEAR(g(state(0.3, 0.1, 0.8, cs(0.3))), lun(0.3, 0.1, 0.8) * (1 + 3 * c / 32), 1e-9);
  EXPECT_NEAR(g(state(0.3, 0.1, 0.8, cs(0.3))), 85747.3596410179, 1e-8);
}

TEST(GarzoDuftyDissipation, FirstOrderCoefficientIsDominatedByTheCollisionalTerm) {
  // zeta1 = -(1-e)(p*-1) + (5/32)(1-e^2)(...) c_D*: the second term is < 1.5 % of the first for all e
  // (computed: 1.2 % at e = 0, 0.07 % at e = 0.99); C_U < 0: compression (div u < 0) raises the dissipation.
  const GarzoDufty g;
  for (double e : {0.0, 0.3, 0.7, 0.9, 0.99})
    for (double a : {0.05, 0.3, 0.5}) {
      auto s = state(a, 0.2, e, cs(a));
      const double lead = 1.5 * 2500 * a * 0.2 * (-(1 - e) * 2 * (1 + e) * a * cs(a));
      const double cu = g.first_order_coefficient(s);
      EXPECT_LT(cu, 0.0);
      EXPECT_NEAR(cu / lead, 1.0, 0.015) << e << " " << a;
    }
}

TEST(GtshDissipation, GasFreeIsGarzoDuftyExactly) {
  const GarzoDufty gd;
  const Gtsh gt;
  for (double e : {0.0, 0.5, 0.9})
    for (double a : {0.01, 0.3}) {
      auto s = state(a, 0.05, e, cs(a));
      EXPECT_LT(test::rel_diff(gt(s), gd(s)), 1e-14);
    }
}

TEST(GtshDissipation, HandCalculation_MFiXGtshForm) {
  // EDT = 4/3 sqrt(pi)(1-e^2) chi (1 + 0.1875 A2) n d^2 sqrt(theta); gamma_s = 1.5 rop_s EDT theta
  // alpha_s = 0.3, theta = 0.1, e = 0.8, mu_g = 1.8e-5, slip = 0.5: A2 = -0.01257720 -> 85747.35974 W/m^3 (python)
  const Gtsh gt;
  auto s = state(0.3, 0.1, 0.8, cs(0.3));
  s.slip = 0.5;
  EXPECT_NEAR(gt(s), 85747.35974127667, 1e-7);
  // a cold slipping state: a2 -> 0 so the Sonine factor leaves (1 + 3 c*/32) for ~1
  auto c = state(0.3, 1e-7, 0.5, cs(0.3));
  c.slip = 3.0;
  EXPECT_NEAR(gt(c) / lun(0.3, 1e-7, 0.5), 1.0 + 0.1875 * kinetic::gtsh::a2(c), 1e-13);
  EXPECT_LT(std::abs(kinetic::gtsh::a2(c)), 1e-3);
}

template <class M> class GdGtshDissipation : public ::testing::Test {};
using Models = ::testing::Types<GarzoDufty, Gtsh>;
TYPED_TEST_SUITE(GdGtshDissipation, Models);

TYPED_TEST(GdGtshDissipation, FiniteNonNegativeOverGrid) { test::kin::expect_finite_non_negative_over_grid(TypeParam{}); }

TYPED_TEST(GdGtshDissipation, BatchIsBitIdenticalToScalar) { test::kin::expect_batch_bit_identical(TypeParam{}, 0.3); }

TYPED_TEST(GdGtshDissipation, ThetaDerivativeMatchesFiniteDifference) { test::kin::expect_theta_derivative_matches(TypeParam{}, 0.3, {1e-6, 0.02, 50.0}); }

TYPED_TEST(GdGtshDissipation, FloatAgreesWithDouble) { test::kin::expect_float_agrees(TypeParam{}, 0.5); }
