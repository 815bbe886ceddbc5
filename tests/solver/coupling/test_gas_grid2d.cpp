// The 2D gas of the CFD-DEM coupling (gas_grid2d.hpp) and the pseudo-2D coupling (cfd_dem2d.hpp):
// gas at rest without particles (hydrostatic, no spurious flow), uniform flow through a fixed
// particle array against the drag law's own pressure gradient (beta U / eps_g^2, catalogue
// drag/gidaspow evaluated here independently), the momentum exchange to round-off in every gas
// step, the gas volume balance cell by cell, deposited volume = particle volume, and the scene
// cfd_dem_bubbling_bed on a small version.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ktgf/drag/gidaspow.hpp"
#include "ktgf/harness/run.hpp"
#include "ktgf/solver/coupling/cfd_dem2d.hpp"
#include "ktgf/solver/dem/engine.hpp"

using namespace ktgf;
using namespace ktgf::solver;
using namespace ktgf::solver::coupling;
using ktgf::harness::json;

namespace {

using Eng = dem::Engine<3, contact::Hooke>;

GasGrid2DSetup small_gas(double U) {
  GasGrid2DSetup s;
  s.nx = 8;
  s.ny = 16;
  s.width = 0.02;
  s.height = 0.04;
  s.depth = 2.5e-3;
  s.u_inlet = U;
  return s;
}

/// A 3D slab engine (walls at x = 0, W and y = 0, H; periodic z) without particles.
void make_box(Eng& e, const GasGrid2DSetup& s) {
  e.normal.k_n = 100;
  e.dashpot = dem::LinearDashpot(e.normal, 0.5);
  e.dom.lo = {0.0, 0.0, 0.0};
  e.dom.hi = {s.width, s.height, s.depth};
  e.dom.periodic = {false, false, true};
  for (int k = 0; k < 2; ++k)
    for (int side = 0; side < 2; ++side) {
      dem::Wall<3> w;
      w.normal[std::size_t(k)] = side ? -1.0 : 1.0;
      w.point[std::size_t(k)] = side ? (k ? s.height : s.width) : 0.0;
      e.dom.walls.push_back(w);
      e.wall_dashpot.push_back(e.dashpot);
      e.wall_tangential.push_back(dem::NoTangential{});
    }
}

}  // namespace

// No particles, no inflow: the gas stays at rest and the pressure is the gas head rho_g g (H - y).
TEST(GasGrid2D, AtRestWithoutParticlesIsHydrostatic) {
  GasGrid2D g(small_gas(0.0));
  g.reset_history();
  for (int s = 0; s < 20; ++s) g.step(1e-3);
  double umax = 0;
  for (double x : g.u) umax = std::max(umax, std::abs(x));
  for (double x : g.v) umax = std::max(umax, std::abs(x));
  EXPECT_LT(umax, 1e-12);
  const auto& st = g.setup();
  for (int j = 0; j < st.ny; ++j) {
    const double y = (j + 0.5) * g.dy(), ref = st.rho_g * st.g * (st.height - y);
    EXPECT_NEAR(g.row_pressure(j), ref, 1e-9 * st.rho_g * st.g * st.height) << "row " << j;
  }
}

// Prescribed uniform solids (eps_s = 0.4 everywhere) with the drag coefficient beta of the
// catalogue's Gidaspow law at the interstitial slip U/eps_g: the steady gas is plug flow
// v = U/eps_g and -dp/dy - rho_g g = beta U / eps_g^2 (the drag law's packed-bed gradient).
TEST(GasGrid2D, UniformFlowThroughFixedSolidsMatchesDragLaw) {
  GasGrid2DSetup s = small_gas(0.3);
  s.viscous = false;  // plug flow: no wall shear
  GasGrid2D g(s);
  const double es = 0.4, eg = 1 - es, U = s.u_inlet;
  const double beta = drag::Gidaspow{}(drag::Args<double>{es, s.rho_g, s.mu_g, 1e-3, U / eg});
  std::fill(g.eps_s.begin(), g.eps_s.end(), es);
  std::fill(g.kx.begin(), g.kx.end(), beta);
  std::fill(g.ky.begin(), g.ky.end(), beta);
  g.reset_history();
  for (int n = 0; n < 200; ++n) g.step(1e-3);
  const double ref = beta * U / (eg * eg);
  for (int j = 1; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i) {
      EXPECT_NEAR(g.v[g.yface(i, j)], U / eg, 1e-9 * U / eg);
      EXPECT_NEAR(-g.dpdy[g.yface(i, j)] - s.rho_g * s.g, ref, 1e-8 * ref);
    }
}

