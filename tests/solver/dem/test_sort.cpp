// The spatial sort (Engine::sort_every, Engine::renumber, NeighbourList::renumber): renumbering
// the particles must not change the physics. Where no force sum changes its order (particles
// that only touch walls, a single pair) the trajectories, mapped back by ids(), are bit-identical
// with and without the sort: a per-particle array that is not moved with the particles (the
// wall springs and contact flags, masses, radii, forces, spins ...) or a pair history that is
// lost or not re-oriented fails them. In a gas the sort reorders the force sums: the first
// steps agree to round-off, the books close to the same level.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

#include "ktgf/contact_damping/contact_damping.hpp"
#include "ktgf/solver/dem/engine.hpp"

using namespace ktgf;
using namespace ktgf::solver;
using namespace ktgf::solver::dem;

namespace {

template <class E>
void expect_same_by_id(const E& a, const E& b) {
  // a: never renumbered (slot = id); b: renumbered; compare particle by particle, bit for bit
  ASSERT_EQ(a.p.size(), b.p.size());
  for (std::size_t id = 0; id < a.p.size(); ++id) {
    const std::size_t s = b.slot_of(id);
    ASSERT_EQ(b.ids()[s], id);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(a.p.x[k][id], b.p.x[k][s]) << "x" << k << " of particle " << id;
      EXPECT_EQ(a.p.v[k][id], b.p.v[k][s]) << "v" << k << " of particle " << id;
      EXPECT_EQ(a.p.w[k][id], b.p.w[k][s]) << "w" << k << " of particle " << id;
      EXPECT_EQ(a.p.f[k][id], b.p.f[k][s]) << "f" << k << " of particle " << id;
    }
    EXPECT_EQ(a.p.r[id], b.p.r[s]);
    EXPECT_EQ(a.p.type[id], b.p.type[s]);
  }
}

}  // namespace

// Every per-particle array of Particles moves: a member added to Particles without a line in
// permute() fails the size count (update both), a forgotten line fails the value checks.
TEST(Particles, PermuteMovesEveryArray) {
  static_assert(sizeof(Particles<3>) == (3 * 3 + 2 * 3 + 4) * sizeof(std::vector<double>) + sizeof(std::vector<int>),
                "Particles<3> has a new member: add it to Particles::permute and to this test");
  static_assert(sizeof(Particles<2>) == (3 * 2 + 2 * 1 + 4) * sizeof(std::vector<double>) + sizeof(std::vector<int>),
                "Particles<2> has a new member: add it to Particles::permute and to this test");
  Particles<3> p;
  const std::size_t n = 7;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = double(i);
    p.add({u, 10 + u, 20 + u}, {30 + u, 40 + u, 50 + u}, 1e-3 * (1 + u), 1000 + u, int(i));
    for (int k = 0; k < 3; ++k) {
      p.f[k][i] = 60 + 10 * k + u;
      p.w[k][i] = 90 + 10 * k + u;
      p.t[k][i] = 120 + 10 * k + u;
    }
  }
  const Particles<3> ref = p;
  const std::vector<std::uint32_t> order{3, 6, 0, 5, 1, 4, 2};
  p.permute(order);
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t o = order[s];
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(p.x[k][s], ref.x[k][o]);
      EXPECT_EQ(p.v[k][s], ref.v[k][o]);
      EXPECT_EQ(p.f[k][s], ref.f[k][o]);
      EXPECT_EQ(p.w[k][s], ref.w[k][o]);
      EXPECT_EQ(p.t[k][s], ref.t[k][o]);
    }
    EXPECT_EQ(p.r[s], ref.r[o]);
    EXPECT_EQ(p.m[s], ref.m[o]);
    EXPECT_EQ(p.inv_m[s], ref.inv_m[o]);
    EXPECT_EQ(p.inv_i[s], ref.inv_i[o]);
    EXPECT_EQ(p.type[s], ref.type[o]);
  }
}

