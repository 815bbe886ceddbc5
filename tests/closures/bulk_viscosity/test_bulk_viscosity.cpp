// Bulk viscosity (Lun et al. 1984): hand value, (3/5) lambda_s = collisional shear viscosity,
// derivatives, batch == scalar, dilute limit (vanishes as alpha_s^2).
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "ktgf/bulk_viscosity/lun.hpp"
#include "ktgf/radial_distribution/carnahan_starling.hpp"
#include "ktgf/registry/registry.hpp"
#include "ktgf/shear_viscosity/collisional.hpp"
#include "support/closure_checks.hpp"
#include "support/kinetic_checks.hpp"

using namespace ktgf;
using namespace ktgf::bulk_viscosity;
using S = kinetic::State<double>;

namespace {
S state(double a = 0.4, double e = 0.9, double g0 = 3.0, double theta = 0.01) {
  return test::kin::hand_state(a, e, g0, theta);
}
}  // namespace

TEST(Lun, HandValue_Lun1984) {
  // 4/3 * 0.16 * 2500 * 5e-4 * 3 * 1.9 * sqrt(0.01/pi) = 4/3*0.16*1.25*5.7*0.0564190 = 0.0857568 Pa s
  EXPECT_NEAR(Lun{}(state()), 4.0 / 3 * 0.16 * 1.25 * 5.7 * std::sqrt(0.01 / 3.141592653589793), 1e-15);
  EXPECT_NEAR(Lun{}(state()), 0.08575681669925898, 1e-12);
}

TEST(Lun, ThreeFifthsIsTheCollisionalShearViscosity) {
  for (double a : {0.01, 0.3, 0.6})
    EXPECT_LT(test::rel_diff(0.6 * Lun{}(state(a)), shear_viscosity::Collisional{}(state(a))), 1e-14);
}

TEST(Lun, DiluteLimitVanishesAndElasticValueFinite) {
  EXPECT_LT(Lun{}(state(1e-8)) / kinetic::dilute_viscosity(state(1e-8)), 1e-12);
  EXPECT_GT(Lun{}(state(0.3, 1.0)), 0.0);
}

TEST(Lun, DerivativesMatchFiniteDifference) {
  const Lun m;
  const radial_distribution::CarnahanStarling cs;
  for (double a : {0.05, 0.3, 0.55}) {
    const S s = state(a);
    auto f = [&](double x) {
      S y = s;
      y.alpha_s = x;
      y.g0 = cs(radial_distribution::Args<double>{x, 0.64});
      return m(y);
    };
    EXPECT_LT(test::rel_diff(kinetic::d_dalpha<radial_distribution::Args>(m, cs, s), test::central_difference(f, a)), 1e-6);
    const double fdt = test::central_difference([&](double t) { S y = s; y.theta = t; return m(y); }, s.theta);
    EXPECT_LT(test::rel_diff(kinetic::d_dtheta(m, s), fdt), 1e-7);
  }
}

TEST(Lun, BatchIsBitIdenticalToScalarAndRegistry) {
  const Lun m;
  auto a = test::lin_samples(0.0, 0.6, 200);
  std::vector<S> st(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) st[i] = state(a[i], 0.8, 1 + 4 * a[i]);
  std::vector<double> out(st.size());
  batch(m, std::span<const S>(st), std::span<double>(out));
  for (std::size_t i = 0; i < st.size(); ++i) ASSERT_EQ(out[i], m(st[i]));
  registry::NamedPoint p{{"alpha_s", 0.4}, {"rho_s", 2500}, {"d_p", 5e-4}, {"theta", 0.01}, {"e", 0.9}, {"g0", 3.0}};
  EXPECT_EQ(registry::evaluate_one("bulk_viscosity/lun", p), m(state()));
}
