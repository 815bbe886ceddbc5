// CFD-DEM coupling: the exchange books close to round-off, the deposited volume equals the
// particle volume, the per-particle drag is the catalogue closure's beta/phi V slip (checked
// against the registry's own evaluator), the polydisperse wrapper reduces to the monodisperse
// law for equal sizes, the 1D gas obeys continuity and hydrostatics, and the scenes' physics
// (terminal slip, Ergun pressure drop) on small versions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ktgf/contact_damping/contact_damping.hpp"
#include "ktgf/harness/run.hpp"
#include "ktgf/registry/registry.hpp"
#include "ktgf/solver/coupling/cfd_dem.hpp"
#include "ktgf/solver/dem/engine.hpp"

using namespace ktgf;
using namespace ktgf::solver;
using namespace ktgf::solver::coupling;
using ktgf::harness::json;

namespace {

using Eng = dem::Engine<3, contact::Hooke>;

/// A small fluidised-ish box: n particles of d = 1 mm in a 5d x 5d column, gas inlet U.
struct Rig {
  Eng e;
  GasColumn gas;
  std::unique_ptr<CfdDem<Eng>> cpl;
  Rig(int n, double U, const Kernel& k, const std::string& drag, double spread = 0.0, const Kernel* voidage = nullptr)
      : gas([&] {
          GasColumnSetup s;
          s.cells = 20;
          s.height = 0.04;
          s.area = 25e-6;
          s.u_inlet = U;
          return s;
        }()) {
    const double d = 1e-3, w = 5e-3;
    e.normal.k_n = 100;
    e.dashpot = dem::LinearDashpot(e.normal, 0.5);
    for (int k = 0; k < 2; ++k) {
      e.dom.lo[std::size_t(k)] = 0;
      e.dom.hi[std::size_t(k)] = w;
      e.dom.periodic[std::size_t(k)] = true;
    }
    e.dom.lo[2] = 0;
    e.dom.hi[2] = 0.04;
    dem::Wall<3> fl, lid;
    fl.normal[2] = 1;
    lid.normal[2] = -1;
    lid.point[2] = 0.04;
    e.dom.walls = {fl, lid};
    e.wall_dashpot = {e.dashpot, e.dashpot};
    e.wall_tangential = {dem::NoTangential{}, dem::NoTangential{}};
    e.gravity[2] = -9.81;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < n; ++i) {
      Vec<3> x{(double(i % 4) + 0.5) * w / 4, (double((i / 4) % 4) + 0.5) * w / 4, 0.001 + 0.0013 * double(i / 16)};
      Vec<3> v{0.05 * (u(rng) - 0.5), 0.05 * (u(rng) - 0.5), 0.1 * (u(rng) - 0.5)};
      e.p.add(x, v, 0.5 * d * (1 + spread * (2 * u(rng) - 1)), 2500);
    }
    const double m = e.p.m[0];
    e.dt = contact_damping::linear_contact_time(100.0, contact_damping::linear_damping_from_e(0.5, 100.0, m / 2), m / 2) / 20;
    e.nl.set_skin(2e-4);
    CouplingOptions o;
    o.kernel = k;
    if (voidage) {
      o.voidage_kernel = *voidage;
      o.separate_voidage_kernel = true;
    }
    o.substeps = 10;
    cpl = std::make_unique<CfdDem<Eng>>(e, gas, DragLaw::from_id(drag, spread > 0), o);
    cpl->init();
  }
};

}  // namespace

TEST(Coupling, MomentumExchangeBalancesToRoundOffEveryStep) {
  for (const auto& k : {Kernel::parse("cell", 1), Kernel::parse("hat", 2)}) {
    Rig r(96, 0.8, k, "drag/gidaspow");
    for (int s = 0; s < 60; ++s) {
      r.cpl->step();
      EXPECT_LT(r.cpl->books.last_residual, 1e-14) << k.name() << " step " << s;
    }
    EXPECT_GT(std::abs(r.cpl->books.particle_impulse), 0.0);
    EXPECT_NEAR(r.cpl->books.gas_impulse / r.cpl->books.particle_impulse, -1.0, 1e-13);
  }
}

