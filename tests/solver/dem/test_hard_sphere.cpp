// Event-driven hard spheres (solver/dem/hard_sphere): two-particle collision time and outcome
// (hand calculation and the catalogue's Walton operator), momentum and energy books, the event
// queue against a brute-force search, free flight under gravity, the TC model, Haff's law.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <numbers>

#include "ktgf/collision/collision.hpp"
#include "ktgf/harness/run.hpp"
#include "ktgf/solver/dem/hard_sphere.hpp"

using namespace ktgf;
using namespace ktgf::solver;
using namespace ktgf::solver::dem;

namespace {

/// Two equal particles (R = 0.5, rho = 1) in a closed box [0, 10]^D with no walls: A at (2, 5, 5)
/// moving +x at 1, B at (2 + dx, 5 + b, 5) moving -x at 1.
template <int D>
HardSphere<D> pair_setup(double dx, double b, collision::Walton<double> w) {
  HardSphere<D> hs;
  for (int k = 0; k < D; ++k) {
    hs.dom.lo[k] = 0;
    hs.dom.hi[k] = 10;
  }
  Vec<D> xa{}, xb{}, va{}, vb{};
  xa.fill(5);
  xb.fill(5);
  xa[0] = 2;
  xb[0] = 2 + dx;
  xb[1] = 5 + b;
  va[0] = 1;
  vb[0] = -1;
  hs.p.add(xa, va, 0.5, 1.0);
  hs.p.add(xb, vb, 0.5, 1.0);
  hs.walton = w;
  return hs;
}

template <class H>
void run_until_collisions(H& hs, std::uint64_t n) {
  while (hs.stats.collisions < n)
    if (!hs.process_next()) break;
}

/// N particles on a jittered simple-cubic (square) lattice in a periodic box at solids fraction
/// alpha, Gaussian velocities (variance theta per component), zero total momentum.
template <int D>
HardSphere<D> gas(std::size_t n, double alpha, double theta, std::uint64_t seed, double radius = 0.5) {
  HardSphere<D> hs;
  const double vol = double(n) * Particles<D>::measure(radius) / alpha;
  const double l = std::pow(vol, 1.0 / D);
  const auto side = std::size_t(std::ceil(std::pow(double(n), 1.0 / D) - 1e-9));
  const double a = l / double(side);
  for (int k = 0; k < D; ++k) {
    hs.dom.lo[k] = 0;
    hs.dom.hi[k] = l;
    hs.dom.periodic[k] = true;
  }
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, std::sqrt(theta));
  std::uniform_real_distribution<double> jit(-0.5, 0.5);
  const double room = std::max(0.0, a - 2 * radius) * 0.9;
  for (std::size_t q = 0; q < n; ++q) {
    Vec<D> x, v;
    std::size_t rest = q;
    for (int k = 0; k < D; ++k) {
      x[k] = (double(rest % side) + 0.5) * a + room * jit(rng);
      rest /= side;
      v[k] = g(rng);
    }
    hs.p.add(x, v, radius, 1.0);
  }
  Vec<D> mom{};
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < D; ++k) mom[k] += hs.p.v[k][i];
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < D; ++k) hs.p.v[k][i] -= mom[k] / double(n);
  return hs;
}

}  // namespace

// ---- two-particle collisions ----------------------------------------------------------------

// Oblique impact, hand calculation: contact distance s = 1, impact parameter b = 0.6, gap along x
// dx = 3.8, closing speed 2: contact when (3.8 - 2t)^2 + 0.36 = 1, t = (3.8 - 0.8)/2 = 1.5; normal
// n = (0.8, 0.6); g_n = 2 * 0.8 = 1.6; equal masses m: dv_A = -(1 + e)/2 g_n n; e = 0.8:
// dv_A = -0.9 * 1.6 * (0.8, 0.6) = (-1.152, -0.864), v_A' = (-0.152, -0.864), v_B' = -v_A'.
// Energy lost: (1 - e^2)/4 m g_n^2 = 0.36/4 * m * 2.56 = 0.2304 m.
TEST(HardSphere, ObliqueCollisionTimeVelocitiesAndEnergyLoss_HandCalculation3D) {
  auto hs = pair_setup<3>(3.8, 0.6, {0.8, 0.0, -1.0});
  hs.init();
  run_until_collisions(hs, 1);
  ASSERT_EQ(hs.stats.collisions, 1u);
  EXPECT_NEAR(hs.time, 1.5, 1e-13);
  hs.synchronize();
  EXPECT_NEAR(hs.p.v[0][0], -0.152, 1e-14);
  EXPECT_NEAR(hs.p.v[1][0], -0.864, 1e-14);
  EXPECT_NEAR(hs.p.v[2][0], 0.0, 1e-15);
  EXPECT_NEAR(hs.p.v[0][1], 0.152, 1e-14);
  EXPECT_NEAR(hs.p.v[1][1], 0.864, 1e-14);
  const double m = hs.p.m[0];
  EXPECT_NEAR(hs.stats.dissipated, 0.2304 * m, 1e-14 * m);
  // they separate: no second collision ever
  hs.advance_to(100.0);
  EXPECT_EQ(hs.stats.collisions, 1u);
}

