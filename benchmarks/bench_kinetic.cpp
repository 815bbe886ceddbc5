// Batch throughput of the classic kinetic-theory closures over 1e6 states (ns per evaluation),
// with a streaming baseline in the same run: out[i] = alpha_s[i] * theta[i] over the same State
// array (the memory traffic of reading a State and writing a double, no closure arithmetic).
// Counter "ns_per_eval" = wall time / states.
#include <benchmark/benchmark.h>

#include <random>
#include <span>
#include <vector>

#include "ktgf/bulk_viscosity/garzo_dufty.hpp"
#include "ktgf/bulk_viscosity/gtsh.hpp"
#include "ktgf/bulk_viscosity/lun.hpp"
#include "ktgf/conductivity/cao_ahmadi.hpp"
#include "ktgf/conductivity/garzo_dufty.hpp"
#include "ktgf/conductivity/gidaspow.hpp"
#include "ktgf/conductivity/gtsh.hpp"
#include "ktgf/conductivity/lun.hpp"
#include "ktgf/conductivity/syamlal_obrien.hpp"
#include "ktgf/dissipation/garzo_dufty.hpp"
#include "ktgf/dissipation/gtsh.hpp"
#include "ktgf/dissipation/lun.hpp"
#include "ktgf/fluctuation_exchange/gidaspow_beta_slip.hpp"
#include "ktgf/fluctuation_exchange/gidaspow_j2.hpp"
#include "ktgf/fluctuation_exchange/gtsh.hpp"
#include "ktgf/fluctuation_exchange/koch_sangani.hpp"
#include "ktgf/fluctuation_exchange/viscous_damping.hpp"
#include "ktgf/radial_distribution/carnahan_starling.hpp"
#include "ktgf/radial_distribution/lebowitz.hpp"
#include "ktgf/radial_distribution/lun.hpp"
#include "ktgf/radial_distribution/lun_savage.hpp"
#include "ktgf/radial_distribution/ma_ahmadi.hpp"
#include "ktgf/radial_distribution/mansoori.hpp"
#include "ktgf/radial_distribution/torquato.hpp"
#include "ktgf/shear_viscosity/cao_ahmadi.hpp"
#include "ktgf/shear_viscosity/collisional.hpp"
#include "ktgf/shear_viscosity/garzo_dufty.hpp"
#include "ktgf/shear_viscosity/gidaspow.hpp"
#include "ktgf/shear_viscosity/gtsh.hpp"
#include "ktgf/shear_viscosity/lun.hpp"
#include "ktgf/shear_viscosity/syamlal_obrien.hpp"
#include "ktgf/solids_pressure/garzo_dufty.hpp"
#include "ktgf/solids_pressure/lun.hpp"
#include "ktgf/solids_pressure/ma_ahmadi.hpp"

using namespace ktgf;

namespace {
constexpr std::size_t N = 1'000'000;
using S = kinetic::State<double>;

const std::vector<S>& states() {
  static const std::vector<S> v = [] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<S> s(N);
    radial_distribution::CarnahanStarling cs;
    for (auto& x : s) {
      x.alpha_s = 0.6 * u(rng);
      x.rho_s = 1000 + 2000 * u(rng);
      x.d_p = 1e-4 + 1e-3 * u(rng);
      x.theta = 1e-4 + 0.1 * u(rng);
      x.e = 0.7 + 0.3 * u(rng);
      x.alpha_max = 0.64;
      x.g0 = cs(radial_distribution::Args<double>{x.alpha_s, x.alpha_max});
      x.beta = 1e4 * u(rng);
      x.mu_g = 1.8e-5;
      x.rho_g = 1.2;
      x.slip = u(rng);
      x.l_char = 0.05;
    }
    return s;
  }();
  return v;
}