// NeighbourList::renumber: the pairs, their touching flags and history follow the particles; a
// pair whose order flips has its oriented history negated and the normal dashpot force (a scalar)
// kept; the build positions move too (no spurious rebuild); a rebuild afterwards carries it on.
TEST(NeighbourList, RenumberKeepsHistoryByIdentity) {
  Particles<3> p;
  Domain<3> dom;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 3; ++k) {
    dom.hi[k] = 1.0;
    dom.periodic[k] = true;
  }
  const std::size_t n = 400;
  for (std::size_t i = 0; i < n; ++i) p.add({u(rng), u(rng), u(rng)}, {}, 0.04, 1000.0);
  NeighbourList<3> nl(0.03);
  nl.build(p, dom);
  ASSERT_GT(nl.first.size(), 200u);
  constexpr int H = NeighbourList<3>::history_size, hn = 3 + 3;
  // a history value that names the pair and the component, oriented from first to second
  auto value = [](std::size_t a, std::size_t b, int k) { return 1e-6 * double(a * 1000 + b) + double(k); };
  for (std::size_t q = 0; q < nl.first.size(); ++q) {
    for (int k = 0; k < H; ++k) nl.history[std::size_t(k)][q] = value(nl.first[q], nl.second[q], k);
    nl.touching[q] = std::uint8_t(q % 2);
  }
  std::vector<std::uint32_t> order(n);  // order[new] = old
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<std::uint32_t> new_of_old(n);
  for (std::size_t s = 0; s < n; ++s) new_of_old[order[s]] = std::uint32_t(s);
  const auto first0 = nl.first, second0 = nl.second;
  const auto touch0 = nl.touching;
  p.permute(order);
  nl.renumber(new_of_old);
  EXPECT_FALSE(nl.needs_rebuild(p));  // the build positions moved with the particles
  std::size_t flipped = 0;
  auto check = [&](const NeighbourList<3>& l, bool after_build) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    for (std::size_t q = 0; q < l.first.size(); ++q) {
      ASSERT_LT(l.first[q], l.second[q]);
      seen.insert({l.first[q], l.second[q]});
    }
    for (std::size_t q = 0; q < first0.size(); ++q) {
      const std::uint32_t a = new_of_old[first0[q]], b = new_of_old[second0[q]];
      const bool flip = a > b;
      if (!after_build) flipped += flip;
      const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
      ASSERT_TRUE(seen.count({lo, hi})) << "pair lost";
      std::size_t qq = 0;
      while (qq < l.first.size() && !(l.first[qq] == lo && l.second[qq] == hi)) ++qq;
      ASSERT_LT(qq, l.first.size());
      EXPECT_EQ(l.touching[qq], touch0[q]);
      for (int k = 0; k < H; ++k) {
        const double v = value(first0[q], second0[q], k);
        EXPECT_EQ(l.history[std::size_t(k)][qq], (flip && k != hn) ? -v : v) << "component " << k;
      }
    }
  };
  check(nl, false);
  EXPECT_GT(flipped, 50u);
  nl.build(p, dom);  // the same positions: the same pairs, (all non-zero) history found by the new indices
  check(nl, true);
}