TEST(HardSphere, ObliqueCollisionTime_HandCalculation2D) {
  auto hs = pair_setup<2>(3.8, 0.6, {1.0, 0.0, -1.0});
  hs.init();
  run_until_collisions(hs, 1);
  EXPECT_NEAR(hs.time, 1.5, 1e-13);
  EXPECT_NEAR(hs.p.v[1][0], -1.6 * 0.6, 1e-14);  // elastic: dv_A = -(1 + 1)/2 g_n n
  EXPECT_NEAR(hs.p.v[0][0], 1.0 - 1.6 * 0.8, 1e-14);
  EXPECT_NEAR(hs.stats.dissipated, 0.0, 1e-15 * hs.p.m[0]);
}

// Rough spinning bodies: the post-collision state is exactly the catalogue operator's outcome on the
// bodies at contact, for sticking and sliding contacts, in 2D and 3D.
template <int D>
void check_against_operator(double mu, double beta0) {
  auto hs = pair_setup<D>(3.8, 0.6, {0.7, mu, beta0});
  if constexpr (D == 3) {
    hs.p.w[0][0] = 0.3;
    hs.p.w[1][0] = -0.2;
    hs.p.w[2][0] = 1.1;
    hs.p.w[2][1] = -0.4;
  } else {
    hs.p.w[0][0] = 1.1;
    hs.p.w[0][1] = -0.4;
  }
  hs.p.v[1][0] = 0.25;  // A also moves sideways: dy grows by 0.25 t, contact later than 1.5
  hs.init();
  collision::Body<D> a, b;
  for (int k = 0; k < D; ++k) {
    a.v[k] = hs.p.v[k][0];
    b.v[k] = hs.p.v[k][1];
  }
  for (int k = 0; k < spin_dim<D>; ++k) {
    a.w[k] = hs.p.w[k][0];
    b.w[k] = hs.p.w[k][1];
  }
  a.m = b.m = hs.p.m[0];
  a.radius = b.radius = 0.5;
  // contact time by hand: relative position r(t) = (3.8 - 2t, 0.6 - 0.25 t); |r| = 1
  // -> (4 + 0.0625) t^2 - (15.2 + 0.3) t + (14.44 + 0.36 - 1) = 0 (smaller root)
  const double qa = 4.0625, qb = -15.5, qc = 3.8 * 3.8 + 0.36 - 1.0;
  const double tc = (-qb - std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  run_until_collisions(hs, 1);
  ASSERT_EQ(hs.stats.collisions, 1u);
  EXPECT_NEAR(hs.time, tc, 1e-13);
  Vec<D> n{};
  n[0] = 3.8 - 2 * tc;
  n[1] = 0.6 - 0.25 * tc;
  const double d = std::hypot(n[0], n[1]);
  n[0] /= d;
  n[1] /= d;
  const auto out = collision::resolve<D, double>(a, b, n, {0.7, mu, beta0});
  EXPECT_EQ(out.sliding, mu < 1.0);  // the two cases cover both branches of Walton's operator
  for (int k = 0; k < D; ++k) {
    EXPECT_NEAR(hs.p.v[k][0], out.a.v[k], 1e-14);
    EXPECT_NEAR(hs.p.v[k][1], out.b.v[k], 1e-14);
  }
  for (int k = 0; k < spin_dim<D>; ++k) {
    EXPECT_NEAR(hs.p.w[k][0], out.a.w[k], 1e-13);
    EXPECT_NEAR(hs.p.w[k][1], out.b.w[k], 1e-13);
  }
}
TEST(HardSphere, RoughCollisionEqualsCatalogueOperatorSticking3D) { check_against_operator<3>(10.0, 0.4); }
TEST(HardSphere, RoughCollisionEqualsCatalogueOperatorSliding3D) { check_against_operator<3>(0.001, 0.4); }
TEST(HardSphere, RoughCollisionEqualsCatalogueOperatorSticking2D) { check_against_operator<2>(10.0, 0.4); }
TEST(HardSphere, RoughCollisionEqualsCatalogueOperatorSliding2D) { check_against_operator<2>(0.001, 0.4); }

// Energy loss of a smooth collision of equal masses, (1 - e^2)/4 m g_n^2, over impact parameters
// b (g_n = 2 sqrt(1 - b^2) for relative speed 2 and s = 1).
TEST(HardSphere, EnergyLossPerCollisionEqualMasses) {
  for (double b : {0.0, 0.3, 0.6, 0.9}) {
    for (double e : {0.5, 0.9}) {
      auto hs = pair_setup<3>(3.0, b, {e, 0.0, -1.0});
      hs.init();
      const double ke0 = hs.ke_trans();
      run_until_collisions(hs, 1);
      const double gn = 2 * std::sqrt(1 - b * b);
      const double ref = (1 - e * e) / 4 * hs.p.m[0] * gn * gn;
      EXPECT_NEAR(hs.stats.dissipated, ref, 1e-13 * ke0) << "b = " << b << ", e = " << e;
      EXPECT_NEAR(ke0 - hs.ke_trans(), ref, 1e-13 * ke0);
    }
  }
}

// ---- many-body books --------------------------------------------------------------------------

TEST(HardSphere, ElasticGasKeepsEnergyToRoundOff3D) {
  auto hs = gas<3>(500, 0.2, 1.0, 7);
  hs.init();
  const double e0 = hs.ke_trans();
  run_until_collisions(hs, 100000);
  EXPECT_EQ(hs.stats.collisions, 100000u);
  EXPECT_NEAR(hs.ke_trans() / e0, 1.0, 1e-11);
  EXPECT_NEAR(hs.stats.dissipated / e0, 0.0, 1e-11);  // sum of per-collision round-off
}

TEST(HardSphere, ElasticPerfectlyRoughGasKeepsEnergy2D) {
  // e = 1, beta_0 = 1 and a huge mu (always sticking): energy-conserving rough discs; equipartition
  // transfers translational energy to rotation, the total stays.
  auto hs = gas<2>(400, 0.3, 1.0, 3);
  hs.walton = {1.0, 1e12, 1.0};
  hs.init();
  const double e0 = hs.ke_trans() + hs.ke_rot();
  run_until_collisions(hs, 50000);
  EXPECT_NEAR((hs.ke_trans() + hs.ke_rot()) / e0, 1.0, 1e-10);
  EXPECT_GT(hs.ke_rot(), 0.1 * e0);  // spin was zero at the start
}

TEST(HardSphere, MomentumConservedAndBooksCloseRoughInelastic3D) {
  auto hs = gas<3>(400, 0.2, 1.0, 11);
  hs.walton = {0.8, 0.3, 0.4};
  hs.tc_duration = 1e-4;
  hs.init();
  const double e0 = hs.ke_trans() + hs.ke_rot();
  const double pscale = double(hs.p.size()) * hs.p.m[0];  // N m sqrt(theta_0), theta_0 = 1
  run_until_collisions(hs, 40000);
  const Vec<3> mom = hs.momentum();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mom[k] / pscale, 0.0, 1e-13);
  EXPECT_NEAR((hs.ke_trans() + hs.ke_rot() + hs.stats.dissipated) / e0, 1.0, 1e-11);
  EXPECT_LT(hs.ke_trans() + hs.ke_rot(), 0.5 * e0);  // it did cool
}

