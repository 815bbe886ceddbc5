// Every monodisperse radial distribution at an exactly empty cell (alpha_s = 0) and at 1e-300: the value
// is the dilute limit, the dual-number slope is never NaN (finite, or +inf for the cube-root Lun forms,
// whose true one-sided slope is infinite), and the collisional factor alpha_s g0 (alpha_g0) has the
// finite slope g0(0) that the solids pressure needs. A solver evaluates these in every freeboard cell.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ktgf/radial_distribution/carnahan_starling.hpp"
#include "ktgf/radial_distribution/henderson_2d.hpp"
#include "ktgf/radial_distribution/lebowitz.hpp"
#include "ktgf/radial_distribution/lun.hpp"
#include "ktgf/radial_distribution/lun_savage.hpp"
#include "ktgf/radial_distribution/ma_ahmadi.hpp"
#include "ktgf/radial_distribution/mansoori.hpp"
#include "ktgf/radial_distribution/torquato.hpp"

using namespace ktgf;
using namespace ktgf::radial_distribution;

namespace {
constexpr double amax = 0.64;
template <class M> Dual<double> g_dual(const M& m, double a) { return m(Args<Dual<double>>{{a, 1.0}, {amax, 0.0}}); }
template <class M> double g(const M& m, double a) { return m(Args<double>{a, amax}); }
template <class M> constexpr bool cube_root_form = std::is_same_v<M, Lun> || std::is_same_v<M, Gidaspow>;
template <class M> double dilute(const M&) { return std::is_same_v<M, Gidaspow> ? 0.6 : 1.0; }
}  // namespace

template <class M> class RadialEmptyCell : public ::testing::Test {};
// every monodisperse radial_distribution entry of the registry (closures/registry/src/tables/kinetic_theory.cpp)
using AllRadial = ::testing::Types<CarnahanStarling, Lun, Gidaspow, LunSavage, MaAhmadi, Lebowitz, Mansoori,
                                   ModifiedLebowitz, ModifiedMansoori, Torquato, Henderson2d, Torquato2d>;
TYPED_TEST_SUITE(RadialEmptyCell, AllRadial);

TYPED_TEST(RadialEmptyCell, ValueAndDualSlopeAtExactlyZeroAndAt1em300) {
  const TypeParam m{};
  const Dual<double> z = g_dual(m, 0.0), t = g_dual(m, 1e-300);
  EXPECT_EQ(z.v, dilute(m));
  EXPECT_NEAR(t.v, dilute(m), 1e-12 * dilute(m));
  ASSERT_FALSE(std::isnan(z.d));
  ASSERT_TRUE(std::isfinite(t.d));
  if constexpr (cube_root_form<TypeParam>) {
    // g0 = c0 [1 - (a/amax)^(1/3)]^-1, c0 = 1 (Lun) or 3/5 (Gidaspow):
    //   g0' = c0 (1/3) a^(-2/3) amax^(-1/3) / [1 - (a/amax)^(1/3)]^2 -> +inf as a -> 0 (one-sided limit);
    //   at a = 1e-300: (a/amax)^(1/3) = 1.16e-100 (the bracket is 1), a^(-2/3) = 1e200, so
    //   g0' = c0 1e200 0.64^(-1/3) / 3 = c0 * 3.8680e199.
    EXPECT_EQ(z.d, std::numeric_limits<double>::infinity());
    const double hand = dilute(m) * 1e200 * std::pow(amax, -1.0 / 3.0) / 3.0;
    EXPECT_NEAR(t.d / hand, 1.0, 1e-12);
  } else {
    // analytic at 0: the dual slope is finite and matches the one-sided difference (g(h) - g(0)) / h,
    // whose error h g''/2 is < 1e-5 for h = 1e-7 (|g''(0)| < 100 for every model here), and the slope at
    // 1e-300 is the slope at 0 (continuity; differs by O(1e-300)).
    ASSERT_TRUE(std::isfinite(z.d));
    const double h = 1e-7, fd = (g(m, h) - g(m, 0.0)) / h;
    EXPECT_NEAR(z.d, fd, 1e-5);
    EXPECT_NEAR(t.d, z.d, 1e-12 * std::abs(z.d));
    EXPECT_GT(z.d, 0.0);  // g0 increases from the dilute limit
  }
}

TYPED_TEST(RadialEmptyCell, CollisionalFactorAlphaG0HasTheFiniteSlopeG0AtZero) {
  // d(alpha g0)/d alpha = g0 + alpha g0' -> g0(0): alpha g0' = O(alpha^(1/3)) even for the Lun form.
  const TypeParam m{};
  for (double a : {0.0, 1e-300}) {
    const Dual<double> x{a, 1.0};
    const Dual<double> p = alpha_g0(x, m(Args<Dual<double>>{x, {amax, 0.0}}));
    EXPECT_EQ(p.v, a * g(m, a)) << a;
    ASSERT_TRUE(std::isfinite(p.d)) << a;
    EXPECT_NEAR(p.d, dilute(m), 1e-12) << a;
  }
  // the premise of alpha_g0: alpha g0'(alpha) -> 0. Lun at 1e-12: (1/3)(1e-12/0.64)^(1/3) / (1 - 1.16e-4)^2
  // = 3.87e-5; the analytic models ~ 2.5e-12.
  EXPECT_LT(1e-12 * g_dual(m, 1e-12).d, 5e-5);
  // plain scalars: alpha_g0 is the plain product (bit-identical)
  EXPECT_EQ(alpha_g0(0.3, g(m, 0.3)), 0.3 * g(m, 0.3));
}

TEST(RadialEmptyCell, PlainDualProductOfLunIsNaNAtZero) {
  // Why alpha_g0 exists: the product rule alpha' g0 + alpha g0' with alpha = 0, g0' = +inf.
  const Dual<double> x{0.0, 1.0};
  const Dual<double> plain = x * Lun{}(Args<Dual<double>>{x, {amax, 0.0}});
  EXPECT_TRUE(std::isnan(plain.d));
}