// Frictional spheres sliding on a floor in two lanes that pass each other (no pair contact), and
// one in flight in a third lane: their cell order changes while six hold a wall spring. Sort at
// every rebuild vs never: bit-identical trajectories by id, so the wall history, the wall contact
// flags and every Particles array moved with the particles (radii and densities differ per
// particle, so do masses and the forces m g). Checked by mutation: without the wall history
// permuted the trajectories differ, without the contact flags the collision count does.
TEST(SpatialSort, WallSlidingTrajectoriesBitIdentical) {
  using E = Engine<3, contact::Hooke, contact::LinearHistory>;
  auto make = [](int sort_every) {
    E e;
    e.sort_every = sort_every;
    e.normal.k_n = 1e4;
    e.tangential = {2.857e3, 0.0, 0.3};
    e.dashpot = LinearDashpot(e.normal, 0.7);
    const double g = 9.81;
    for (int i = 0; i < 6; ++i) {
      const int lane = i % 2;
      const double r = 5e-4 * (1 + 0.04 * i), rho = 2500 + 50 * i;
      const double x = 1.5e-3 * i, y = 1.6e-3 * lane, vx = lane ? -0.5 : 0.5;
      const std::size_t s = e.p.add({x, y, 0.0}, {vx, 0.02 * (i - 2.5), 0.0}, r, rho, 10 + i);
      e.p.x[2][s] = r - e.p.m[s] * g / 1e4;  // static overlap
      e.p.w[0][s] = 30.0 * (i - 2.5);         // spin: the contact point slips sideways too
      e.p.w[1][s] = 200.0 * (lane ? 1 : -1);
    }
    // and one in flight 0.3 mm above the floor (no wall contact: its flag differs from theirs),
    // in a third lane, overtaking the second
    e.p.add({0.0, 3.2e-3, 5e-4 + 3e-4}, {0.8, 0.0, 0.0}, 5e-4, 2500, 99);
    Wall<3> w;
    w.normal = {0, 0, 1};
    w.e = 0.7;
    w.mu = 0.3;
    e.dom.walls.push_back(w);
    e.wall_dashpot.emplace_back(e.normal, 0.7);
    e.wall_tangential.push_back(e.tangential);
    e.gravity[2] = -g;
    const double m = e.p.m[0];
    e.dt = contact_damping::linear_contact_time(1e4, contact_damping::linear_damping_from_e(0.7, 1e4, m), m) / 50;
    e.nl.set_skin(2e-4);
    e.init();
    return e;
  };
  E a = make(0), b = make(1);
  const auto ids0 = b.ids();
  bool reordered = false;
  for (int s = 0; s < 6000; ++s) {
    a.step();
    b.step();
    reordered = reordered || b.ids() != ids0;
  }
  EXPECT_TRUE(reordered) << "the lanes did not change the cell order: the test tests nothing";
  EXPECT_GT(b.sorts, 5u);
  EXPECT_EQ(a.nl.first.size(), b.nl.first.size());
  EXPECT_EQ(a.wall_collisions, b.wall_collisions);
  EXPECT_EQ(a.wall_collisions, 6u);  // each of the six rests on the floor the whole time, one flies
  expect_same_by_id(a, b);
  a.update_kinetic();
  b.update_kinetic();
  EXPECT_GT(a.books.diss_sliding, 0.0);  // it slid
  EXPECT_NEAR(a.books.total(), b.books.total(), 1e-12 * std::abs(a.books.total()));
}

// Two spheres in a lasting frictional contact with rolling resistance (a sphere resting on one
// that rests on the floor, both spinning and moving): renumbered mid-contact (their order flips:
// the pair's tangential and rolling springs and dashpot forces must be negated) and sorted at
// every rebuild. One pair: its force is computed with i and j exchanged, which IEEE arithmetic
// gives exactly mirrored (negation is exact, sums commute), so the trajectories are bit-identical.
TEST(SpatialSort, PairHistorySurvivesRenumberingBitIdentical) {
  using E = Engine<3, contact::Hooke, contact::LinearHistory, contact::Epsd>;
  auto make = [](int sort_every) {
    E e;
    e.sort_every = sort_every;
    e.normal.k_n = 1e4;
    e.tangential = {2.857e3, 0.0, 0.4};
    e.rolling = {0.05, 0.3, 2.25};
    e.dashpot = LinearDashpot(e.normal, 0.5);
    const double g = 9.81, r = 5e-4, rho = 2500;
    const double m = rho * Particles<3>::measure(r);
    const double d_floor = 2 * m * g / 1e4, d_pair = m * g / 1e4;
    // the upper sphere first (static overlaps: at rest but for the spins and the common drift)
    e.p.add({0.0, 0.0, r - d_floor + 2 * r - d_pair}, {0.3, 0.0, 0.0}, r, rho, 1);
    e.p.add({0.0, 0.0, r - d_floor}, {0.3, 0.0, 0.0}, r, rho, 0);
    e.p.w[0][0] = 150.0;
    e.p.w[1][0] = -80.0;
    e.p.w[1][1] = 120.0;
    Wall<3> w;
    w.normal = {0, 0, 1};
    w.e = 0.5;
    w.mu = 0.4;
    e.dom.walls.push_back(w);
    e.wall_dashpot.emplace_back(e.normal, 0.5);
    e.wall_tangential.push_back(e.tangential);
    e.gravity[2] = -g;
    e.dt = contact_damping::linear_contact_time(1e4, contact_damping::linear_damping_from_e(0.5, 1e4, m / 2), m / 2) / 50;
    e.nl.set_skin(2e-4);
    e.init();
    return e;
  };
  E a = make(0), b = make(1);
  const std::vector<std::uint32_t> swap{1, 0};
  std::uint64_t builds0 = b.nl.builds;
  for (int s = 0; s < 3000; ++s) {
    a.step();
    b.step();
    if (s == 700 || s == 1900) {
      ASSERT_EQ(b.nl.touching.size(), 1u);
      ASSERT_EQ(b.nl.touching[0], 1);  // the swap falls in the lasting contact
      b.renumber(swap);
    }
  }
  EXPECT_GT(b.nl.builds, builds0 + 2);  // rebuilds (and sorts) during the contact too
  EXPECT_EQ(a.pair_collisions, 1u);     // one lasting contact
  EXPECT_EQ(a.pair_collisions, b.pair_collisions);
  expect_same_by_id(a, b);
  a.update_kinetic();
  b.update_kinetic();
  EXPECT_GT(a.books.diss_sliding + a.books.diss_rolling, 0.0);
  EXPECT_EQ(a.books.total(), b.books.total());
}