// ---- the event queue ------------------------------------------------------------------------

// Brute force: earliest pair collision over all pairs and the nearest periodic images.
template <int D>
double brute_next_collision(const HardSphere<D>& hs) {
  double best = HardSphere<D>::never;
  const std::size_t n = hs.p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      Vec<D> r, v;
      for (int k = 0; k < D; ++k) {
        r[k] = hs.p.x[k][j] - hs.p.x[k][i];
        r[k] -= hs.dom.length(k) * std::round(r[k] / hs.dom.length(k));
        v[k] = hs.p.v[k][j] - hs.p.v[k][i];
      }
      best = std::min(best, pair_collision_time<D>(r, v, hs.p.r[i] + hs.p.r[j]));
    }
  return best;
}

template <int D>
void queue_against_brute_force(double alpha, std::size_t n) {
  auto hs = gas<D>(n, alpha, 1.0, 5);
  hs.walton = {0.7, 0.0, -1.0};
  hs.tc_duration = 1e-6;
  hs.init();
  for (int round = 0; round < 30; ++round) {
    run_until_collisions(hs, hs.stats.collisions + 500);
    hs.synchronize();
    ASSERT_LT(hs.max_overlap(), 1e-9) << "round " << round;
    const double t_bf = hs.time + brute_next_collision(hs);
    const auto c0 = hs.stats.collisions;
    run_until_collisions(hs, c0 + 1);
    // the brute-force search uses the nearest image only, valid while it is the one that collides
    // (dense, short flights); the queue's next collision must be that one
    EXPECT_NEAR(hs.time, t_bf, 1e-9 * std::max(1.0, hs.time)) << "round " << round;
  }
}
TEST(HardSphere, EventQueueMatchesBruteForceNoOverlaps3D) { queue_against_brute_force<3>(0.3, 300); }
TEST(HardSphere, EventQueueMatchesBruteForceNoOverlaps2D) { queue_against_brute_force<2>(0.4, 300); }

