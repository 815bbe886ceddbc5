// Shear viscosity: dilute Chapman-Enskog limits (where the source has one), documented non-limits, hand
// values, OpenFOAM expanded forms as independent transcriptions, drag damping, the Hrenya-Sinclair
// limiter, derivatives (d/dtheta, d/dalpha through g0) vs finite differences, batch == scalar.
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "ktgf/radial_distribution/carnahan_starling.hpp"
#include "ktgf/radial_distribution/lun.hpp"
#include "ktgf/registry/registry.hpp"
#include "ktgf/shear_viscosity/cao_ahmadi.hpp"
#include "ktgf/shear_viscosity/collisional.hpp"
#include "ktgf/shear_viscosity/gidaspow.hpp"
#include "ktgf/shear_viscosity/lun.hpp"
#include "ktgf/shear_viscosity/syamlal_obrien.hpp"
#include "support/closure_checks.hpp"
#include "support/kinetic_checks.hpp"

using namespace ktgf;
using namespace ktgf::shear_viscosity;
using S = kinetic::State<double>;

namespace {
constexpr double PI = 3.141592653589793;
// rho_s = 2500 kg/m3, d = 0.5 mm, theta = 0.01 m2/s2, e = 0.9, g0 = 3, alpha_s = 0.4
S state(double a = 0.4, double e = 0.9, double g0 = 3.0, double theta = 0.01) {
  return test::kin::hand_state(a, e, g0, theta);
}
// mu_dil = 5/96 * 2500 * 5e-4 * sqrt(pi * 0.01) = 0.065104 * 0.17725 = 0.0115394 Pa s
constexpr double mu_dil = 0.011539413091832788;
template <class M> double dilute_ratio(const M& m, double e, double a = 1e-9) {
  return test::kin::dilute_ratio(m, [](const S& s) { return kinetic::dilute_viscosity(s); }, e, a);
}
}  // namespace

template <class M> class ShearModel : public ::testing::Test {};
using Models = ::testing::Types<Collisional, Gidaspow, SyamlalOBrien, Lun, HrenyaSinclair, CaoAhmadi>;
TYPED_TEST_SUITE(ShearModel, Models);

TYPED_TEST(ShearModel, PositiveFiniteOverStateGrid) {
  const TypeParam m{};
  const radial_distribution::CarnahanStarling cs;
  for (double a : {1e-6, 0.01, 0.1, 0.3, 0.5, 0.6})
    for (double e : {0.0, 0.5, 0.9, 1.0})
      for (double th : {1e-6, 1e-2, 1.0}) {
        S s = state(a, e, cs(radial_distribution::Args<double>{a, 0.64}), th);
        s.beta = 1e3;
        const double mu = m(s);
        ASSERT_TRUE(std::isfinite(mu));
        ASSERT_GT(mu, 0.0) << a << " " << e << " " << th;
      }
}

TYPED_TEST(ShearModel, ThetaDerivativeMatchesFiniteDifference) {
  const TypeParam m{};
  for (double th : {1e-4, 0.01, 2.0}) {
    const S s = state(0.3, 0.85, 2.0, th);
    const double fd = test::central_difference([&](double t) { S x = s; x.theta = t; return m(x); }, th);
    EXPECT_LT(test::rel_diff(kinetic::d_dtheta(m, s), fd), 1e-7) << th;
    // sqrt(theta) scaling (no theta elsewhere with beta = 0): d mu/d theta = mu / (2 theta)
    EXPECT_LT(test::rel_diff(kinetic::d_dtheta(m, s), m(s) / (2 * th)), 1e-12);
  }
}

TYPED_TEST(ShearModel, AlphaDerivativeThroughG0MatchesFiniteDifference) {
  const TypeParam m{};
  const radial_distribution::Lun rdf;
  for (double a : {0.05, 0.3, 0.55}) {
    const S s = state(a);
    auto f = [&](double x) { S y = s; y.alpha_s = x; y.g0 = rdf(radial_distribution::Args<double>{x, y.alpha_max}); return m(y); };
    const double fd = test::central_difference(f, a);
    EXPECT_LT(test::rel_diff(kinetic::d_dalpha<radial_distribution::Args>(m, rdf, s), fd), 1e-6) << a;
  }
}

