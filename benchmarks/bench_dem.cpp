// DEM throughput on the homogeneous cooling state: 3D periodic box, N = 22^3 = 10648 spheres
// (d = 1 mm, rho = 2500 kg/m^3) on a simple cubic lattice with Gaussian velocities (theta = 1 m^2/s^2),
// frictionless hooke k_n = 1e5 N/m, e = 0.9 (damping from contact_damping), dt = t_c/50,
// skin 0.2 d: the same set-up as scripts/bench_lammps.sh. Reports particle-steps per second.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ktgf/contact_damping/contact_damping.hpp"
#include "ktgf/solver/dem/engine.hpp"

using namespace ktgf::solver;
using namespace ktgf::solver::dem;

namespace {

using Hcs = Engine<3, ktgf::contact::Hooke>;

void setup(Hcs& e, int side, double alpha, int threads = 1, int sort_every = 0, bool shuffle = false) {
  e.threads = threads;  // 1: the single-core figure compared with LAMMPS
  e.sort_every = sort_every;
  const double d = 1e-3, r = d / 2, rho = 2500, k = 1e5, en = 0.9;
  const std::size_t n = std::size_t(side) * side * side;
  const double l = std::cbrt(double(n) * Particles<3>::measure(r) / alpha), a = l / side;
  for (int q = 0; q < 3; ++q) {
    e.dom.lo[q] = 0;
    e.dom.hi[q] = l;
    e.dom.periodic[q] = true;
  }
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    Vec<3> x{(double(i % side) + 0.5) * a, (double((i / side) % side) + 0.5) * a, (double(i / (side * side)) + 0.5) * a};
    e.p.add(x, {g(rng), g(rng), g(rng)}, r, rho);
  }
  if (shuffle) {  // insertion order unrelated to space (as after long mixing)
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    e.p.permute(order);
  }
  e.normal.k_n = k;
  e.dashpot = LinearDashpot(e.normal, en);
  const double m_eff = e.p.m[0] / 2;
  e.dt = ktgf::contact_damping::linear_contact_time(k, ktgf::contact_damping::linear_damping_from_e(en, k, m_eff), m_eff) / 50;
  e.nl.set_skin(0.2 * d);
  e.init();
}

void BM_HcsStep(benchmark::State& state) {
  const int side = int(state.range(0));
  const double alpha = double(state.range(1)) / 100.0;
  Hcs e;
  setup(e, side, alpha);
  for (int s = 0; s < 200; ++s) e.step();  // leave the lattice
  for (auto _ : state) e.step();
  state.SetItemsProcessed(state.iterations() * std::int64_t(e.p.size()));
  state.counters["particles"] = double(e.p.size());
  state.counters["pairs_in_list"] = double(e.nl.first.size());
}

}  // namespace

// Scaling 10^3 .. 10^5 at alpha_s = 0.1, and the LAMMPS comparison sizes (22^3) at 0.1 and 0.3.
BENCHMARK(BM_HcsStep)->Args({10, 10})->Args({22, 10})->Args({22, 30})->Args({47, 10})->Unit(benchmark::kMillisecond);

// The spatial sort (Engine::sort_every): the lattice start is already in cell order, so the sort
// matters when the particle order is unrelated to space: shuffled start, N = 22^3 and 47^3,
// args (side, alpha_s %, sort_every; 0 = never sorted).
void BM_HcsStepShuffled(benchmark::State& state) {
  const int side = int(state.range(0));
  const double alpha = double(state.range(1)) / 100.0;
  Hcs e;
  setup(e, side, alpha, 1, int(state.range(2)), true);
  for (int s = 0; s < 200; ++s) e.step();
  for (auto _ : state) e.step();
  state.SetItemsProcessed(state.iterations() * std::int64_t(e.p.size()));
  state.counters["sort_every"] = double(state.range(2));
}
BENCHMARK(BM_HcsStepShuffled)
    ->Args({22, 30, 0})->Args({22, 30, 1})->Args({22, 30, 10})->Args({47, 10, 0})->Args({47, 10, 1})->Args({47, 10, 10})
    ->Unit(benchmark::kMillisecond);

// OpenMP: the same HCS step on 1 and 2 threads side by side, N = 10^3, 10^4, 10^5 (alpha_s = 0.1)
// and 22^3 at alpha_s = 0.3. Wall-clock time (UseRealTime) with the process CPU time beside it
// (MeasureProcessCPUTime: CPU/real ~ 2 means both threads worked the whole step; far below 2 on a
// loaded machine means a thread waited, preempted). parallel_min = 0 so that the team also runs at
// N = 10^3 (the engine's default runs N < 4096 serial). Counters: the wall time per step of the
// phases (Engine::phase_times): integrate = opening kick + drift + rebuild test + force reset,
// build = neighbour-list rebuilds (amortised), forces = pair loop + reduction + walls + closing
// kick, books = tallies. Meaningful on an idle machine only (check `uptime`); run
//   taskset -c 0,1 build/<dir>/benchmarks/bench_dem --benchmark_filter=HcsStepThreads --benchmark_repetitions=3
void BM_HcsStepThreads(benchmark::State& state) {
  const int side = int(state.range(0));
  const double alpha = double(state.range(1)) / 100.0;
  Hcs e;
  e.parallel_min = 0;
  setup(e, side, alpha, int(state.range(2)));
  for (int s = 0; s < 200; ++s) e.step();
  e.profile = true;
  e.phase_times = {};
  const std::uint64_t s0 = e.steps;
  for (auto _ : state) e.step();
  const double ns = double(e.steps - s0);
  state.SetItemsProcessed(state.iterations() * std::int64_t(e.p.size()));
  state.counters["threads"] = double(state.range(2));
  state.counters["integrate_us"] = 1e6 * e.phase_times.integrate / ns;
  state.counters["build_us"] = 1e6 * e.phase_times.build / ns;
  state.counters["forces_us"] = 1e6 * e.phase_times.forces / ns;
  state.counters["books_us"] = 1e6 * e.phase_times.books / ns;
}
BENCHMARK(BM_HcsStepThreads)
    ->Args({10, 10, 1})->Args({10, 10, 2})->Args({22, 10, 1})->Args({22, 10, 2})->Args({47, 10, 1})->Args({47, 10, 2})
    ->Args({22, 30, 1})->Args({22, 30, 2})
    ->UseRealTime()->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