// The exchanged impulse is the impulse the Verlet kicks actually applied. One particle (no
// contacts): over gas step n its momentum changes by the drag impulse J_n of the books, gravity
// N dt m g and the pressure-gradient force, kicked dt/2 with the previous step's frozen value
// (first half-kick) and (N - 1/2) dt with this step's.
TEST(Coupling, ExchangedImpulseIsTheKickedImpulse) {
  Rig r(1, 0.3, Kernel::parse("hat", 1), "drag/wen_yu");
  for (int s = 0; s < 5; ++s) r.cpl->step();
  const double m = r.e.p.m[0], j0 = r.cpl->books.particle_impulse, p0 = m * r.e.p.v[2][0];
  const double fp_prev = -r.cpl->vol[0] * r.cpl->dpdy_p[0];
  r.cpl->step();
  const double fp_new = -r.cpl->vol[0] * r.cpl->dpdy_p[0];
  const double dt = r.e.dt, n = 10;
  const double dp = m * r.e.p.v[2][0] - p0, dj = r.cpl->books.particle_impulse - j0;
  const double rest = dp - dj + m * 9.81 * n * dt - (0.5 * dt * fp_prev + (n - 0.5) * dt * fp_new);
  EXPECT_GT(std::abs(dj), 0.0);
  EXPECT_LT(std::abs(rest), 1e-10 * m * 9.81 * n * dt) << "dp " << dp << " dj " << dj;
}

TEST(Coupling, DepositedVolumeEqualsParticleVolume) {
  for (const auto& k : {Kernel::parse("cell", 1), Kernel::parse("hat", 1), Kernel::parse("hat", 3)}) {
    Rig r(96, 0.0, k, "drag/gidaspow", 0.2);
    double vp = 0, vg = 0;
    for (double v : r.cpl->vol) vp += v;
    const Grid<1>& g = r.cpl->grid();
    for (int c = 0; c < r.gas.cells(); ++c) vg += r.gas.eps_s[std::size_t(c)] * g.volume(GasColumn::cells_loc, c);
    EXPECT_NEAR(vg / vp - 1, 0.0, 1e-14) << k.name();
  }
}

// A separate voidage kernel: eps_s (and the particles' phi) come from the wide kernel's
// stencils, the momentum exchange from the narrow one. The deposited volume is still the particle
// volume, phi at a particle is the wide stencil's interpolation of eps_s, and the exchange books
// still close to round-off; without the option the voidage kernel is the exchange kernel.
TEST(Coupling, SeparateVoidageKernel) {
  const Kernel narrow = Kernel::parse("hat", 1), wide = Kernel::parse("hat", 3);
  {
    CouplingOptions o;
    o.kernel = narrow;
    o.voidage_kernel = wide;
    EXPECT_EQ(o.voidage().name(), narrow.name());  // off by default
    o.separate_voidage_kernel = true;
    EXPECT_EQ(o.voidage().name(), wide.name());
  }
  Rig r(96, 0.8, narrow, "drag/gidaspow", 0.2, &wide);
  for (int s = 0; s < 20; ++s) {
    r.cpl->step();
    EXPECT_LT(r.cpl->books.last_residual, 1e-14) << "step " << s;
  }
  const Grid<1>& g = r.cpl->grid();
  double vp = 0, vg = 0;
  for (double v : r.cpl->vol) vp += v;
  for (int c = 0; c < r.gas.cells(); ++c) vg += r.gas.eps_s[std::size_t(c)] * g.volume(GasColumn::cells_loc, c);
  EXPECT_NEAR(vg / vp - 1, 0.0, 1e-14);
  // just initialised (no substep yet): phi_p and eps_s belong to the current positions
  Rig q(96, 0.8, narrow, "drag/gidaspow", 0.2, &wide);
  int wide_support = 0;
  for (std::size_t i = 0; i < q.e.p.size(); ++i) {
    const auto st = stencil<1, 3>(wide, q.cpl->grid(), GasColumn::cells_loc, q.e.p, i);
    EXPECT_NEAR(q.cpl->phi_p[i], std::min(std::max(st.interpolate(q.gas.eps_s), 1e-12), 0.9), 1e-15) << i;
    wide_support = std::max(wide_support, st.n);
  }
  EXPECT_GE(wide_support, 5);  // the wide kernel really touched more than the narrow one's 2 cells
}

