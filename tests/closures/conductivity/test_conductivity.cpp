// Granular conductivity: dilute Chapman-Enskog limits where the source has one, documented
// non-limits, hand values, MFiX / OpenFOAM forms written independently, derivatives, batch == scalar.
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "ktgf/conductivity/cao_ahmadi.hpp"
#include "ktgf/conductivity/gidaspow.hpp"
#include "ktgf/conductivity/lun.hpp"
#include "ktgf/conductivity/syamlal_obrien.hpp"
#include "ktgf/radial_distribution/carnahan_starling.hpp"
#include "ktgf/registry/registry.hpp"
#include "support/closure_checks.hpp"
#include "support/kinetic_checks.hpp"

using namespace ktgf;
using namespace ktgf::conductivity;
using S = kinetic::State<double>;

namespace {
constexpr double PI = 3.141592653589793;
S state(double a = 0.4, double e = 0.9, double g0 = 3.0, double theta = 0.01) {
  return test::kin::hand_state(a, e, g0, theta);
}
// kappa_dil = 75/384 * 2500 * 5e-4 * sqrt(0.01 pi) = 0.1953125 * 1.25 * 0.1772454 = 0.0432728
constexpr double kappa_dil = 0.04327279909437295;
template <class M> double dilute_ratio(const M& m, double e, double a = 1e-9) {
  return test::kin::dilute_ratio(m, [](const S& s) { return kinetic::dilute_conductivity(s); }, e, a);
}
}  // namespace

template <class M> class CondModel : public ::testing::Test {};
using Models = ::testing::Types<Gidaspow, SyamlalOBrien, Lun, HrenyaSinclair, CaoAhmadi>;
TYPED_TEST_SUITE(CondModel, Models);

TYPED_TEST(CondModel, FloatAgreesWithDouble) {
  const TypeParam m{};
  const S s = state();
  kinetic::State<float> f{float(s.alpha_s), float(s.rho_s), float(s.d_p), float(s.theta), float(s.e), float(s.g0),
                          float(s.alpha_max), float(s.beta), float(s.rho_g), float(s.mu_g), float(s.slip), float(s.l_char)};
  EXPECT_LT(test::rel_diff(m(f), m(s)), 2e-5);
}

TYPED_TEST(CondModel, PositiveFiniteOverStateGrid) {
  const TypeParam m{};
  const radial_distribution::CarnahanStarling cs;
  for (double a : {1e-6, 0.01, 0.1, 0.3, 0.5, 0.6})
    for (double e : {0.0, 0.5, 0.9, 1.0})
      for (double th : {1e-6, 1e-2, 1.0}) {
        S s = state(a, e, cs(radial_distribution::Args<double>{a, 0.64}), th);
        s.beta = 1e3;
        const double k = m(s);
        ASSERT_TRUE(std::isfinite(k));
        ASSERT_GT(k, 0.0) << a << " " << e << " " << th;
      }
}

TYPED_TEST(CondModel, ThetaDerivativeMatchesFiniteDifference) {
  const TypeParam m{};
  for (double th : {1e-4, 0.01, 2.0}) {
    const S s = state(0.3, 0.85, 2.0, th);
    const double fd = test::central_difference([&](double t) { S x = s; x.theta = t; return m(x); }, th);
    EXPECT_LT(test::rel_diff(kinetic::d_dtheta(m, s), fd), 1e-7) << th;
  }
}

TYPED_TEST(CondModel, AlphaDerivativeThroughG0MatchesFiniteDifference) {
  const TypeParam m{};
  const radial_distribution::CarnahanStarling rdf;
  for (double a : {0.05, 0.3, 0.55}) {
    const S s = state(a);
    auto f = [&](double x) {
      S y = s;
      y.alpha_s = x;
      y.g0 = rdf(radial_distribution::Args<double>{x, y.alpha_max});
      return m(y);
    };
    EXPECT_LT(test::rel_diff(kinetic::d_dalpha<radial_distribution::Args>(m, rdf, s), test::central_difference(f, a)),
              1e-6);
  }
}

TYPED_TEST(CondModel, BatchIsBitIdenticalToScalar) {
  const TypeParam m{};
  auto a = test::lin_samples(0.0, 0.6, 300);
  std::vector<S> st(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) st[i] = state(a[i], 0.9, 1.0 + 5 * a[i], 0.01 + a[i]);
  std::vector<double> out(st.size());
  batch(m, std::span<const S>(st), std::span<double>(out));
  for (std::size_t i = 0; i < st.size(); ++i) ASSERT_EQ(out[i], m(st[i]));
}

