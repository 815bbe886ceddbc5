// Linked-cell Verlet list == brute force, 2D and 3D, periodic and open, polydisperse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ktgf/solver/dem/neighbour.hpp"

using namespace ktgf::solver;
using namespace ktgf::solver::dem;

template <int D>
void fill(Particles<D>& p, Domain<D>& dom, std::size_t n, double l, bool periodic, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, l), rad(0.02, 0.06);
  for (int k = 0; k < D; ++k) {
    dom.lo[k] = 0;
    dom.hi[k] = l;
    dom.periodic[k] = periodic;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Vec<D> x, v{};
    for (int k = 0; k < D; ++k) x[k] = u(rng);
    p.add(x, v, rad(rng), 1000.0);
  }
}

template <int D>
void compare(bool periodic, std::size_t n, double l) {
  Particles<D> p;
  Domain<D> dom;
  fill<D>(p, dom, n, l, periodic, 7u + D);
  NeighbourList<D> nl(0.03);
  nl.build(p, dom);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> got;
  for (std::size_t q = 0; q < nl.first.size(); ++q) got.emplace_back(nl.first[q], nl.second[q]);
  std::sort(got.begin(), got.end());
  const auto want = NeighbourList<D>::brute_force(p, dom, 0.03);
  ASSERT_EQ(got.size(), want.size());
  EXPECT_EQ(got, want);
  EXPECT_GT(want.size(), n / 4);  // the test has pairs to find
}

TEST(NeighbourList, EqualsBruteForce3DPeriodic) { compare<3>(true, 2000, 1.5); }
TEST(NeighbourList, EqualsBruteForce3DOpen) { compare<3>(false, 2000, 1.5); }
TEST(NeighbourList, EqualsBruteForce2DPeriodic) { compare<2>(true, 1500, 3.0); }
TEST(NeighbourList, EqualsBruteForce2DOpen) { compare<2>(false, 1500, 3.0); }
// Boxes of fewer than three cells per axis (one cell, minimum image) still find every pair.
TEST(NeighbourList, EqualsBruteForceTinyPeriodicBox) { compare<3>(true, 60, 0.25); }

TEST(NeighbourList, RebuildOnlyAfterHalfSkin) {
  Particles<3> p;
  Domain<3> dom;
  fill<3>(p, dom, 200, 1.0, true, 3);
  NeighbourList<3> nl(0.04);
  nl.build(p, dom);
  EXPECT_FALSE(nl.needs_rebuild(p));
  p.x[0][5] += 0.019;
  EXPECT_FALSE(nl.needs_rebuild(p));
  p.x[0][5] += 0.002;
  EXPECT_TRUE(nl.needs_rebuild(p));
}

TEST(NeighbourList, KeepsHistoryAcrossRebuild) {
  Particles<3> p;
  Domain<3> dom;
  fill<3>(p, dom, 300, 1.0, true, 5);
  NeighbourList<3> nl(0.03);
  nl.build(p, dom);
  ASSERT_FALSE(nl.first.empty());
  const auto a = nl.first[0], b = nl.second[0];
  nl.history[1][0] = 1.25e-6;
  nl.touching[0] = 1;
  nl.build(p, dom);
  bool found = false;
  for (std::size_t q = 0; q < nl.first.size(); ++q)
    if (nl.first[q] == a && nl.second[q] == b) {
      found = true;
      EXPECT_EQ(nl.history[1][q], 1.25e-6);
      EXPECT_EQ(nl.touching[q], 1);
    }
  EXPECT_TRUE(found);
}

// The cell sweep split over threads gives the serial list, order and carried history included.
TEST(NeighbourList, ThreadedBuildEqualsSerial) {
  Particles<3> p;
  Domain<3> dom;
  fill<3>(p, dom, 6000, 2.2, true, 9);
  NeighbourList<3> a(0.03), b(0.03);
  a.build(p, dom, 1);
  b.build(p, dom, 2);
  ASSERT_GT(a.first.size(), 1000u);
  for (std::size_t q = 0; q < a.first.size(); q += 7) {
    a.history[0][q] = b.history[0][q] = 1e-6 * double(q);
    a.touching[q] = b.touching[q] = 1;
  }
  for (std::size_t i = 0; i < p.size(); ++i) p.x[0][i] += 0.004 * std::sin(double(i));
  a.build(p, dom, 1);
  b.build(p, dom, 2);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_EQ(a.touching, b.touching);
  for (int k = 0; k < NeighbourList<3>::history_size; ++k) EXPECT_EQ(a.history[std::size_t(k)], b.history[std::size_t(k)]);
  std::size_t kept = 0;
  for (double h : a.history[0]) kept += h != 0.0;
  EXPECT_GT(kept, 100u);  // history carried over
}