// Fixed particles (density 1e12: they do not move) on a lattice, coupled: the gas pressure
// gradient in the array interior equals the drag law's beta U / eps_g^2 at the deposited eps_s.
TEST(CfdDem2D, FixedParticleArrayPressureGradientMatchesDragLaw) {
  GasGrid2DSetup s = small_gas(0.2);
  s.viscous = false;
  GasGrid2D gas(s);
  Eng e;
  make_box(e, s);
  const double d = 1e-3, a = 1.25e-3;  // lattice spacing h/2: 2 x 2 x 2 particles per cell
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 16; ++i)
      for (int k = 0; k < 2; ++k) e.p.add({(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a}, {0, 0, 0}, d / 2, 1e12);
  e.dt = 1e-5;
  e.nl.set_skin(0.2 * d);
  CouplingOptions opt;
  opt.kernel = Kernel::parse("hat", 1);
  opt.substeps = 20;
  CfdDem2D<Eng> cpl(e, gas, DragLaw::from_id("drag/gidaspow"), opt);
  cpl.init();
  for (int n = 0; n < 150; ++n) cpl.step();
  // interior rows of the array (12 cells high): rows 3..8, away from the top and bottom
  const double es = gas.eps_s[gas.cell(4, 5)], eg = 1 - es, U = s.u_inlet;
  EXPECT_NEAR(es, 8 * dem::Particles<3>::measure(d / 2) / (2.5e-3 * 2.5e-3 * 2.5e-3), 1e-12);
  const double beta = drag::Gidaspow{}(drag::Args<double>{es, s.rho_g, s.mu_g, d, U / eg});
  const double ref = beta * U / (eg * eg);
  for (int j = 3; j <= 8; ++j)
    for (int i = 0; i < s.nx; ++i)
      EXPECT_NEAR(-gas.dpdy[gas.yface(i, j)] - s.rho_g * s.g, ref, 1e-6 * ref) << i << " " << j;
  EXPECT_LT(cpl.books.max_residual, 1e-13);
}

// A small bed fluidised from a random loose packing: exchange books to round-off in every
// step, the cumulative gas books, the gas volume balance, deposited volume = particle volume.
TEST(CfdDem2D, MomentumExchangeAndVolumeBalanceToRoundOff) {
  GasGrid2DSetup s = small_gas(1.0);
  GasGrid2D gas(s);
  Eng e;
  make_box(e, s);
  e.gravity[1] = -9.81;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const double d = 1e-3;
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 16; ++i)
      for (int k = 0; k < 2; ++k)
        e.p.add({(i + 0.5) * 1.25e-3, 0.7e-3 + j * 1.2e-3, (k + 0.5) * 1.25e-3},
                {0.05 * (2 * u(rng) - 1), 0.05 * (2 * u(rng) - 1), 0.05 * (2 * u(rng) - 1)}, d / 2, 2500);
  e.dt = 1.5e-5;
  e.nl.set_skin(0.2 * d);
  for (const char* kt : {"cell", "hat"}) {
    Eng en = e;
    GasGrid2D g = gas;
    CouplingOptions opt;
    opt.kernel = Kernel::parse(kt, 1);
    opt.substeps = 10;
    CfdDem2D<Eng> cpl(en, g, DragLaw::from_id("drag/gidaspow"), opt);
    cpl.init();
    double vs = 0;
    for (std::size_t i = 0; i < en.p.size(); ++i) vs += dem::Particles<3>::measure(en.p.r[i]);
    for (int n = 0; n < 40; ++n) {
      cpl.step();
      EXPECT_LT(cpl.books.last_residual, 1e-13) << kt << " step " << n;
      double dep = 0;
      for (std::size_t c = 0; c < g.eps_s.size(); ++c) dep += g.eps_s[c] * cpl.grid().volume(GasGrid2D::cells_loc, int(c));
      EXPECT_NEAR(dep, vs, 1e-12 * vs);
      EXPECT_LT(g.volume_residual(), 1e-9) << kt << " step " << n;
    }
    const auto& b = cpl.books;
    for (std::size_t k = 0; k < 2; ++k) {
      const double r = b.gas_received[k] + b.wall_impulse[k] + b.carry[k] + b.particle_impulse[k];
      EXPECT_LT(std::abs(r), 1e-11 * std::abs(b.particle_impulse[1])) << kt << " axis " << k;
    }
    // the gas carried the particles: upward drag impulse
    EXPECT_GT(b.particle_impulse[1], 0.0);
  }
}