void finish(benchmark::State& st) {
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()) * static_cast<int64_t>(N));
  st.counters["ns_per_eval"] = benchmark::Counter(static_cast<double>(st.iterations()) * static_cast<double>(N),
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_StreamingBaseline(benchmark::State& st) {
  const auto& s = states();
  std::vector<double> out(N);
  for (auto _ : st) {
    for (std::size_t i = 0; i < N; ++i) out[i] = s[i].alpha_s * s[i].theta;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(st);
}
BENCHMARK(BM_StreamingBaseline)->Unit(benchmark::kMillisecond);

template <class Batch>
void run_state(benchmark::State& st, Batch b) {
  const auto& s = states();
  std::vector<double> out(N);
  for (auto _ : st) {
    b(std::span<const S>(s), std::span<double>(out));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(st);
}

#define KTGF_STATE_BENCH(fam, Model)                                                                        \
  void BM_##fam##_##Model(benchmark::State& st) {                                                          \
    run_state(st, [](std::span<const S> in, std::span<double> out) { fam::batch(fam::Model{}, in, out); }); \
  }                                                                                                         \
  BENCHMARK(BM_##fam##_##Model)->Unit(benchmark::kMillisecond);

KTGF_STATE_BENCH(solids_pressure, Lun)
KTGF_STATE_BENCH(solids_pressure, SyamlalRogersOBrien)
KTGF_STATE_BENCH(solids_pressure, MaAhmadi)
KTGF_STATE_BENCH(solids_pressure, CaoAhmadi)
KTGF_STATE_BENCH(shear_viscosity, Collisional)
KTGF_STATE_BENCH(shear_viscosity, Gidaspow)
KTGF_STATE_BENCH(shear_viscosity, SyamlalOBrien)
KTGF_STATE_BENCH(shear_viscosity, Lun)
KTGF_STATE_BENCH(shear_viscosity, HrenyaSinclair)
KTGF_STATE_BENCH(shear_viscosity, CaoAhmadi)
KTGF_STATE_BENCH(bulk_viscosity, Lun)
KTGF_STATE_BENCH(dissipation, Lun)
KTGF_STATE_BENCH(conductivity, Gidaspow)
KTGF_STATE_BENCH(conductivity, SyamlalOBrien)
KTGF_STATE_BENCH(conductivity, Lun)
KTGF_STATE_BENCH(conductivity, HrenyaSinclair)
KTGF_STATE_BENCH(conductivity, CaoAhmadi)
KTGF_STATE_BENCH(fluctuation_exchange, ViscousDamping)
KTGF_STATE_BENCH(fluctuation_exchange, KochSangani)
KTGF_STATE_BENCH(fluctuation_exchange, GidaspowJ2)
KTGF_STATE_BENCH(fluctuation_exchange, GidaspowBetaSlip)
KTGF_STATE_BENCH(fluctuation_exchange, VanWachemJs)
KTGF_STATE_BENCH(fluctuation_exchange, Gtsh)
KTGF_STATE_BENCH(solids_pressure, GarzoDufty)
KTGF_STATE_BENCH(shear_viscosity, GarzoDufty)
KTGF_STATE_BENCH(shear_viscosity, Gtsh)
KTGF_STATE_BENCH(bulk_viscosity, GarzoDufty)
KTGF_STATE_BENCH(bulk_viscosity, Gtsh)
KTGF_STATE_BENCH(dissipation, GarzoDufty)
KTGF_STATE_BENCH(dissipation, Gtsh)
KTGF_STATE_BENCH(conductivity, GarzoDufty)
KTGF_STATE_BENCH(conductivity, Gtsh)

// Radial distributions: SoA inputs alpha_s, alpha_max.
struct RdfData {
  std::vector<double> a, m;
  RdfData() : a(N), m(N, 0.64) {
    const auto& s = states();
    for (std::size_t i = 0; i < N; ++i) a[i] = s[i].alpha_s;
  }
};
const RdfData& rdf_data() {
  static const RdfData d;
  return d;
}

template <class Model>
void BM_rdf(benchmark::State& st) {
  const auto& d = rdf_data();
  std::vector<double> out(N);
  const Model m{};
  for (auto _ : st) {
    radial_distribution::batch(m, std::span<const double>(d.a), std::span<const double>(d.m), std::span<double>(out));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(st);
}
void BM_rdf_StreamingBaseline(benchmark::State& st) {
  const auto& d = rdf_data();
  std::vector<double> out(N);
  for (auto _ : st) {
    for (std::size_t i = 0; i < N; ++i) out[i] = d.a[i] * d.m[i];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(st);
}
BENCHMARK(BM_rdf_StreamingBaseline)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_rdf, radial_distribution::CarnahanStarling)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_rdf, radial_distribution::Lun)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_rdf, radial_distribution::Gidaspow)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_rdf, radial_distribution::LunSavage)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_rdf, radial_distribution::MaAhmadi)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_rdf, radial_distribution::Lebowitz)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_rdf, radial_distribution::Mansoori)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_rdf, radial_distribution::ModifiedLebowitz)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_rdf, radial_distribution::ModifiedMansoori)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_rdf, radial_distribution::Torquato)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