// Per-particle drag against the registry's evaluator of the same closure (an independent code
// path: runtime table, named inputs): F_y = beta(phi, slip)/phi V (u_g - v_y) for a particle at rest
// in a rising gas (lateral velocity zero).
TEST(Coupling, ParticleDragIsTheCatalogueClosure) {
  for (const char* id : {"drag/gidaspow", "drag/wen_yu", "drag/beetstra", "drag/di_felice"}) {
    Rig r(1, 0.5, Kernel::parse("cell", 1), id);
    r.e.p.v[0][0] = r.e.p.v[1][0] = r.e.p.v[2][0] = 0.0;
    // infinite mass: the particle stays at rest, the fields and the force stay constant
    r.e.p.inv_m[0] = 0.0;
    r.cpl->step();  // the first step still carries half of the init evaluation (random velocity)
    r.cpl->step();
    const double phi = r.cpl->phi_p[0], ug = r.cpl->ug_p[0], d = 2 * r.e.p.r[0];
    const double beta = registry::evaluate_one(id, {{"alpha_s", phi}, {"rho_g", 1.2}, {"mu_g", 1.8e-5}, {"d_p", d},
                                                    {"slip", ug}});
    const double f_expected = beta / phi * r.cpl->vol[0] * ug;
    // the force of the last evaluation, recovered from the exchange field (gas side)
    double fg = 0;
    for (std::size_t f = 0; f < r.cpl->exchange.size(); ++f)
      fg -= r.cpl->exchange[f] * r.cpl->grid().volume(GasColumn::faces_loc, int(f));
    EXPECT_NEAR(fg / f_expected, 1.0, 1e-12) << id;
    // the gas sees the same particle volume fraction as the particle: V / V_cell (cell kernel)
    EXPECT_NEAR(phi, r.cpl->vol[0] / (25e-6 * 0.002), 1e-15);
  }
}

// van der Hoef et al. (2005) correction: y = 1 gives (1 - phi) + phi = 1 (the monodisperse law);
// for y != 1 the ratio to the base law at the Sauter mean is g(phi, y)/y^2 (hand formula).
TEST(Coupling, PolydisperseWrapperHandValues) {
  const DragLaw mono = DragLaw::from_id("drag/beetstra", false), poly = DragLaw::from_id("drag/beetstra", true);
  double bm = 0, bp1 = 0, bpy = 0, bmean = 0;
  const double phi = 0.4, y = 1.25, d = 1e-3;
  mono.visit([&](const auto& law) {
    bm = law(phi, 1.2, 1.8e-5, d, 0.3, 1.0);
    bmean = law(phi, 1.2, 1.8e-5, d / y, 0.3, 1.0);
  });
  poly.visit([&](const auto& law) {
    bp1 = law(phi, 1.2, 1.8e-5, d, 0.3, 1.0);
    bpy = law(phi, 1.2, 1.8e-5, d, 0.3, y);
  });
  EXPECT_NEAR(bp1 / bm, 1.0, 1e-15);
  const double gcorr = (1 - phi) * y + phi * y * y;  // 0.6*1.25 + 0.4*1.5625 = 1.375
  EXPECT_NEAR(gcorr, 1.375, 1e-15);
  EXPECT_NEAR(bpy / bmean, 1.375 / (1.25 * 1.25), 1e-13);
}

TEST(Coupling, UnknownDragIdNamesTheSlot) {
  try {
    (void)DragLaw::from_id("drag/nonsense");
    FAIL();
  } catch (const registry::Error& e) {
    EXPECT_NE(std::string(e.what()).find("closures.drag"), std::string::npos);
  }
}

