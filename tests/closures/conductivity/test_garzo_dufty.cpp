// Garzo-Dufty (1999) conductivity and Dufour-type coefficient; typed generic checks over the
// Garzo-Dufty and GTSH conductivities.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ktgf/conductivity/garzo_dufty.hpp"
#include "ktgf/conductivity/gtsh.hpp"
#include "support/closure_checks.hpp"
#include "support/kinetic_checks.hpp"

using namespace ktgf;
using namespace ktgf::conductivity;

namespace {
using test::kin::cs;
using test::kin::state;
double eta0(double th) { return 5.0 / 96.0 * 2500 * 5e-4 * std::sqrt(M_PI * th); }
}  // namespace

TEST(GarzoDuftyConductivity, DiluteElasticLimitIsChapmanEnskog) {
  // (75/384) rho_s d sqrt(pi theta) for grad theta = (15/4) x the dilute viscosity
  const GarzoDufty k;
  for (double th : {1e-6, 0.05, 20.0})
    EXPECT_NEAR(k(state(1e-9, th, 1.0, 1.0)) / (75.0 / 384.0 * 2500 * 5e-4 * std::sqrt(M_PI * th)), 1.0, 1e-7);
}

TEST(GarzoDuftyConductivity, ElasticLimitIsEnskog_Chapman1970) {
  // e = 1: kappa/kappa0 = (1 + 12/5 phi chi)^2 / chi + 512/(25 pi) phi^2 chi  (Enskog)
  const GarzoDufty k;
  for (double a : {0.05, 0.3, 0.55}) {
    const double g = cs(a);
    const double ref = 3.75 * eta0(0.2) * (std::pow(1 + 2.4 * a * g, 2) / g + 512.0 / (25 * M_PI) * a * a * g);
    EXPECT_NEAR(k(state(a, 0.2, 1.0, g)) / ref, 1.0, 1e-13);
  }
}

TEST(GarzoDuftyConductivity, HandCalculation_MFiXGD99Form) {
  // alpha_s = 0.3, theta = 0.1, e = 0.8, chi = 2.4781341: c* = -0.0251544, p* = 3.6763848,
  // zeta0* = 0.3708435, nu_kappa* = chi/3 * 1.8 * (1 + 0.4125 + 13.6/1024 c*) = 2.1021436,
  // kappa_k* = (2/3)(1 + 4.6763848 c*/2 + 0.6*0.3*chi*3.24*(0.6 + (0.9 - 0.9259259) c*)) / (nu_kappa* - 2 zeta0*)
  // kappa* = 3.6159900 ; kappa0 = (15/4) eta0 = 0.1368406 -> kappa_s = 0.4948143 kg/(m s)
  const GarzoDufty k;
  EXPECT_NEAR(k(state(0.3, 0.1, 0.8, cs(0.3))), 0.4948142670812, 1e-12);
  EXPECT_NEAR(kinetic::garzo_dufty::kappa_star(0.3, cs(0.3), 0.8), 3.61599003408823, 1e-12);
}

TEST(GarzoDuftyConductivity, MFiXGasSwitch) {
  GarzoDufty paper, mfix;
  mfix.mfix_gas_switch = 1.0;
  auto s = state(0.1, 0.01, 0.9, cs(0.1));
  s.beta = 5000.0;
  const double k0 = 3.75 * eta0(0.01), nmct = 2500 * 0.1 * cs(0.1) * 0.01;
  EXPECT_NEAR(mfix(s) / paper(s), nmct / (nmct + 1.2 * 5000.0 * k0 / 250.0), 1e-13);
}

TEST(GarzoDuftyDufour, VanishesForElasticSpheres) {
  const GarzoDuftyDufour mu;
  for (double a : {1e-4, 0.2, 0.5}) EXPECT_EQ(mu(state(a, 0.3, 1.0, cs(a))), 0.0);
}

TEST(GarzoDuftyDufour, DiluteLimitIsBreyDuftyKimSantos1998) {
  // alpha_s -> 0, chi -> 1: mu* -> 2 (zeta0* kappa_k* + c*/3)/(2 nu_kappa* - 3 zeta0*), the dilute form
  // (Brey, Dufty, Kim & Santos 1998, d = 3), with kappa_k* = (2/3)(1 + c*)/(nu_kappa* - 2 zeta0*) there.
  const GarzoDuftyDufour mu;
  for (double e : {0.3, 0.7, 0.95}) {
    namespace gd = kinetic::garzo_dufty;
    const double c = gd::c_star(e), z = gd::zeta0_star(1.0, e, c), nk = gd::nu_kappa_star(1.0, e, c);
    const double kk = 2.0 / 3.0 * (1 + c) / (nk - 2 * z);
    const double mstar = 2 * (z * kk + c / 3) / (2 * nk - 3 * z);
    const double a = 1e-9;
    auto s = state(a, 0.1, e, 1.0);
    EXPECT_NEAR(mu.with_dg0(s, 0.0) * a / (0.1 * 3.75 * eta0(0.1) * mstar), 1.0, 1e-7) << e;
  }
}