// A frictional gas (linear_history, periodic, N = 512, inserted in random order): sort at every
// rebuild vs never. The sort reorders the force sums, so the runs agree to round-off at first
// (chaos then amplifies it); the books close to the same level, the collisions agree in number.
TEST(SpatialSort, FrictionalGasSamePhysics) {
  using E = Engine<3, contact::Hooke, contact::LinearHistory>;
  auto make = [](int sort_every) {
    E e;
    e.sort_every = sort_every;
    e.normal.k_n = 1e4;
    e.tangential = {2857.0, 0.0, 0.5};
    e.dashpot = LinearDashpot(e.normal, 0.8);
    const double r = 5e-4, l = 1.2e-2;
    for (int k = 0; k < 3; ++k) {
      e.dom.hi[k] = l;
      e.dom.periodic[k] = true;
    }
    const int side = 8;
    std::vector<int> slot(side * side * side);
    std::iota(slot.begin(), slot.end(), 0);
    std::mt19937 rng(3);
    std::shuffle(slot.begin(), slot.end(), rng);
    std::normal_distribution<double> g(0, 1);
    const double a = l / side;
    for (int q : slot)
      e.p.add({(q % side + 0.5) * a, ((q / side) % side + 0.5) * a, (q / (side * side) + 0.5) * a},
              {g(rng), g(rng), g(rng)}, r, 2500);
    const double m = e.p.m[0];
    e.dt = contact_damping::linear_contact_time(1e4, contact_damping::linear_damping_from_e(0.8, 1e4, m / 2), m / 2) / 50;
    e.nl.set_skin(2e-4);
    e.init();
    return e;
  };
  E a = make(0), b = make(1);
  const double tot0 = a.books.total();
  EXPECT_NEAR(b.books.total(), tot0, 1e-13 * tot0);
  for (int s = 0; s < 100; ++s) {
    a.step();
    b.step();
  }
  a.update_kinetic();
  b.update_kinetic();
  EXPECT_NEAR(a.books.ke_trans, b.books.ke_trans, 1e-9 * a.books.ke_trans);
  for (int s = 0; s < 3900; ++s) {
    a.step();
    b.step();
  }
  EXPECT_GT(b.sorts, 3u);
  a.update_kinetic();
  b.update_kinetic();
  EXPECT_GT(a.pair_collisions, 300u);
  EXPECT_GT(a.books.diss_sliding, 0.0);
  EXPECT_GT(a.books.dissipated(), 0.1 * tot0);
  const double da = (a.books.total() - tot0) / tot0, db = (b.books.total() - tot0) / tot0;
  EXPECT_LT(std::abs(da), 1e-2);
  EXPECT_LT(std::abs(db), 1e-2);
  // the same cooling: collisions and temperature within the scatter of a 512-particle gas
  EXPECT_NEAR(double(b.pair_collisions), double(a.pair_collisions), 0.1 * double(a.pair_collisions));
  EXPECT_NEAR(b.granular_temperature(), a.granular_temperature(), 0.15 * a.granular_temperature());
}