// ---- gravity, walls, inelastic collapse -------------------------------------------------------

// A disc dropped on a floor under gravity: successive apex heights h_k - R = (h_0 - R) e^(2k)
// (parabolic free flight, wall events by the catalogue's wall operator).
TEST(HardSphere, BallOnFloorApexHeights2D) {
  HardSphere<2> hs;
  hs.dom.lo = {0, 0};
  hs.dom.hi = {4, 40};
  hs.dom.periodic = {true, false};
  Wall<2> floor;
  floor.point = {0, 0};
  floor.normal = {0, 1};
  floor.e = 0.8;
  hs.dom.walls.push_back(floor);
  hs.gravity = {0, -9.81};
  hs.p.add({1.0, 10.5}, {0.0, 0.0}, 0.5, 1.0);
  hs.init();
  double h = 10.0;  // drop height of the lowest point
  for (int k = 1; k <= 4; ++k) {
    const auto w0 = hs.stats.wall_collisions;
    while (hs.stats.wall_collisions == w0) ASSERT_TRUE(hs.process_next());
    const double v_up = hs.p.v[1][0];
    EXPECT_NEAR(v_up, 0.8 * std::sqrt(2 * 9.81 * h), 1e-10 * v_up);
    h *= 0.64;
    EXPECT_NEAR(v_up * v_up / (2 * 9.81), h, 1e-10 * h) << "bounce " << k;
  }
}

// Inelastic collapse: without the TC model a ball on a floor bounces infinitely often in finite
// time (event cap reached); with t_c it never stalls and keeps the books.
TEST(HardSphere, TcModelPreventsInelasticCollapse) {
  auto make = [](double tc) {
    HardSphere<3> hs;
    hs.dom.lo = {0, 0, 0};
    hs.dom.hi = {4, 4, 40};
    hs.dom.periodic = {true, true, false};
    Wall<3> floor;
    floor.normal = {0, 0, 1};
    floor.e = 0.5;
    hs.dom.walls.push_back(floor);
    hs.gravity = {0, 0, -9.81};
    hs.p.add({2.0, 2.0, 1.5}, {0.0, 0.0, 0.0}, 0.5, 1.0);
    hs.tc_duration = tc;
    hs.init();
    return hs;
  };
  // rest time: t_fall (1 + 2e/(1-e)) = sqrt(2/9.81) * 3 = 1.35 s
  auto plain = make(0.0);
  EXPECT_FALSE(plain.advance_to(2.0, 20000));
  auto tc = make(1e-3);
  EXPECT_TRUE(tc.advance_to(2.0, 20000));
  EXPECT_GT(tc.stats.tc_elastic, 0u);
  tc.synchronize();
  const double e_tot = tc.ke_trans() + tc.potential() + tc.stats.dissipated;
  EXPECT_NEAR(e_tot, tc.p.m[0] * 9.81 * 1.5, 1e-9 * tc.p.m[0] * 9.81 * 1.5);
}

TEST(HardSphere, BadSetupsAreErrors) {
  auto hs = pair_setup<3>(0.5, 0.0, {0.9, 0.0, -1.0});  // overlapping
  EXPECT_THROW(hs.init(), std::invalid_argument);
  auto bad_e = pair_setup<3>(3.0, 0.0, {1.5, 0.0, -1.0});
  EXPECT_THROW(bad_e.init(), std::invalid_argument);
  auto small = gas<3>(8, 0.3, 1.0, 1);  // box of ~2.4 diameters, periodic
  EXPECT_THROW(small.init(), std::invalid_argument);
}

// ---- the scene on a small system --------------------------------------------------------------