TEST(ConductivityDilute, ChapmanEnskogLimitWhereTheSourceHasIt) {
  EXPECT_NEAR(dilute_ratio(Gidaspow{}, 1.0), 1.0, 1e-7);
  EXPECT_NEAR(dilute_ratio(Gidaspow{}, 0.8), 2 / 1.8, 1e-7);
  EXPECT_NEAR(dilute_ratio(Lun{}, 1.0), 1.0, 1e-7);
  // Lun, e = 0.8: 8/(eta(41 - 33 eta)) with eta = 0.9: 8/(0.9*11.3) = 0.786627
  EXPECT_NEAR(dilute_ratio(Lun{}, 0.8), 8 / (0.9 * 11.3), 1e-7);
  S big = state(1e-9, 1.0, 1.0);
  big.l_char = 1e15;
  EXPECT_NEAR(HrenyaSinclair{}(big) / kinetic::dilute_conductivity(big), 1.0, 1e-6);
}

TEST(ConductivityDilute, DocumentedModelsWithoutTheLimit) {
  EXPECT_LT(dilute_ratio(SyamlalOBrien{}, 1.0), 1e-8);
  EXPECT_LT(dilute_ratio(HrenyaSinclair{}, 1.0), 1e-4);
  // Cao-Ahmadi, e = 1: 1.5^1.5 * 0.0711 * 2 / (75 sqrt(pi)/384) = 0.26122/0.34618 = 0.7546
  EXPECT_NEAR(dilute_ratio(CaoAhmadi{}, 1.0), std::pow(1.5, 1.5) * 0.0711 * 2 / (75 * std::sqrt(PI) / 384), 1e-7);
  EXPECT_NEAR(dilute_ratio(CaoAhmadi{}, 1.0), 0.7546, 1e-4);
}

TEST(Gidaspow, HandValue_Gidaspow1994) {
  const S s = state();
  // 150 rho d sqrt(pi th)/(384 (1+e) g0) [1 + 6/5 (1+e) g0 a]^2 + 2 a^2 rho d g0 (1+e) sqrt(th/pi)
  // = 2*0.0432728/5.7 * (1 + 2.736)^2 + 2*0.16*1.25*5.7*0.0564190 = 0.211926 + 0.128635 = 0.340561
  const double v = 150 * 1.25 * std::sqrt(0.01 * PI) / (384 * 5.7) * std::pow(1 + 1.2 * 5.7 * 0.4, 2) +
                   2 * 0.16 * 1.25 * 5.7 * std::sqrt(0.01 / PI);
  EXPECT_LT(test::rel_diff(Gidaspow{}(s), v), 1e-14);
  EXPECT_NEAR(Gidaspow{}(s), 0.3405610407781281, 1e-12);
}

TEST(SyamlalOBrien, HandValue_MFIXTheoryGuide1993) {
  const S s = state();
  // eta = 0.95, 41 - 33 eta = 9.65: 15*0.4*1.25*0.177245/(4*9.65) * (1 + 2.4*0.9025*0.8*1.2 + 16/(15 pi)*9.65*0.95*1.2)
  const double v = 15 * 0.5 * std::sqrt(0.01 * PI) / (4 * 9.65) *
                   (1 + 2.4 * 0.9025 * 0.8 * 1.2 + 16 / (15 * PI) * 9.65 * 0.95 * 1.2);
  EXPECT_LT(test::rel_diff(SyamlalOBrien{}(s), v), 1e-14);
  EXPECT_NEAR(SyamlalOBrien{}(s), 0.2346849042650363, 1e-12);
}