TYPED_TEST(ShearModel, BatchIsBitIdenticalToScalar) {
  const TypeParam m{};
  auto a = test::lin_samples(0.0, 0.6, 300);
  std::vector<S> st(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) st[i] = state(a[i], 0.9, 1.0 + 5 * a[i], 0.01 + a[i]);
  std::vector<double> out(st.size());
  batch(m, std::span<const S>(st), std::span<double>(out));
  for (std::size_t i = 0; i < st.size(); ++i) ASSERT_EQ(out[i], m(st[i]));
}

TYPED_TEST(ShearModel, FloatAgreesWithDouble) {
  const TypeParam m{};
  const S s = state();
  kinetic::State<float> f{0.4f, 2500.f, 5e-4f, 0.01f, 0.9f, 3.f, 0.64f, 0.f, 0.f, 0.f, 0.f, 0.05f};
  EXPECT_LT(test::rel_diff(m(f), m(s)), 1e-5);
}

// ---- dilute limits -------------------------------------------------------------------------
TEST(ShearViscosityDilute, ChapmanEnskogLimitWhereTheSourceHasIt) {
  // Gidaspow: 2 mu_dil/(1+e) -> mu_dil at e = 1; 2/1.8 at e = 0.8
  EXPECT_NEAR(dilute_ratio(Gidaspow{}, 1.0), 1.0, 1e-7);
  EXPECT_NEAR(dilute_ratio(Gidaspow{}, 0.8), 2 / 1.8, 1e-7);
  // Lun with a = 1, e = 1: mu_dil; with the published a = 1.6: (2 + 1.6)/3 = 1.2 mu_dil (documented)
  Lun lun1;
  lun1.alpha_lun = 1.0;
  EXPECT_NEAR(dilute_ratio(lun1, 1.0), 1.0, 1e-7);
  EXPECT_NEAR(dilute_ratio(Lun{}, 1.0), 1.2, 1e-7);
  // e < 1: 1/(eta(2 - eta)), e = 0.8 -> eta = 0.9 -> 1/0.99
  EXPECT_NEAR(dilute_ratio(lun1, 0.8), 1 / 0.99, 1e-7);
}

TEST(ShearViscosityDilute, DocumentedModelsWithoutTheLimit) {
  // Collisional and Syamlal-O'Brien vanish (~ alpha_s^2, ~ alpha_s)
  EXPECT_LT(dilute_ratio(Collisional{}, 1.0), 1e-8);
  EXPECT_LT(dilute_ratio(SyamlalOBrien{}, 1.0), 1e-8);
  // Hrenya-Sinclair at finite L: the streaming part is cut by 1/(1 + lambda/L) -> 0
  EXPECT_LT(dilute_ratio(HrenyaSinclair{}, 1.0), 1e-4);
  // Cao-Ahmadi: 0.0853 sqrt(3/2) / (5 sqrt(pi)/96) = 0.104472 / 0.092318 = 1.1317 (13 % above CE)
  EXPECT_NEAR(dilute_ratio(CaoAhmadi{}, 1.0), 0.0853 * std::sqrt(1.5) / (5 * std::sqrt(PI) / 96), 1e-7);
  EXPECT_NEAR(dilute_ratio(CaoAhmadi{}, 1.0), 1.1317, 1e-4);
}

// ---- hand values ---------------------------------------------------------------------------
TEST(Collisional, HandValue_SeedFormTimesAlpha) {
  // 0.8 * 0.4^2 * 2500 * 5e-4 * 3 * 1.9 * sqrt(0.01/pi) = 0.8*0.16*1.25*5.7*0.0564190 = 0.0514541 Pa s
  const S s = state();
  EXPECT_NEAR(Collisional{}(s), 0.8 * 0.16 * 1.25 * 5.7 * std::sqrt(0.01 / PI), 1e-15);
  EXPECT_NEAR(Collisional{}(s), 0.051454090019555386, 1e-12);
  // seed / Fluent per-volume-fraction form (4/5) alpha rho d g0 (1+e) sqrt(theta/pi) = this / alpha_s
  EXPECT_NEAR(Collisional{}(s) / s.alpha_s, 0.8 * 0.4 * 1.25 * 5.7 * std::sqrt(0.01 / PI), 1e-15);
}