TEST(GarzoDuftyDufour, HandValue) {
  // alpha_s = 0.3, e = 0.8, theta = 0.1, CS chi = 2.4781341, dchi/dphi = 2.2/0.2401 = 9.1628488:
  // mu_phi = theta (15/4) eta0 mu* / alpha_s = 0.0281855 W/m (MFiX Kphi_s layout, dln chi form), by hand (python)
  const GarzoDuftyDufour mu;
  EXPECT_NEAR(kinetic::garzo_dufty::carnahan_starling_dg0(0.3), 2.2 / 0.2401, 1e-13);
  EXPECT_NEAR(mu(state(0.3, 0.1, 0.8, cs(0.3))), 0.028185515248337, 1e-13);
  // explicit derivative: with_dg0 with the CS value is the registry form
  EXPECT_NEAR(mu.with_dg0(state(0.3, 0.1, 0.8, cs(0.3)), 2.2 / 0.2401), mu(state(0.3, 0.1, 0.8, cs(0.3))), 1e-16);
}

TEST(GarzoDuftyDufour, FiniteOverGridAndDerivative) {
  const GarzoDuftyDufour mu;
  for (double a : {1e-6, 0.05, 0.2, 0.4, 0.6})
    for (double th : {1e-8, 1.0, 1e3})
      for (double e : {0.0, 0.5, 1.0}) EXPECT_TRUE(std::isfinite(mu(state(a, th, e, cs(a)))));
  for (double th : {1e-5, 0.5})
    EXPECT_TRUE(test::derivative_matches(
        [&](Dual<double> t) { return mu(state<Dual<double>>(0.3, t, 0.7, cs(0.3))); }, th));
  for (double e : {0.2, 0.9})
    EXPECT_TRUE(test::derivative_matches(
        [&](Dual<double> ee) { return mu(state<Dual<double>>(0.3, 0.1, ee, cs(0.3))); }, e));
}

template <class M> class GdGtshConductivity : public ::testing::Test {};
using Models = ::testing::Types<GarzoDufty, Gtsh>;
TYPED_TEST_SUITE(GdGtshConductivity, Models);

TYPED_TEST(GdGtshConductivity, FiniteNonNegativeOverGrid) { test::kin::expect_finite_non_negative_over_grid(TypeParam{}); }

TYPED_TEST(GdGtshConductivity, BatchIsBitIdenticalToScalar) { test::kin::expect_batch_bit_identical(TypeParam{}, 0.4); }

TYPED_TEST(GdGtshConductivity, ThetaDerivativeMatchesFiniteDifference) { test::kin::expect_theta_derivative_matches(TypeParam{}, 0.3, {1e-6, 0.02, 50.0}); }

#include "ktgf/registry/registry.hpp"

TEST(GarzoDuftyRegistry, DufourEntryHasItsOwnQuantityAndTheSwitchParameterResolves) {
  const auto& d = registry::get("conductivity/garzo_dufty_dufour");
  EXPECT_EQ(d.output, "mu_phi");
  EXPECT_EQ(d.unit, "W m^-1");
  EXPECT_EQ(d.sign, 0);
  registry::NamedPoint pt{{"alpha_s", 0.3}, {"rho_s", 2500}, {"d_p", 5e-4}, {"theta", 0.1}, {"e", 0.8}, {"g0", cs(0.3)}};
  EXPECT_NEAR(registry::evaluate_one("conductivity/garzo_dufty_dufour", pt), 0.028185515248337, 1e-13);
  EXPECT_NEAR(registry::evaluate_one("conductivity/garzo_dufty", pt), 0.4948142670812, 1e-12);
  pt["beta"] = 5000.0;
  EXPECT_LT(registry::evaluate_one("conductivity/garzo_dufty", pt, {{"mfix_gas_switch", 1.0}}), 0.4948142670812);
  EXPECT_THROW(registry::evaluate_one("conductivity/garzo_dufty", pt, {{"mfix_gas_switch", 2.0}}), registry::Error);
}

TYPED_TEST(GdGtshConductivity, FloatAgreesWithDouble) { test::kin::expect_float_agrees(TypeParam{}, 0.5); }

TEST(GarzoDuftyDufour, FloatAgreesWithDouble) {
  const GarzoDuftyDufour mu;
  EXPECT_LT(test::rel_diff(mu(state<float>(0.3f, 0.1f, 0.8f, float(cs(0.3)))), mu(state(0.3, 0.1, 0.8, cs(0.3)))), 1e-4);
}