TEST(Lun, MFiXFormAndCollisionalTermEqualsGidaspowCollisional) {
  const S s = state();
  // MFiX gt_pde_lun: Kth = 75 rho d sqrt(pi th)/(48 eta (41 - 33 eta));
  // Kth/g0 (1 + 12/5 eta eps g0)(1 + 12/5 eta^2 (4 eta - 3) eps g0) + 64/(25 pi)(41-33eta)(eta eps)^2 g0 Kth
  const double eta = 0.95, kth = 75 * 1.25 * std::sqrt(0.01 * PI) / (48 * eta * 9.65);
  const double v = kth / 3 * (1 + 2.4 * eta * 1.2) * (1 + 2.4 * eta * eta * (4 * eta - 3) * 1.2) +
                   64 / (25 * PI) * 9.65 * std::pow(eta * 0.4, 2) * 3 * kth;
  EXPECT_LT(test::rel_diff(Lun{}(s), v), 1e-14);
  EXPECT_NEAR(Lun{}(s), 0.27344575193175696, 1e-12);
  EXPECT_LT(test::rel_diff(64 / (25 * PI) * 9.65 * std::pow(eta * 0.4, 2) * 3 * kth, Gidaspow{}.collisional(s)), 1e-14);
}

TEST(Lun, DragDampingFactorSixFifths_Agrawal2001) {
  S s = state(0.05, 0.9, 1.2);
  s.beta = 5e3;
  const double kl = conductivity::detail::kappa_lun(s);
  const double x = 2500.0 * 2500 * 0.0025 * 1.2 * 0.01;
  EXPECT_LT(test::rel_diff(Lun{}.kappa_star(s), kl * x / (x + 1.2 * 5e3 * kl)), 1e-14);
  EXPECT_LT(Lun{}(s), Lun{}(state(0.05, 0.9, 1.2)));
}

TEST(CaoAhmadi, HandValue_MFiXCoefficient) {
  const S s = state();
  // MFiX: 0.1306 rho d (1 + e^2)(1/g0 + 4.8 a + 12.1184 a^2 g0) sqrt(theta) = 0.238459 (0.1306 rounds 0.130624)
  const double mfix = 0.1306 * 1.25 * 1.81 * (1.0 / 3 + 1.92 + 12.1184 * 0.48) * 0.1;
  EXPECT_NEAR(CaoAhmadi{}(s) / mfix, 1.0, 2e-4);
}

TEST(HrenyaSinclair, TendsToLunAndDocumentedDifferenceFromOpenFoam) {
  S s = state(0.1, 0.9, 1.5);
  S big = s;
  big.l_char = 1e12;
  EXPECT_LT(test::rel_diff(HrenyaSinclair{}(big), Lun{}(big)), 1e-9);
  EXPECT_LT(HrenyaSinclair{}(s), Lun{}(s));
  // OpenFOAM HrenyaSinclair conductivity (expanded, lamda = 1 + d/(6 sqrt2 a)/L): equal at L -> inf,
  // different share limited at finite L (documented in meta). Size here (a = 0.1, L = 5 cm): a few %.
  auto of = [](const S& x) {
    const double a = x.alpha_s, e = x.e, g0 = x.g0, sp = std::sqrt(PI), c = 49.0 / 16 - 33 * e / 16;
    const double lam = 1 + x.d_p / (6 * std::sqrt(2.0) * a) / x.l_char;
    return x.rho_s * x.d_p * std::sqrt(x.theta) *
           (2 * a * a * g0 * (1 + e) / sp + 9.0 / 8 * sp * g0 * 0.25 * (1 + e) * (1 + e) * (2 * e - 1) * a * a / c +
            15.0 / 16 * sp * a * (0.5 * e * e + 0.25 * e - 0.75 + lam) / (c * lam) +
            25.0 / 64 * sp / ((1 + e) * c * lam * g0));
  };
  EXPECT_LT(test::rel_diff(HrenyaSinclair{}(big), of(big)), 1e-9);
  const double diff = test::rel_diff(HrenyaSinclair{}(s), of(s));
  EXPECT_GT(diff, 1e-3);
  EXPECT_LT(diff, 0.1);
}

TEST(ConductivityRegistry, EntriesEvaluate) {
  registry::NamedPoint p{{"alpha_s", 0.4}, {"rho_s", 2500}, {"d_p", 5e-4}, {"theta", 0.01}, {"e", 0.9}, {"g0", 3.0}};
  EXPECT_EQ(registry::evaluate_one("conductivity/gidaspow", p), Gidaspow{}(state()));
  EXPECT_EQ(registry::evaluate_one("conductivity/lun", p), Lun{}(state()));
  EXPECT_THROW(registry::evaluate_one("conductivity/hrenya_sinclair", p), registry::Error);  // l_char missing
}
