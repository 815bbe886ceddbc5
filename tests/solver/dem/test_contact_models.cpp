// Engine slots of issue 4: tangential mindlin, rolling epsd, cohesion van_der_waals; their energy
// books; the oblique-impact scene against rigid-body theory; OpenMP determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "ktgf/contact_damping/contact_damping.hpp"
#include "ktgf/harness/run.hpp"
#include "ktgf/numerics/contact_damping.hpp"
#include "ktgf/solver/dem/engine.hpp"

using namespace ktgf;
using namespace ktgf::solver;
using namespace ktgf::solver::dem;

namespace {

/// A frictional granular gas of n^3 spheres in a periodic box (hertz), as in test_engine.cpp.
template <class E>
void fill_gas(E& eng, int side, double alpha, double e_n, unsigned seed = 5) {
  const double r = 5e-4, rho = 2500;
  const std::size_t n = std::size_t(side) * side * side;
  const double l = std::cbrt(double(n) * Particles<3>::measure(r) / alpha), a = l / side;
  for (int k = 0; k < 3; ++k) {
    eng.dom.lo[k] = 0;
    eng.dom.hi[k] = l;
    eng.dom.periodic[k] = true;
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  for (std::size_t q = 0; q < n; ++q) {
    Vec<3> x{(double(q % side) + 0.5) * a, (double((q / side) % side) + 0.5) * a, (double(q / (side * side)) + 0.5) * a};
    eng.p.add(x, {g(rng), g(rng), g(rng)}, r, rho);
    for (int k = 0; k < 3; ++k) eng.p.w[k].back() = 2000.0 * g(rng);  // spin, so rolling acts
  }
  eng.normal.e_star = 1e8;
  eng.dashpot = TsujiDashpot(eng.normal, e_n >= 1 ? 0.0 : numerics::hertz_tsuji_alpha_interp(e_n));
  const double m = eng.p.m[0], kh = 4.0 / 3.0 * 1e8 * std::sqrt(r / 2);
  const double tc = numerics::hertz_tsuji_contact_time_scaled(0.0) * std::pow((m / 2) * (m / 2) / (kh * kh * 2.0), 0.2);
  eng.dt = tc / 60;
  eng.nl.set_skin(2e-4);
}

}  // namespace

// Books close with Hertz + Mindlin + EPSD: KE + rotational KE + elastic (normal, Mindlin spring,
// rolling spring) + dissipation (normal, tangential, sliding, rolling damping and plastic rolling,
// springs left at separation) - work of the stiffness changes stays at E_0.
// The books follow the integrator: every contact force (springs and dashpots) acts on two half
// kicks with the half-step velocities, so its work is the trapezoidal rule, booked as such
// (Engine::spring_book, Engine::Dash). What is left is velocity Verlet's own O(dt^2) energy error:
// measured -1.6e-4, -3.8e-5, -9.6e-6 of E_0 at dt = t_c/60, /120, /240 (DriftScalesAsDtSquared);
// before, with 1/2 dk |xi|^2 at the endpoint force and c v^2 dt dashpots, 1.2e-2, 5.9e-3, 2.9e-3 (O(dt)).
// Tolerance 5e-4 E_0: three times the measured O(dt^2) error at t_c/60.
template <class E>
double frictional_gas_drift(E& eng, double dt_factor, int steps) {
  fill_gas(eng, 5, 0.3, 0.8);
  eng.dt /= dt_factor;
  eng.tangential = {2e7, 0.0, 0.4};
  eng.rolling = {0.1, 0.3, 2.25};
  eng.init();
  const double tot0 = eng.books.total();
  for (int s = 0; s < int(steps * dt_factor); ++s) eng.step();
  eng.update_kinetic();
  return (eng.books.total() - tot0) / tot0;
}

TEST(Books, CloseWithMindlinAndEpsd) {
  Engine<3, contact::Hertz, contact::Mindlin, contact::Epsd> eng;
  const double drift = frictional_gas_drift(eng, 1.0, 6000);
  const auto& b = eng.books;
  const double tot0 = b.total() / (1 + drift);
  EXPECT_GT(eng.pair_collisions, eng.p.size());
  EXPECT_GT(b.diss_sliding, 0.0);
  EXPECT_GT(b.diss_rolling, 0.0);
  EXPECT_GT(b.dissipated(), 0.2 * tot0);
  EXPECT_NE(b.work_stiffness, 0.0);
  EXPECT_NEAR(drift, 0.0, 5e-4) << "diss " << b.dissipated() << " work_stiffness " << b.work_stiffness;
}

// The drift left is the integrator's: halving dt divides it by ~4 (measured 4.1 and 3.9 for
// t_c/60 -> /120 -> /240); an O(dt) book error would give 2. Bound: ratio > 3.
TEST(Books, DriftScalesAsDtSquared) {
  Engine<3, contact::Hertz, contact::Mindlin, contact::Epsd> e1, e2;
  const double d1 = frictional_gas_drift(e1, 1.0, 6000), d2 = frictional_gas_drift(e2, 2.0, 6000);
  EXPECT_GT(std::abs(d1) / std::abs(d2), 3.0) << d1 << " " << d2;
  EXPECT_LT(std::abs(d2), 1e-4);
}

// Elastic (e = 1), frictional but undamped springs: only sliding and plastic rolling dissipate. With
// mu, mu_r = 0 the gas keeps its energy to the integration error, and the Mindlin stiffness work
// sums to ~0 over whole contacts (the spring energy returns).
// Cause of the former 6.8 % rise (6.8e-2, 3.3e-2, 1.7e-2 at dt = t_c/60, /120, /240: O(dt)): the
// stiffness work was booked as 1/2 (k_{n+1} - k_n) |xi_n|^2 against the endpoint force, while the
// integrator applies -k_n xi_n and -k_{n+1} xi_{n+1} on a half kick each; the difference,
// 1/2 dk xi . v_t dt per step, does not cancel over a contact (k_t ~ sqrt(delta) changes fastest
// at its ends), and the spring force's last half kick after separation was not booked. Now
// -3.7e-5 E_0 at t_c/60 (-5.9e-6 at /120); tolerance 2e-4 E_0 (five times that).
TEST(Books, ElasticMindlinGasConservesEnergy) {
  Engine<3, contact::Hertz, contact::Mindlin> eng;
  fill_gas(eng, 4, 0.3, 1.0);
  eng.tangential = {2e7, 0.0, 1e6};  // never slides: pure Mindlin spring
  eng.init();
  const double tot0 = eng.books.total();
  for (int s = 0; s < 4000; ++s) eng.step();
  eng.update_kinetic();
  EXPECT_GT(eng.pair_collisions, eng.p.size() / 2);
  EXPECT_EQ(eng.books.diss_sliding, 0.0);
  EXPECT_LT(eng.books.work_stiffness, -0.05 * tot0);  // the test exercises the stiffness work
  EXPECT_NEAR(eng.books.total(), tot0, 2e-4 * tot0);
}

// Rolling resistance on a flat wall (Ai et al. 2011, sect. 4): a sphere rolling without slip with
// a resisting torque mu_r R F_n decelerates at a = M_r R / (I + m R^2) = 5/7 mu_r g (solid sphere).
// Model C (epsd) at full mobilisation gives it; then it stops and stays (it holds the static torque).
TEST(Epsd, RollingSphereDeceleratesAtFiveSeventhsMuRG) {
  Engine<3, contact::Hooke, contact::LinearHistory, contact::Epsd> eng;
  const double r = 5e-3, rho = 2600, g = 9.81, mu_r = 0.05, v0 = 0.2;
  eng.normal.k_n = 1e5;
  eng.tangential = {2.857e4, 0.0, 0.5};
  eng.rolling = {mu_r, 0.3, 2.25};
  eng.dashpot = LinearDashpot(eng.normal, 0.5);
  eng.p.add({0, 0, 0}, {v0, 0, 0}, r, rho);
  const double m = eng.p.m[0], delta = m * g / 1e5;
  eng.p.x[2][0] = r - delta;
  eng.p.w[1][0] = v0 / r;  // rolling: omega_y = v/R
  Wall<3> w;
  w.normal = {0, 0, 1};
  w.e = 0.5;
  w.mu = 0.5;
  eng.dom.walls.push_back(w);
  eng.wall_dashpot.emplace_back(eng.normal, 0.5);
  eng.wall_tangential.push_back(eng.tangential);
  eng.gravity[2] = -g;
  eng.dt = 2 * std::numbers::pi * std::sqrt(m / 1e5) / 50;
  eng.nl.set_skin(1e-3);
  eng.init();
  const double a = 5.0 / 7.0 * mu_r * g, t_stop = v0 / a;
  while (eng.time < 0.5 * t_stop) eng.step();
  const double v_half = eng.p.v[0][0];
  EXPECT_NEAR(v_half, v0 - a * eng.time, 0.01 * v0);
  while (eng.time < 1.5 * t_stop) eng.step();
  EXPECT_LT(std::abs(eng.p.v[0][0]), 2e-3 * v0);  // stopped and stays
  EXPECT_LT(std::abs(eng.p.w[1][0]) * r, 2e-3 * v0);
}

// Books of the wall contact with rolling resistance (issue 4 b): a sphere (disc) launched sliding
// on a wall under gravity (v0 = 1, no spin, mu = 0.3, EPSD mu_r = 0.05): Coulomb sliding, then
// rolling decelerated by the plastic rolling torque; the wall's normal dashpot, tangential spring
// and rolling spring are all active. KE + rot + potential + elastic (normal, tangential, rolling
// springs) + normal damping + sliding + rolling loss must stay at E_0. Measured (20 000 steps at
// t_c/50, then t_c/100): 3D -1.4e-9, -1.6e-10; 2D -1.9e-7, -4.8e-8 (ratio 4.0: velocity Verlet's
// own O(dt^2)). A missing book term fails them: without the opening half kick of the rolling
// dashpot the drift is -1.2e-6 (3D) and -2.1e-4 (2D), without the tangential spring's
// (xo_vo = 0) -0.15 and -0.17 (measured by mutating the engine). Tolerances: ~10x the t_c/50 figures.
// (A sphere started already rolling has an elastic first step whose dashpot torque c_r omega is
// ~200x the plastic limit: its one-off Verlet error h^2 T^2/(2 I) is 4.6e-7 E_0 at t_c/200, also O(dt^2).)
template <int D>
double rolling_on_wall_drift(double dt_factor, Books* out = nullptr) {
  Engine<D, contact::Hooke, contact::LinearHistory, contact::Epsd> eng;
  const double r = 5e-3, rho = 2600, g = 9.81;
  eng.normal.k_n = 1e5;
  eng.tangential = {2.857e4, 0.0, 0.3};
  eng.rolling = {0.05, 0.3, 2.25};
  eng.dashpot = LinearDashpot(eng.normal, 0.5);
  Vec<D> x{}, v{};
  v[0] = 1.0;
  eng.p.add(x, v, r, rho);
  const double m = eng.p.m[0];
  eng.p.x[D - 1][0] = r - m * g / 1e5;  // static overlap
  Wall<D> w;
  w.normal[D - 1] = 1;
  w.e = 0.5;
  w.mu = 0.3;
  eng.dom.walls.push_back(w);
  eng.wall_dashpot.emplace_back(eng.normal, 0.5);
  eng.wall_tangential.push_back(eng.tangential);
  eng.gravity[D - 1] = -g;
  eng.dt = 2 * std::numbers::pi * std::sqrt(m / 1e5) / 50 / dt_factor;
  eng.nl.set_skin(1e-3);
  eng.init();
  const double tot0 = eng.books.total();
  for (int s = 0; s < int(20000 * dt_factor); ++s) eng.step();
  eng.update_kinetic();
  if (out) *out = eng.books;
  return (eng.books.total() - tot0) / tot0;
}

TEST(Books, EpsdRollingOnWallCloses3D) {
  Books b;
  const double d = rolling_on_wall_drift<3>(1.0, &b);
  const double e0 = b.total() / (1 + d);
  EXPECT_GT(b.diss_sliding, 0.1 * e0);  // it slid
  EXPECT_GT(b.diss_rolling, 0.05 * e0);  // and rolled against the resistance
  EXPECT_LT(std::abs(d), 1.5e-8) << d;
}

TEST(Books, EpsdRollingOnWallCloses2DAndDriftIsDtSquared) {
  Books b;
  const double d1 = rolling_on_wall_drift<2>(1.0, &b), d2 = rolling_on_wall_drift<2>(2.0);
  const double e0 = b.total() / (1 + d1);
  EXPECT_GT(b.diss_sliding, 0.1 * e0);
  EXPECT_GT(b.diss_rolling, 0.05 * e0);
  EXPECT_LT(std::abs(d1), 2e-6) << d1;
  EXPECT_GT(std::abs(d1) / std::abs(d2), 3.0) << d1 << " " << d2;  // 4 for O(dt^2), 2 for a book error
}

// Cohesion acts across a gap: the neighbour list reaches s_cut beyond contact, the force is the
// catalogue's F(s) = A R*/(6 s^2), and an elastic cohesive pair keeps its energy (U(s) in the books).
TEST(VanDerWaals, AttractsAcrossGapAndBooksClose) {
  Engine<3, contact::Hooke, NoTangential, NoRolling, contact::VanDerWaals> eng;
  const double r = 5e-6, rho = 2500;  // 10 micron particles: vdW matters
  eng.normal.k_n = 50.0;
  eng.dashpot = LinearDashpot(eng.normal, 1.0);
  eng.cohesion = {1e-19, 4e-10, 2e-7, 0.0};
  const double gap = 1.0e-7;
  eng.p.add({0, 0, 0}, {0, 0, 0}, r, rho);
  eng.p.add({2 * r + gap, 0, 0}, {0, 0, 0}, r, rho);
  const double m = eng.p.m[0];
  eng.dt = 2 * std::numbers::pi * std::sqrt(m / 2 / 50.0) / 100;
  eng.nl.set_skin(1e-8);  // much less than the gap: only the reach keeps the pair
  eng.init();
  ASSERT_EQ(eng.nl.first.size(), 1u);
  const double f = 1e-19 * (r / 2) / (6 * gap * gap);  // A R*/(6 s^2), R* = r/2
  EXPECT_NEAR(eng.p.f[0][0], f, 1e-12 * f);
  EXPECT_NEAR(eng.p.f[0][1], -f, 1e-12 * f);
  const double tot0 = eng.books.total();
  EXPECT_LT(eng.books.cohesive, 0.0);
  double ke_max = 0;
  for (int s = 0; s < 60000; ++s) {
    eng.step();
    eng.update_kinetic();
    ke_max = std::max(ke_max, eng.books.ke_trans);
  }
  EXPECT_GT(eng.pair_collisions, 0u);  // pulled into contact
  EXPECT_GT(ke_max, 0.5 * std::abs(tot0));
  EXPECT_NEAR(eng.books.total(), tot0, 1e-3 * ke_max);
}

// OpenMP: a given thread count reproduces itself exactly; 1 and 2 threads agree to round-off
// (the force sums are added in a different order), here after 300 steps of a frictional gas.
TEST(OpenMP, DeterministicAndAgreesWithSerial) {
  auto run = [](int threads) {
    Engine<3, contact::Hertz, contact::Mindlin, contact::ConstantTorque> eng;
    fill_gas(eng, 8, 0.3, 0.8);
    eng.tangential = {2e7, 0.0, 0.4};
    eng.rolling = {0.05};
    eng.threads = threads;
    eng.parallel_min = 0;
    eng.init();
    for (int s = 0; s < 300; ++s) eng.step();
    eng.update_kinetic();
    return std::pair{eng.p, eng.books};
  };
  const auto [p1, b1] = run(1);
  const auto [p2, b2] = run(2);
  const auto [p2b, b2b] = run(2);
  double dmax = 0, vmax = 0;
  for (std::size_t i = 0; i < p1.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(p2.x[k][i], p2b.x[k][i]);
      EXPECT_EQ(p2.v[k][i], p2b.v[k][i]);
      dmax = std::max(dmax, std::abs(p1.x[k][i] - p2.x[k][i]));
      vmax = std::max(vmax, std::abs(p1.v[k][i] - p2.v[k][i]));
    }
  EXPECT_EQ(b2.total(), b2b.total());
  EXPECT_LT(dmax, 1e-12);   // positions ~1e-2 m: round-off (chaotic growth over 300 steps is small)
  EXPECT_LT(vmax, 1e-8);    // velocities ~1 m/s
  EXPECT_NEAR(b1.total(), b2.total(), 1e-10 * std::abs(b1.total()));
}

// The oblique-impact scene (small version): rigid-body sliding regime, e_n, books.
TEST(ObliqueImpact, SlidingRegimeMatchesRigidBodyTheory) {
  using namespace ktgf::harness;
  const RunOutput out = run_scene(resolve_scene(
      {{"scene", "dem_oblique_impact"}, {"angles_deg", {0.0, 10.0, 20.0, 45.0, 60.0, 80.0}}, {"compare_kharaz", false}}));
  ASSERT_TRUE(out.summary["complete"].get<bool>());
  for (const auto& c : out.summary["checks"])
    EXPECT_TRUE(c["pass"].get<bool>()) << c["name"] << ": " << c["measured"] << " vs " << c["reference"];
  // sticking regime below the rigid limit (32.5 deg): the contact point recoils (compliance)
  EXPECT_LT(out.summary["results"]["contact_point_angle_min_deg"].get<double>(), 0.0);
}

TEST(ObliqueImpact, BadInputNamesTheKey) {
  using namespace ktgf::harness;
  EXPECT_THROW(run_scene(resolve_scene({{"scene", "dem_oblique_impact"}, {"angles_deg", {95.0}}})), std::exception);
  try {
    run_scene(resolve_scene({{"scene", "dem_oblique_impact"}, {"contact", {{"tangential", "mindlin"}, {"normal", "hooke"}}}}));
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("contact.tangential"), std::string::npos) << e.what();
  }
  try {
    run_scene(resolve_scene({{"scene", "dem_wall_drop"}, {"contact", {{"cohesion", "van_der_waals"}}}}));
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("contact.cohesion"), std::string::npos) << e.what();
  }
}
