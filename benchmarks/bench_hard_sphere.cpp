// Event-driven hard spheres against soft-sphere DEM on the same homogeneous gas: 3D periodic box,
// N = 22^3 = 10648 spheres (d = 1 mm, rho = 2500 kg/m^3) on a simple cubic lattice with Gaussian
// velocities (theta = 1 m^2/s^2), alpha_s = 0.1 and 0.3, as bench_dem.cpp's BM_HcsStep.
//  - BM_HardSphereHcs: HardSphere<3>, elastic smooth (e = 1, so the state is stationary over the
//    benchmark's many iterations; the cost of an event does not depend on e), each iteration
//    advances by 1 % of the mean free time 1/omega (Enskog). Counters (per wall second):
//    collisions, events (collisions + cell crossings + stale entries) and the soft-sphere
//    particle-steps that would cover the same physical time: N t / (t_c / 50) at the bench_dem
//    stiffness k_n = 1e5 N/m, e = 0.9 (t_c from the catalogue's contact_damping). Compare that
//    figure with BM_SoftHcsStep's items_per_second (particle-steps per second) at the same N and phi.
//  - BM_SoftHcsStep: Engine<3, Hooke> at k_n = 1e5 N/m, e = 0.9, dt = t_c/50, skin 0.2 d.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "ktgf/contact_damping/contact_damping.hpp"
#include "ktgf/radial_distribution/carnahan_starling.hpp"
#include "ktgf/solver/dem/engine.hpp"
#include "ktgf/solver/dem/hard_sphere.hpp"

using namespace ktgf::solver;
using namespace ktgf::solver::dem;

namespace {

constexpr double kD = 1e-3, kRho = 2500, kK = 1e5, kE = 0.9;

template <class Sys>
void lattice(Sys& s, int side, double alpha) {
  const double r = kD / 2;
  const std::size_t n = std::size_t(side) * side * side;
  const double l = std::cbrt(double(n) * Particles<3>::measure(r) / alpha), a = l / side;
  for (int q = 0; q < 3; ++q) {
    s.dom.lo[q] = 0;
    s.dom.hi[q] = l;
    s.dom.periodic[q] = true;
  }
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    Vec<3> x{(double(i % side) + 0.5) * a, (double((i / side) % side) + 0.5) * a, (double(i / (side * side)) + 0.5) * a};
    s.p.add(x, {g(rng), g(rng), g(rng)}, r, kRho);
  }
}

double soft_dt(double m) {
  const double m_eff = m / 2;
  using namespace ktgf::contact_damping;
  return linear_contact_time(kK, linear_damping_from_e(kE, kK, m_eff), m_eff) / 50;
}

/// Enskog collision frequency per particle with the Carnahan-Starling g0 (theta = 1 m^2/s^2).
double enskog_omega(double alpha) {
  const double g0 = ktgf::radial_distribution::CarnahanStarling{}(ktgf::radial_distribution::Args<double>{alpha, 0.64});
  return 24 * alpha * g0 * std::sqrt(1.0 / std::acos(-1.0)) / kD;
}

void BM_HardSphereHcs(benchmark::State& state) {
  const int side = int(state.range(0));
  const double alpha = double(state.range(1)) / 100.0;
  HardSphere<3> hs;
  lattice(hs, side, alpha);
  hs.walton = {1.0, 0.0, -1.0};
  hs.init();
  const double chunk = 0.01 / enskog_omega(alpha);
  hs.advance_to(5.0 / enskog_omega(alpha));  // leave the lattice: ~5 collisions per particle
  const HardSphereStats s0 = hs.stats;
  const double t0 = hs.time;
  for (auto _ : state) hs.advance_to(hs.time + chunk);
  const double n = double(hs.p.size()), sim = hs.time - t0;
  const double coll = double(hs.stats.collisions - s0.collisions);
  const double events = coll + double(hs.stats.crossings - s0.crossings) + double(hs.stats.stale - s0.stale);
  state.counters["particles"] = n;
  state.counters["collisions_per_s"] = benchmark::Counter(coll, benchmark::Counter::kIsRate);
  state.counters["events_per_s"] = benchmark::Counter(events, benchmark::Counter::kIsRate);
  state.counters["particle_steps_equiv_per_s"] =
      benchmark::Counter(n * sim / soft_dt(hs.p.m[0]), benchmark::Counter::kIsRate);
  state.counters["collisions_per_particle"] = 2 * coll / n;
}
BENCHMARK(BM_HardSphereHcs)->Args({22, 10})->Args({22, 30})->Unit(benchmark::kMillisecond);

void BM_SoftHcsStep(benchmark::State& state) {
  const int side = int(state.range(0));
  const double alpha = double(state.range(1)) / 100.0;
  Engine<3, ktgf::contact::Hooke> e;
  lattice(e, side, alpha);
  e.normal.k_n = kK;
  e.dashpot = LinearDashpot(e.normal, kE);
  e.dt = soft_dt(e.p.m[0]);
  e.nl.set_skin(0.2 * kD);
  e.init();
  for (int s = 0; s < 200; ++s) e.step();
  for (auto _ : state) e.step();
  state.SetItemsProcessed(state.iterations() * std::int64_t(e.p.size()));
  state.counters["particles"] = double(e.p.size());
  state.counters["sim_time_per_s"] = benchmark::Counter(double(state.iterations()) * e.dt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SoftHcsStep)->Args({22, 10})->Args({22, 30})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