namespace {
using harness::json;
json run_hard_scene(const json& user) {
  const harness::RunOutput out = harness::run_scene(harness::resolve_scene(user));
  const json& s = out.summary;
  EXPECT_TRUE(s["complete"].get<bool>());
  for (const auto& c : s["checks"])
    EXPECT_TRUE(c["pass"].get<bool>()) << c["name"] << ": measured " << c["measured"] << ", reference "
                                       << c["reference"] << ", rel " << c["rel_error"];
  return s;
}
}  // namespace

// Haff's law (catalogue dissipation/lun and radial_distribution/carnahan_starling) and the Enskog
// collision count on 1000 hard spheres, alpha_s = 0.1, e = 0.9, one cooling time.
TEST(HardSphereScene, SmoothCoolingFollowsHaffAndEnskog) {
  const json s = run_hard_scene({{"scene", "dem_hcs_hard"}, {"n_particles", 1000}, {"t_end_over_tau", 1.0}});
  EXPECT_GT(s["results"]["collisions"].get<double>(), 5000.0);
}

// Rough spheres with constant beta_0 = 0.4 (mu huge: always sticking): translational and rotational
// temperatures against the two-temperature theory.
TEST(HardSphereScene, RoughCoolingFollowsTwoTemperatureTheory) {
  const json s = run_hard_scene({{"scene", "dem_hcs_hard"}, {"n_particles", 1000}, {"t_end_over_tau", 1.0},
                                 {"mu", 1e6}, {"beta_0", 0.4}, {"tol_theta", 0.05}});
  EXPECT_GT(s["results"]["theta_rot_end"].get<double>(), 0.0);
}

TEST(HardSphereScene, BadKeysNameTheKey) {
  using harness::json;
  try {
    harness::run_scene(harness::resolve_scene({{"scene", "dem_hcs_hard"}, {"beta_0", 2.0}}));
    FAIL() << "no error";
  } catch (const harness::Error& e) {
    EXPECT_NE(std::string(e.what()).find("beta_0"), std::string::npos);
  }
}

// Hard discs (dimension 2): Haff's law for discs and the 2D Enskog collision count, 2000 discs at
// area fraction 0.1, e = 0.9, one cooling time (the scene's checks, tolerances 3 %). The reference
// is computed here by hand: Henderson g0 = (1 - 7 nu/16)/(1 - nu)^2 = 0.95625/0.81 = 1.180556;
// omega_0 = 8 nu g0 sqrt(theta_0/pi)/d; tau = 2 D/((1 - e^2) omega_0) = d sqrt(pi)/(2 (1 - e^2) nu g0 sqrt(theta_0)).
TEST(HardSphereScene, DiscCoolingFollowsHaffAndEnskog2D) {
  const json s = run_hard_scene({{"scene", "dem_hcs_hard"},
                                 {"dimension", 2},
                                 {"n_particles", 2000},
                                 {"t_end_over_tau", 1.0},
                                 {"radial_distribution", "radial_distribution/henderson_2d"}});
  const double g0 = 0.95625 / 0.81, d = 1e-3, e = 0.9, nu = 0.1;
  EXPECT_NEAR(s["results"]["g0"].get<double>(), g0, 1e-12);
  const double tau = d * std::sqrt(std::numbers::pi) / (2 * (1 - e * e) * nu * g0);
  EXPECT_NEAR(s["results"]["tau_haff"].get<double>(), tau, 1e-12 * tau);
  EXPECT_NEAR(s["results"]["omega0_enskog"].get<double>(), 8 * nu * g0 / std::sqrt(std::numbers::pi) / d, 1e-9);
  EXPECT_GT(s["results"]["collisions"].get<double>(), 10000.0);
}

TEST(HardSphereScene, DiscBadInputNamesTheKey) {
  auto error_of = [](const json& user) -> std::string {
    try {
      harness::run_scene(harness::resolve_scene(user));
    } catch (const harness::Error& e) {
      return e.what();
    }
    return "no error";
  };
  // a 3D g0 for discs
  EXPECT_NE(error_of({{"scene", "dem_hcs_hard"}, {"dimension", 2}}).find("radial_distribution"), std::string::npos);
  // rough discs: the two-temperature theory here is the 3D one
  EXPECT_NE(error_of({{"scene", "dem_hcs_hard"},
                      {"dimension", 2},
                      {"radial_distribution", "radial_distribution/henderson_2d"},
                      {"mu", 1.0},
                      {"beta_0", 0.4}})
                .find("beta_0"),
            std::string::npos);
  EXPECT_NE(error_of({{"scene", "dem_hcs_hard"}, {"dimension", 4}}).find("dimension"), std::string::npos);
}