// A gas that blows up (a 20 m/s inlet at gas_dt 0.02 s: the pressure solve fails on a non-finite
// field) stops the run with its reason and keeps the series and statistics; before, the exception
// lost the whole run.
TEST(Scenes, BubblingBedNonFiniteGasStopsAndKeepsOutput) {
  const harness::RunOutput out = harness::run_scene(harness::resolve_scene(
      {{"scene", "cfd_dem_bubbling_bed"}, {"n_particles", 600}, {"width", 0.015}, {"height", 0.06}, {"nx", 6},
       {"ny", 24}, {"t_end", 0.3}, {"t_start_stats", 0.0}, {"contact", {{"k_n", 50.0}, {"steps_per_contact", 10.0}}},
       {"throughput_gas_steps", 2}, {"probe_heights", {0.005}}, {"gas_dt", 0.02}, {"u_inlet", 20.0}}));
  EXPECT_FALSE(out.summary["complete"].get<bool>());
  const json& r = out.summary["results"];
  ASSERT_TRUE(r.contains("stopped_reason"));
  EXPECT_NE(r["stopped_reason"].get<std::string>().find("non-finite"), std::string::npos);
  EXPECT_LT(r["non_finite_at_s"].get<double>(), 0.3);
  EXPECT_FALSE(out.series_csv.empty());
  EXPECT_FALSE(r.contains("throughput"));  // no throughput runs from a broken state
}

// The scene on a small bed: completes, the books close, dp within the scene's tolerance of the weight.
TEST(Scenes, BubblingBedSmall) {
  const harness::RunOutput out = harness::run_scene(harness::resolve_scene(
      {{"scene", "cfd_dem_bubbling_bed"}, {"n_particles", 600}, {"width", 0.015}, {"height", 0.06}, {"nx", 6},
       {"ny", 24}, {"t_end", 0.3}, {"t_start_stats", 0.15}, {"contact", {{"k_n", 50.0}, {"steps_per_contact", 10.0}}},
       {"throughput_gas_steps", 2}, {"probe_heights", {0.005}}}));
  ASSERT_TRUE(out.summary["complete"].get<bool>());
  for (const auto& c : out.summary["checks"]) {
    const std::string n = c["name"].get<std::string>();
    if (n.find("exchange") != std::string::npos || n.find("books") != std::string::npos ||
        n.find("volume balance") != std::string::npos) {
      EXPECT_TRUE(c["pass"].get<bool>()) << n << ": " << c["measured"];
    }
  }
  const json& r = out.summary["results"];
  // a bed this small slugs (period ~0.25 s, longer than the 0.15 s window): the gas carries the bed
  // only on average over many slugs, so this is a gross check (measured 0.76 at 600 spheres)
  EXPECT_NEAR(r["dp_over_weight"].get<double>(), 1.0, 0.5);
  // regime of the expansion check, by hand: 0.07 sqrt(9.80665 * 0.015) = 0.02685 m/s; H_mf / W =
  // 600 (pi/6) 1e-9 / (0.015 * 0.003) / 0.58 / 0.015 = 0.8024 < 1: too shallow to slug -> bubbling band
  EXPECT_NEAR(r["regime"]["stewart_davidson_0p07_sqrt_gD"].get<double>(), 0.02685, 1e-5);
  EXPECT_NEAR(r["regime"]["h_mf_over_width"].get<double>(), 0.8024, 1e-4);
  EXPECT_FALSE(r["regime"]["slugging"].get<bool>());
  // the within-cell and streaming parts of the particle theta, both reported
  EXPECT_GT(r["theta_mean_in_bed"].get<double>(), 0.0);
  EXPECT_GT(r["theta_streaming_in_bed"].get<double>(), 0.0);
  EXPECT_GT(r["throughput"]["coupling_on_particle_steps_per_s"].get<double>(), 0.0);
}

TEST(Scenes, BubblingBedBadKernelIsAClearError) {
  try {
    harness::run_scene(harness::resolve_scene({{"scene", "cfd_dem_bubbling_bed"}, {"kernel", {{"type", "gauss"}}}}));
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("kernel.type"), std::string::npos) << e.what();
  }
}