// Empty column: eps_g = 1, u_g = U everywhere, p_bottom = rho_g g H (hydrostatic), and a given
// solids flux is balanced by the gas: eps_g u_g + q_s = U at every interior face.
TEST(GasColumn, ContinuityAndHydrostatics) {
  GasColumnSetup s;
  s.cells = 10;
  s.height = 0.2;
  s.u_inlet = 0.3;
  GasColumn g(s);
  g.update_flow();
  g.update_pressure(1e-3);
  for (double u : g.u_g) EXPECT_DOUBLE_EQ(u, 0.3);
  EXPECT_NEAR(g.pressure_drop(), 1.2 * 9.81 * 0.2, 1e-12);
  for (std::size_t f = 1; f < 10; ++f) g.q_s[f] = 0.01 * double(f);
  for (std::size_t k = 0; k < 10; ++k) g.eps_s[k] = 0.05 * double(k % 3);
  g.update_flow();
  for (std::size_t f = 1; f < 10; ++f) EXPECT_NEAR(g.flux_g[f] + g.q_s[f], 0.3, 1e-15);
  EXPECT_DOUBLE_EQ(g.flux_g[0], 0.3);
  EXPECT_DOUBLE_EQ(g.flux_g[10], 0.3);
  // a drag force density f_p on the particles adds f_p / eps_g to -dp/dy (inertia off)
  GasColumnSetup s2 = s;
  s2.inertia = false;
  GasColumn h(s2);
  for (auto& f : h.f_p) f = 100.0;
  h.update_flow();
  h.update_pressure(1e-3);
  EXPECT_NEAR(h.pressure_drop(), (1.2 * 9.81 + 100.0) * 0.2, 1e-10);
}

namespace {

json run_checked(json user) {
  const harness::RunOutput out = harness::run_scene(harness::resolve_scene(user));
  EXPECT_TRUE(out.summary["complete"].get<bool>());
  for (const auto& c : out.summary["checks"])
    EXPECT_TRUE(c["pass"].get<bool>()) << c["name"] << ": measured " << c["measured"] << " reference "
                                       << c["reference"] << " tol " << c["tolerance"];
  return out.summary;
}

}  // namespace

TEST(Scenes, SettlingTerminalVelocityTwoWay) {
  const json s = run_checked({{"scene", "cfd_dem_settling"}, {"throughput_gas_steps", 5}});
  EXPECT_LT(std::abs(s["results"]["slip_measured"].get<double>() / s["results"]["u_t_isolated_catalogue"].get<double>() - 1),
            1e-2);
  // the gas flows up (counter-flow) while the particle falls
  EXPECT_GT(s["results"]["gas_velocity_at_particle"].get<double>(), 0.0);
  EXPECT_LT(s["results"]["particle_velocity"].get<double>(), 0.0);
}

// Fixed bed below U_mf: the pressure drop against the catalogue's Ergun sum, the particle
// momentum balance (dp + floor load = weight) and the exchange books (the U_mf comparison needs
// fluidised points and is in the validation suite, and in test_cfd_dem_beds.cpp). A bed of 200
// particles is only ~7 d tall: with the scene's default kernel (hat over 2 cells of 1.5 d, chosen
// for the fluidised points) the smeared top surface takes ~5 % off the fixed-bed dp, so this
// fixed-bed-only check runs with cloud-in-cell on cells of 2 d.
TEST(Scenes, PackedBedErgunPressureDrop) {
  const harness::RunOutput out = harness::run_scene(harness::resolve_scene({{"scene", "cfd_dem_packed_bed"},
                                                                            {"n_particles", 200},
                                                                            {"kernel", {{"type", "hat"}, {"half_width_cells", 1}}},
                                                                            {"cell_over_d", 2.0},
                                                                            {"width_over_d", 5.0},
                                                                            {"t_settle", 0.15},
                                                                            {"t_hold", 0.08},
                                                                            {"u_over_umf", {0.3, 0.6}},
                                                                            {"throughput_gas_steps", 2}}));
  ASSERT_TRUE(out.summary["complete"].get<bool>());
  int ergun = 0;
  for (const auto& c : out.summary["checks"]) {
    const std::string n = c["name"].get<std::string>();
    if (n.find("U_mf (fixed-bed fit") != std::string::npos) continue;
    ergun += n.find("Ergun") != std::string::npos;
    EXPECT_TRUE(c["pass"].get<bool>()) << n << ": measured " << c["measured"] << " reference " << c["reference"];
  }
  EXPECT_EQ(ergun, 2);
}

TEST(Scenes, BadKernelIsAClearError) {
  try {
    harness::run_scene(harness::resolve_scene({{"scene", "cfd_dem_settling"}, {"kernel", {{"type", "gauss"}}}}));
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("kernel.type"), std::string::npos) << e.what();
  }
}