TEST(Gidaspow, HandValueAndOpenFoamExpandedForm_Gidaspow1994) {
  const S s = state();
  // kinetic: 2 * 0.0115394 / (1.9 * 3) * (1 + 0.8*1.9*3*0.4)^2 = 0.00404892 * 2.824^2 = 0.0322900
  const double kin = 2 * mu_dil / 5.7 * std::pow(1 + 0.8 * 1.9 * 3 * 0.4, 2);
  EXPECT_NEAR(Gidaspow{}.kinetic(s), kin, 1e-15);
  EXPECT_NEAR(Gidaspow{}(s), 0.08374410491831058, 1e-12);
  // OpenFOAM Gidaspow (expanded): rho d sqrt(theta) [4/5 a^2 g0 (1+e)/sqrt(pi) + 1/15 sqrt(pi) g0 (1+e) a^2
  //   + 1/6 sqrt(pi) a + 10/96 sqrt(pi)/((1+e) g0)]
  const double sp = std::sqrt(PI), a = 0.4, g0 = 3, e = 0.9;
  const double of = 2500 * 5e-4 * 0.1 *
                    (0.8 * a * a * g0 * (1 + e) / sp + sp / 15 * g0 * (1 + e) * a * a + sp / 6 * a +
                     10.0 / 96 * sp / ((1 + e) * g0));
  EXPECT_LT(test::rel_diff(Gidaspow{}(s), of), 1e-14);
}

TEST(SyamlalOBrien, HandValue_MFIXTheoryGuide1993) {
  const S s = state();
  // 0.4*2500*5e-4*sqrt(0.01 pi)/(6*2.1) * (1 + 0.4*1.9*1.7*0.4*3) = 0.5*0.177245/12.6 * 2.5504 = 0.0179384
  const double kin = 0.4 * 2500 * 5e-4 * std::sqrt(0.01 * PI) / 12.6 * (1 + 0.4 * 1.9 * 1.7 * 1.2);
  EXPECT_NEAR(SyamlalOBrien{}.kinetic(s), kin, 1e-15);
  EXPECT_NEAR(SyamlalOBrien{}(s), 0.0693924483582436, 1e-12);
}

TEST(CaoAhmadi, HandValue_MFiXCoefficient) {
  const S s = state();
  // 0.1045 (= 0.0853 sqrt 1.5) * 2500 * 5e-4 * 0.1 * (1/3 + 1.28 + 12.1824*3*0.16) = ... = 0.0974305
  EXPECT_NEAR(CaoAhmadi{}(s), 0.0853 * std::sqrt(1.5) * 0.125 * (1.0 / 3 + 1.28 + 12.1824 * 0.48), 1e-14);
  EXPECT_NEAR(CaoAhmadi{}(s), 0.09743052417473425, 1e-12);
  // MFiX writes 0.1045 sqrt(theta): within 0.03 %
  EXPECT_NEAR(CaoAhmadi{}(s) / (0.1045 * 0.125 * (1.0 / 3 + 1.28 + 12.1824 * 0.48)), 1.0, 3e-4);
  // gas-turbulence factor: tau_t = tau_p, a/amax = 0.5 -> 1/(1 + 0.125)
  EXPECT_NEAR(CaoAhmadi::turbulence_factor(1.0, 1.0, 0.32, 0.64), 1 / 1.125, 1e-15);
}

TEST(Lun, LunStructureAndMFiXForm) {
  // MFiX gt_pde_lun form, written independently: (2+a)/3 [mu*/(eta(2-eta) g0)(1+1.6 eta eps g0)
  //   (1 + 1.6 eta (3eta-2) eps g0) + 0.6 Mu_b eta], Mu_b = 256 mu eps^2 g0/(5 pi)
  const S s = state();
  const double eta = 0.95, eg = 1.2, f = 3.6 / 3;
  const double mfix = f * (mu_dil / (eta * (2 - eta) * 3) * (1 + 1.6 * eta * eg) * (1 + 1.6 * eta * (3 * eta - 2) * eg) +
                           0.6 * 256 * mu_dil * 0.16 * 3 / (5 * PI) * eta);
  EXPECT_LT(test::rel_diff(Lun{}(s), mfix), 1e-14);
}

