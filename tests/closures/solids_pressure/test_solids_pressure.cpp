// Solids pressure: ideal-gas limit (where the source has it) and documented non-limits, hand values,
// elasticity modulus d p_s/d alpha_s through g0 (dual vs analytic vs finite difference), d p_s/d theta.
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "ktgf/radial_distribution/carnahan_starling.hpp"
#include "ktgf/radial_distribution/lun.hpp"
#include "ktgf/registry/registry.hpp"
#include "ktgf/solids_pressure/lun.hpp"
#include "ktgf/solids_pressure/ma_ahmadi.hpp"
#include "support/closure_checks.hpp"
#include "support/kinetic_checks.hpp"

using namespace ktgf;
using namespace ktgf::solids_pressure;
using S = kinetic::State<double>;

namespace {
S state(double a = 0.4, double e = 0.9, double g0 = 2.0, double theta = 0.01) {
  return test::kin::hand_state(a, e, g0, theta);
}
}  // namespace

template <class M> class PressureModel : public ::testing::Test {};
using Models = ::testing::Types<Lun, SyamlalRogersOBrien, MaAhmadi, CaoAhmadi>;
TYPED_TEST_SUITE(PressureModel, Models);

TYPED_TEST(PressureModel, FloatAgreesWithDouble) {
  const TypeParam m{};
  const S s = state();
  kinetic::State<float> f{float(s.alpha_s), float(s.rho_s), float(s.d_p), float(s.theta), float(s.e), float(s.g0),
                          float(s.alpha_max), float(s.beta), float(s.rho_g), float(s.mu_g), float(s.slip), float(s.l_char)};
  EXPECT_LT(test::rel_diff(m(f), m(s)), 2e-5);
}

TYPED_TEST(PressureModel, PositiveFiniteAndIncreasingInAlpha) {
  const TypeParam m{};
  const radial_distribution::CarnahanStarling cs;
  for (double e : {0.0, 0.7, 1.0}) {
    double prev = 0;
    for (double a = 0.01; a < 0.62; a += 0.01) {
      const double p = m(state(a, e, cs(radial_distribution::Args<double>{a, 0.64})));
      ASSERT_TRUE(std::isfinite(p));
      ASSERT_GT(p, prev);
      prev = p;
    }
  }
}

TYPED_TEST(PressureModel, LinearInTheta) {
  const TypeParam m{};
  const S s = state();
  EXPECT_LT(test::rel_diff(dp_dtheta(m, s), m(s) / s.theta), 1e-14);
  const double fd = test::central_difference([&](double t) { S x = s; x.theta = t; return m(x); }, s.theta);
  EXPECT_LT(test::rel_diff(dp_dtheta(m, s), fd), 1e-8);
}

TYPED_TEST(PressureModel, ElasticityModulusMatchesFiniteDifference) {
  const TypeParam m{};
  const radial_distribution::Lun rdf;
  for (double a : {0.02, 0.3, 0.6}) {
    const S s = state(a);
    auto f = [&](double x) {
      S y = s;
      y.alpha_s = x;
      y.g0 = rdf(radial_distribution::Args<double>{x, 0.64});
      return m(y);
    };
    EXPECT_LT(test::rel_diff(dp_dalpha(m, rdf, s), test::central_difference(f, a)), 1e-6) << a;
  }
}

TYPED_TEST(PressureModel, BatchIsBitIdenticalToScalar) {
  const TypeParam m{};
  auto a = test::lin_samples(0.0, 0.6, 300);
  std::vector<S> st(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) st[i] = state(a[i], 0.8, 1 + 4 * a[i]);
  std::vector<double> out(st.size());
  batch(m, std::span<const S>(st), std::span<double>(out));
  for (std::size_t i = 0; i < st.size(); ++i) ASSERT_EQ(out[i], m(st[i]));
}

TEST(SolidsPressureDilute, IdealGasLimitAndDocumentedExceptions) {
  const S s = state(1e-9, 0.9, 1.0);
  const double ideal = s.alpha_s * s.rho_s * s.theta;
  EXPECT_NEAR(Lun{}(s) / ideal, 1.0, 1e-8);
  // Syamlal-Rogers-O'Brien (collisional only): ratio 2(1+e) alpha g0 -> 0
  EXPECT_LT(SyamlalRogersOBrien{}(s) / ideal, 1e-8);
  // Ma-Ahmadi / Cao-Ahmadi: 1 + (1+e)(1-e+2 mu)/2 = 1 + 1.9*0.1/2 = 1.095 (mu = 0); = 1 at e = 1
  EXPECT_NEAR(CaoAhmadi{}(s) / ideal, 1.095, 1e-8);
  MaAhmadi ma;
  ma.mu_fric = 0.1;
  EXPECT_NEAR(ma(s) / ideal, 1 + 0.5 * 1.9 * 0.3, 1e-8);
  const S el = state(1e-9, 1.0, 1.0);
  EXPECT_NEAR(CaoAhmadi{}(el) / (el.alpha_s * el.rho_s * el.theta), 1.0, 1e-8);
}

TEST(Lun, HandValue_Lun1984) {
  // 2500 * 0.4 * 0.01 * (1 + 2 * 1.9 * 0.4 * 2) = 10 * 4.04 = 40.4 Pa
  EXPECT_NEAR(Lun{}(state()), 40.4, 1e-12);
  EXPECT_NEAR(Lun{}.kinetic(state()), 10.0, 1e-13);
  // Syamlal-Rogers-O'Brien = Lun collisional part: 2*1.9*2500*0.16*2*0.01 = 30.4 Pa
  EXPECT_NEAR(SyamlalRogersOBrien{}(state()), 30.4, 1e-12);
}

TEST(MaAhmadi, ElasticSmoothLimitEqualsLun) {
  const S s = state(0.35, 1.0, 2.7);
  EXPECT_LT(test::rel_diff(MaAhmadi{}(s), Lun{}(s)), 1e-14);
  // hand value e = 0.9: 10 * (1 + 4*0.4*2 + 0.5*1.9*0.1) = 10 * 4.295 = 42.95
  EXPECT_NEAR(CaoAhmadi{}(state()), 42.95, 1e-12);
}

TEST(Lun, ElasticityModulusAnalytic) {
  // d/da [rho th (a + 2(1+e) a^2 g0(a))] = rho th (1 + 4(1+e) a g0 + 2(1+e) a^2 g0'), CS g0
  const radial_distribution::CarnahanStarling cs;
  const double a = 0.3;
  const radial_distribution::Args<double> ra{a, 0.64};
  const double g0 = cs(ra), g0p = cs.prime(ra);
  const double expect = 2500 * 0.01 * (1 + 4 * 1.9 * a * g0 + 2 * 1.9 * a * a * g0p);
  EXPECT_LT(test::rel_diff(dp_dalpha(Lun{}, cs, state(a)), expect), 1e-13);
}

TEST(SolidsPressureRegistry, EntriesEvaluate) {
  registry::NamedPoint p{{"alpha_s", 0.4}, {"rho_s", 2500}, {"theta", 0.01}, {"e", 0.9}, {"g0", 2.0}};
  EXPECT_NEAR(registry::evaluate_one("solids_pressure/lun", p), 40.4, 1e-12);
  EXPECT_NEAR(registry::evaluate_one("solids_pressure/ma_ahmadi", p, {{"mu_fric", 0.1}}), 10 * (1 + 3.2 + 0.5 * 1.9 * 0.3),
              1e-12);
  p["g0"] = 0.5;  // non-physical g0 < 1
  EXPECT_THROW(registry::evaluate_one("solids_pressure/lun", p), registry::Error);
}
