// Every solids pressure with g0 from every monodisperse radial distribution, at an exactly empty cell
// (alpha_s = 0) and at 1e-300: p_s = 0 and the elasticity modulus dp_s/dalpha_s (dual number through g0,
// dp_dalpha) is finite and equals its analytic limit. A two-fluid solver needs this slope in every
// freeboard cell (the implicit solids-fraction correction); before alpha_g0 it was NaN with Lun's g0.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "ktgf/radial_distribution/carnahan_starling.hpp"
#include "ktgf/radial_distribution/henderson_2d.hpp"
#include "ktgf/radial_distribution/lebowitz.hpp"
#include "ktgf/radial_distribution/lun.hpp"
#include "ktgf/radial_distribution/lun_savage.hpp"
#include "ktgf/radial_distribution/ma_ahmadi.hpp"
#include "ktgf/radial_distribution/mansoori.hpp"
#include "ktgf/radial_distribution/torquato.hpp"
#include "ktgf/solids_pressure/garzo_dufty.hpp"
#include "ktgf/solids_pressure/lun.hpp"
#include "ktgf/solids_pressure/ma_ahmadi.hpp"
#include "support/kinetic_checks.hpp"

using namespace ktgf;
using namespace ktgf::solids_pressure;

namespace {
namespace rd = radial_distribution;
// every monodisperse radial_distribution entry of the registry
using AllRadial = std::tuple<rd::CarnahanStarling, rd::Lun, rd::Gidaspow, rd::LunSavage, rd::MaAhmadi, rd::Lebowitz,
                             rd::Mansoori, rd::ModifiedLebowitz, rd::ModifiedMansoori, rd::Torquato, rd::Henderson2d,
                             rd::Torquato2d>;
constexpr double e = 0.9, theta = 0.01, rho_s = 2500;

// p_s = rho_s theta alpha [c + k alpha g0] for every model here, so
//   dp_s/dalpha = rho_s theta [c + 2 k alpha g0 + k alpha^2 g0'] -> rho_s theta c  (alpha^2 g0' = O(alpha^(4/3))):
//   Lun, Garzo-Dufty: c = 1;  Syamlal-Rogers-O'Brien: c = 0;  Ma-Ahmadi (mu_fric = 0), Cao-Ahmadi:
//   c = 1 + (1+e)(1-e)/2 = 1 + 1.9 * 0.1 / 2 = 1.095.
template <class M> double c_dilute() {
  if constexpr (std::is_same_v<M, SyamlalRogersOBrien>) return 0.0;
  else if constexpr (std::is_same_v<M, MaAhmadi> || std::is_same_v<M, CaoAhmadi>) return 1.0 + 0.5 * (1 + e) * (1 - e);
  else return 1.0;
}
}  // namespace

template <class M> class PressureEmptyCell : public ::testing::Test {};
using AllPressure = ::testing::Types<Lun, SyamlalRogersOBrien, MaAhmadi, CaoAhmadi, GarzoDufty>;
TYPED_TEST_SUITE(PressureEmptyCell, AllPressure);

TYPED_TEST(PressureEmptyCell, ElasticityModulusIsFiniteAndItsLimitAtExactlyZeroWithEveryG0) {
  const TypeParam m{};
  const double limit = rho_s * theta * c_dilute<TypeParam>();  // 25, 0 or 27.375 Pa
  auto one = [&]<class R>(const R& rdf) {
    const std::string name(R::meta.id);
    for (double a : {0.0, 1e-300}) {
      auto s = test::kin::hand_state(a, e, 1.0, theta);  // rho_s 2500, alpha_max 0.64; g0 recomputed from rdf
      s.g0 = rdf(rd::Args<double>{a, s.alpha_max});
      const double p = m(s), slope = dp_dalpha(m, rdf, s);
      EXPECT_NEAR(p, 0.0, 1e-295) << name << " " << a;
      ASSERT_TRUE(std::isfinite(slope)) << name << " " << a;
      EXPECT_NEAR(slope, limit, 1e-12 * rho_s * theta) << name << " " << a;
    }
    // one-sided difference from the empty cell: (p(h) - 0)/h = rho_s theta (c + k h g0(h)); k g0 < 8 here,
    // so the difference is within 1e-7 rho_s theta of the limit for h = 1e-8
    const double h = 1e-8;
    auto s = test::kin::hand_state(h, e, 1.0, theta);
    s.g0 = rdf(rd::Args<double>{h, s.alpha_max});
    EXPECT_NEAR(m(s) / h, limit, 1e-7 * rho_s * theta) << name;
  };
  std::apply([&](const auto&... r) { (one(r), ...); }, AllRadial{});
}