TEST(Lun, DragDampingReducesOnlyTheKineticPart_Agrawal2001) {
  S s = state(0.05, 0.9, 1.2);
  const double undamped = Lun{}(s);
  s.beta = 5e3;  // kg m^-3 s^-1
  // mu* = mu/(1 + 2 beta mu/(rho^2 a^2 g0 theta)) = mu / (1 + 2*5e3*0.0115394/(2500^2*0.0025*1.2*0.01))
  const double ratio = 1 / (1 + 2 * 5e3 * mu_dil / (2500.0 * 2500 * 0.0025 * 1.2 * 0.01));
  EXPECT_LT(test::rel_diff(Lun{}.mu_star(s), mu_dil * ratio), 1e-14);
  EXPECT_LT(Lun{}(s), undamped);
  EXPECT_EQ(Lun{}.collisional(s), Lun{}.collisional(state(0.05, 0.9, 1.2)));
  s.beta = 1e12;
  EXPECT_LT(Lun{}.kinetic(s), 1e-6 * Lun{}.kinetic(state(0.05, 0.9, 1.2)));
  // theta = 0 with drag: finite (0)
  s.theta = 0;
  EXPECT_EQ(Lun{}(s), 0.0);
}

TEST(HrenyaSinclair, LimiterAndOpenFoamExpandedForm_HrenyaSinclair1997) {
  S s = state(0.1, 0.9, 1.5);
  // L -> infinity: Lun with a = 1 (no (2+a)/3 factor)
  Lun lun1;
  lun1.alpha_lun = 1.0;
  S big = s;
  big.l_char = 1e12;
  EXPECT_LT(test::rel_diff(HrenyaSinclair{}(big), lun1(big)), 1e-9);
  EXPECT_LT(HrenyaSinclair{}(s), lun1(s));
  // OpenFOAM HrenyaSinclair (expanded), lamda = 1 + d/(6 sqrt2 a)/L:
  const double a = 0.1, e = 0.9, g0 = 1.5, sp = std::sqrt(PI);
  const double lam = 1 + 5e-4 / (6 * std::sqrt(2.0) * a) / 0.05;
  const double of = 2500 * 5e-4 * 0.1 *
                    (0.8 * a * a * g0 * (1 + e) / sp + sp / 15 * g0 * (1 + e) * (3 * e - 1) * a * a / (3 - e) +
                     sp / 6 * a * (0.5 * lam + 0.25 * (3 * e - 1)) / (0.5 * (3 - e) * lam) +
                     10.0 / 96 * sp / ((1 + e) * 0.5 * (3 - e) * g0 * lam));
  EXPECT_LT(test::rel_diff(HrenyaSinclair{}(s), of), 1e-13);
}

TEST(ShearRegistry, HrenyaSinclairNeedsPositiveLength) {
  registry::NamedPoint p{{"alpha_s", 0.1}, {"rho_s", 2500}, {"d_p", 5e-4}, {"theta", 0.01},
                         {"e", 0.9},       {"g0", 1.5},      {"l_char", 0.0}};
  EXPECT_THROW(registry::evaluate_one("shear_viscosity/hrenya_sinclair", p), registry::Error);
  p["l_char"] = 0.05;
  EXPECT_LT(test::rel_diff(registry::evaluate_one("shear_viscosity/hrenya_sinclair", p), HrenyaSinclair{}(state(0.1, 0.9, 1.5))),
            1e-15);
  // Lun: beta optional (default 0), alpha_lun parameter
  registry::NamedPoint q{{"alpha_s", 0.4}, {"rho_s", 2500}, {"d_p", 5e-4}, {"theta", 0.01}, {"e", 0.9}, {"g0", 3.0}};
  EXPECT_EQ(registry::evaluate_one("shear_viscosity/lun", q), Lun{}(state()));
  Lun l1;
  l1.alpha_lun = 1.0;
  EXPECT_EQ(registry::evaluate_one("shear_viscosity/lun", q, {{"alpha_lun", 1.0}}), l1(state()));
}
