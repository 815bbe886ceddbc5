// Collisional dissipation (Jenkins & Savage 1983): hand value, e -> 1 gives zero, theta^(3/2) scaling,
// derivatives, batch == scalar, registry.
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "ktgf/dissipation/lun.hpp"
#include "ktgf/radial_distribution/carnahan_starling.hpp"
#include "ktgf/registry/registry.hpp"
#include "support/closure_checks.hpp"
#include "support/kinetic_checks.hpp"

using namespace ktgf;
using namespace ktgf::dissipation;
using S = kinetic::State<double>;

namespace {
S state(double a = 0.4, double e = 0.9, double g0 = 3.0, double theta = 0.01) {
  return test::kin::hand_state(a, e, g0, theta);
}
}  // namespace

TEST(Lun, HandValue_JenkinsSavage1983) {
  // 12 * (1 - 0.81) * 3 * 2500 * 0.16 * 0.001 / (5e-4 * sqrt(pi)) = 2.736 / 8.8623e-4 = 3087.245 W/m3
  EXPECT_NEAR(Lun{}(state()), 12 * 0.19 * 3 * 2500 * 0.16 * 0.001 / (5e-4 * std::sqrt(3.141592653589793)), 1e-9);
  EXPECT_NEAR(Lun{}(state()), 3087.2454011733225, 1e-8);
  // MFiX form 48/sqrt(pi) eta (1 - eta) rho eps^2 g0 theta^1.5/d, eta = 0.95
  EXPECT_LT(test::rel_diff(Lun{}(state()), 48 / std::sqrt(3.141592653589793) * 0.95 * 0.05 * 2500 * 0.16 * 3 * 0.001 / 5e-4),
            1e-14);
}

TEST(Lun, ElasticCollisionsDissipateNothing) {
  for (double a : {0.01, 0.3, 0.6}) EXPECT_EQ(Lun{}(state(a, 1.0)), 0.0);
  EXPECT_GT(Lun{}(state(0.3, 0.999)), 0.0);
}

TEST(Lun, NonNegativeAndThreeHalvesScaling) {
  for (double e : {0.0, 0.5, 0.99})
    for (double th : {0.0, 1e-4, 1.0}) EXPECT_GE(Lun{}(state(0.3, e, 2.0, th)), 0.0);
  const S s = state();
  EXPECT_LT(test::rel_diff(kinetic::d_dtheta(Lun{}, s), 1.5 * Lun{}(s) / s.theta), 1e-14);
  const double fdt = test::central_difference([&](double t) { S y = s; y.theta = t; return Lun{}(y); }, s.theta);
  EXPECT_LT(test::rel_diff(kinetic::d_dtheta(Lun{}, s), fdt), 1e-7);
  const radial_distribution::CarnahanStarling cs;
  auto f = [&](double x) { S y = s; y.alpha_s = x; y.g0 = cs(radial_distribution::Args<double>{x, 0.64}); return Lun{}(y); };
  EXPECT_LT(test::rel_diff(kinetic::d_dalpha<radial_distribution::Args>(Lun{}, cs, s), test::central_difference(f, 0.4)),
            1e-6);
}

TEST(Lun, BatchIsBitIdenticalToScalarAndRegistry) {
  auto a = test::lin_samples(0.0, 0.6, 200);
  std::vector<S> st(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) st[i] = state(a[i], 0.8, 1 + 4 * a[i]);
  std::vector<double> out(st.size());
  batch(Lun{}, std::span<const S>(st), std::span<double>(out));
  for (std::size_t i = 0; i < st.size(); ++i) ASSERT_EQ(out[i], Lun{}(st[i]));
  registry::NamedPoint p{{"alpha_s", 0.4}, {"rho_s", 2500}, {"d_p", 5e-4}, {"theta", 0.01}, {"e", 0.9}, {"g0", 3.0}};
  EXPECT_EQ(registry::evaluate_one("dissipation/lun", p), Lun{}(state()));
}
