// The packing limit of the 2D bed's continuity (Grid2DSetup::packing_limiter, grid2d_packing.cpp;
// issue 5: 0 <= alpha_s <= alpha_max). A closed box in which the solids settle into a packed bed whose
// weight the capped Johnson-Jackson frictional pressure cannot carry below alpha_max, so the unbounded
// continuity packs the bottom above alpha_max; the limited one keeps alpha_s <= alpha_max at every
// step with the solids mass conserved to round-off. Independent references: the bound itself and the
// mass; no value of the solver is pinned.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ktgf/harness/run.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"
#include "support/grid2d_box.hpp"

using namespace ktgf;
using namespace ktgf::solver::tfm;

namespace {

constexpr double kDeltaMin = 0.05;  // OpenFOAM's alphaDeltaMin (RAS/fluidisedBed)

// closed box (no inlet) 0.03 m x 0.4 m, 6 x 40 cells; alpha_s = 0.5 (seeded +-0.01) up to 0.3 m;
// Johnson-Jackson frictional pressure and viscosity with the alpha_delta_min cap
Grid2DSetup settling_box() {
  Grid2DSetup s;
  s.nx = 6;
  s.ny = 40;
  s.width = 0.03;
  s.height = 0.4;
  s.u_inlet = 0.0;
  frictional::JohnsonJacksonPressure jj;
  jj.alpha_delta_min = kDeltaMin;
  s.closures.base.friction_pressure = jj;
  frictional::JohnsonJacksonViscosity v;
  v.pressure = jj;
  s.closures.friction_viscosity = v;
  return s;
}

std::vector<double> settling_bed(const Grid2D& g) {
  std::vector<double> a(std::size_t(g.nx() * g.ny()), 0.0);
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < g.nx(); ++i) a[g.cell(i, j)] = 0.5 + 0.01 * (((i * 7 + j * 3) % 3) - 1);
  return a;
}

// the extremes of a run's diagnostics, taken at the samples of settle() or at every step of per_step()
struct BoundsRun {
  double max_alpha = 0, min_alpha = 1, worst_drift = 0, max_div = 0, max_speed = 0;
  int limited = 0;  ///< samples (settle) or steps (per_step) with a limited face
  void add(const Grid2D& g, double m0) {
    const auto d = g.diagnostics();
    max_alpha = std::max(max_alpha, d.max_alpha);
    min_alpha = std::min(min_alpha, d.min_alpha);
    worst_drift = std::max(worst_drift, std::abs(d.solids_mass / m0 - 1));
    max_div = std::max(max_div, d.max_divergence);
    max_speed = std::max(max_speed, d.max_speed);
    limited += d.packing_limited_faces > 0;
  }
};

BoundsRun settle(Grid2DSetup s, double t_end) {
  Grid2D g(s);
  g.initialise(settling_bed(g), 1e-4);
  const double m0 = g.diagnostics().solids_mass;
  BoundsRun r;
  for (int k = 1; g.time() < t_end - 1e-12; ++k) {
    g.run_until(std::min(t_end, 0.01 * k));
    r.add(g, m0);
  }
  return r;
}

}  // namespace

TEST(TfmGrid2DPacking, CappedFrictionCannotCarryTheSettledBed_HandCalculation) {
  // Why the box must overshoot without the limit (hand calculation, independent of the solver):
  // the solids volume per area is 0.5 x 0.3 m = 0.15 m, its buoyant weight at the bottom
  // 0.15 (2500 - 1.16) 9.80665 = 3675 Pa. The capped p_f = Fr (a - a_min)^n / max(a_max - a, delta)^p
  // at alpha_max: 0.05 x 0.12^2 / 0.05^5 = 0.05 x 0.0144 / 3.125e-7 = 2304 Pa (the kinetic pressure
  // of a settled bed, theta -> 0, adds nothing), so a static bed needs p_f = 3675 Pa at
  // a = 0.5 + sqrt(3675 x 3.125e-7 / 0.05) = 0.5 + 0.1516 = 0.652 > 0.62.
  const frictional::JohnsonJacksonPressure jj{0.05, 2.0, 5.0, kDeltaMin};
  frictional::Args<double> x;
  x.alpha_min = 0.5;
  x.alpha_max = 0.62;
  x.alpha_s = 0.62 - 1e-9;
  EXPECT_NEAR(jj(x), 2304.0, 0.01);
  const double weight = 0.5 * 0.3 * (2500.0 - 1.16) * 9.80665;
  EXPECT_NEAR(weight, 3675.8, 0.05);  // 0.15 x 2498.84 = 374.826; x 9.80665 = 3675.79
  EXPECT_GT(0.5 + std::sqrt(weight * std::pow(kDeltaMin, 5) / 0.05), 0.62 + 0.03);
}

TEST(TfmGrid2DPacking, SettledBedStaysBelowAlphaMaxWithMassConserved) {
  Grid2DSetup s = settling_box();
  const BoundsRun on = settle(s, 1.0);
  EXPECT_LE(on.max_alpha, s.alpha_max) << on.max_alpha - s.alpha_max;  // the bound, at every sample
  EXPECT_GT(on.max_alpha, s.alpha_max - 1e-3);     // the bed did reach the packing limit
  EXPECT_GE(on.min_alpha, -1e-7);
  EXPECT_LT(on.worst_drift, 1e-13);                // the limit moves no mass in or out
  EXPECT_LT(on.max_div, 1e-8);                     // the gas took the difference: div F = 0 holds
  EXPECT_GT(on.limited, 0);
  // the former (unbounded) continuity packs the same box above alpha_max: the test has power
  s.packing_limiter = false;
  const BoundsRun off = settle(s, 1.0);
  EXPECT_GT(off.max_alpha, s.alpha_max + 5e-3);
  EXPECT_LT(off.worst_drift, 1e-13);
}

TEST(TfmGrid2DPacking, PeriodicBoxStaysBelowAlphaMax) {
  // the same box x-periodic (the limit's fluxes wrap across the periodic face)
  Grid2DSetup s = settling_box();
  s.periodic_x = true;
  const BoundsRun on = settle(s, 0.6);
  EXPECT_LE(on.max_alpha, s.alpha_max);
  EXPECT_LT(on.worst_drift, 1e-13);
  EXPECT_GT(on.limited, 0);
}

TEST(TfmGrid2DPacking, UntouchedWhereTheBoundIsNotActive) {
  // a bubbling box that stays below alpha_max: limit on and off give bit-identical fields, under
  // backward Euler and BDF2 (whose limit keeps the step's transfers as the next step's history)
  for (const TimeScheme sch : {TimeScheme::backward_euler, TimeScheme::bdf2}) {
  Grid2DSetup s;
  s.nx = 10, s.ny = 40, s.width = 0.05, s.height = 0.2, s.u_inlet = 0.3;
  s.scheme = sch;
  auto run = [&](bool limit) {
    Grid2DSetup t = s;
    t.packing_limiter = limit;
    t.positivity_limiter = false;  // this box goes below 0 by ~1e-9 (BubblingBoxStaysNonNegative)
    Grid2D g(t);
    const std::vector<double> a = test::bubbling_fill(g);
    g.initialise(a, 1e-4);
    g.run_until(0.2);
    EXPECT_LT(g.diagnostics().max_alpha, s.alpha_max);
    std::vector<double> out = g.alpha_s();
    out.insert(out.end(), g.v_s().begin(), g.v_s().end());
    out.insert(out.end(), g.v_g().begin(), g.v_g().end());
    return out;
  };
  const auto a = run(true), b = run(false);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << k;
  }
}

// ---- BDF2 and the lower bound --------------------------------------------------------------------
// BDF2's step starts from the extrapolated level B = (c1 alpha^n - c2 alpha^{n-1}) / c0, which is not
// bounded by alpha_max: with constant steps (w = 1: c0 = 3/(2 dt), c1 = 2/dt, c2 = 1/(2 dt)),
// B = alpha^n + (alpha^n - alpha^{n-1}) / 3, so a cell packing up at 0.6195 from 0.6180 starts its step at
// 0.6195 + 0.0015 / 3 = 0.6200 = alpha_max and exceeds it even with every inflow closed. The former
// limit (inflows of this step only) let the settling box below end at alpha_max + 6.2e-5 and a 1 m/s
// bubbling box at alpha_max + 1.8e-2 (measured, sampled per step). The limit now acts on the total face
// transfers of the step, history included (grid2d_packing.cpp), from the bounded level alpha^n.

namespace {

// every step of [0, t_end] (not only samples): the bounds, the mass, the largest face speed
BoundsRun per_step(const Grid2DSetup& s, const std::vector<double>& a0, double t_end) {
  Grid2D g(s);
  g.initialise(a0, 1e-4);
  const double m0 = g.diagnostics().solids_mass;
  BoundsRun r;
  while (g.time() < t_end - 1e-12) {
    g.step(t_end - g.time());
    r.add(g, m0);
  }
  return r;
}

// the bubbling box of UntouchedWhereTheBoundIsNotActive at a given inlet velocity, with the capped
// Johnson-Jackson friction of the settling box (finite slope at alpha_max: the violent case)
Grid2DSetup bubbling_box(double u_inlet, TimeScheme sch) {
  Grid2DSetup s;
  s.nx = 10, s.ny = 40, s.width = 0.05, s.height = 0.2, s.u_inlet = u_inlet;
  s.scheme = sch;
  frictional::JohnsonJacksonPressure jj;
  jj.alpha_delta_min = kDeltaMin;
  s.closures.base.friction_pressure = jj;
  return s;
}

}  // namespace

TEST(TfmGrid2DPacking, Bdf2SettledBedStaysBelowAlphaMaxWithMassConserved) {
  // the settling box of SettledBedStaysBelowAlphaMaxWithMassConserved under BDF2; former limit:
  // max alpha_s = alpha_max + 6.2e-5 (fails here)
  Grid2DSetup s = settling_box();
  s.scheme = TimeScheme::bdf2;
  Grid2D g0(s);
  const BoundsRun r = per_step(s, settling_bed(g0), 1.0);
  EXPECT_LE(r.max_alpha, s.alpha_max + 1e-12) << r.max_alpha - s.alpha_max;
  EXPECT_GT(r.max_alpha, s.alpha_max - 1e-3);  // the bed did reach the packing limit
  EXPECT_GE(r.min_alpha, -1e-13 * s.alpha_max);  // the lower bound acts below -1e-13 alpha_max
  EXPECT_LT(r.worst_drift, 1e-12);
  EXPECT_GT(r.limited, 0);
}

TEST(TfmGrid2DPacking, Bdf2ViolentBubblingBoxStaysBounded) {
  // 1 m/s through a 0.1 m bed (about 10 U_mf): former limit max alpha_s = alpha_max + 1.8e-2, min
  // -4.9e-12 (fails here); the same box under backward Euler (former: bounded above, min -3.2e-12)
  for (const TimeScheme sch : {TimeScheme::bdf2, TimeScheme::backward_euler}) {
    const Grid2DSetup s = bubbling_box(1.0, sch);
    Grid2D g0(s);
    const BoundsRun r = per_step(s, test::bubbling_fill(g0), 0.5);
    EXPECT_LE(r.max_alpha, s.alpha_max + 1e-12) << r.max_alpha - s.alpha_max;
    EXPECT_GE(r.min_alpha, -1e-13);  // to round-off: the limit leaves cells within 6e-14 below 0
    EXPECT_LT(r.worst_drift, 1e-12);
    EXPECT_GT(r.limited, 0);
    EXPECT_LT(r.max_speed, 20.0);  // the limit never raises a face speed (measured max 6-8 m/s)
  }
}

TEST(TfmGrid2DPacking, BubblingBoxStaysNonNegative) {
  // 0.3 m/s: below alpha_max throughout, but the step's outflows empty cells below 0 (measured
  // without the lower bound: min alpha_s = -4.2e-9 BE, -7.0e-8 BDF2; the test has power)
  for (const TimeScheme sch : {TimeScheme::backward_euler, TimeScheme::bdf2}) {
    Grid2DSetup s = bubbling_box(0.3, sch);
    Grid2D g0(s);
    const auto a0 = test::bubbling_fill(g0);
    const BoundsRun on = per_step(s, a0, 0.5);
    EXPECT_GE(on.min_alpha, -1e-13);
    EXPECT_LT(on.max_alpha, s.alpha_max);
    EXPECT_LT(on.worst_drift, 1e-12);
    EXPECT_GT(on.limited, 0);
    s.positivity_limiter = false;
    const BoundsRun off = per_step(s, a0, 0.5);
    EXPECT_LT(off.min_alpha, -1e-9);
  }
}

TEST(TfmGrid2DPacking, Bdf2UntouchedBeforeTheBedPacks) {
  // the BDF2 settling box up to 0.2 s (the first step that reaches alpha_max is at 0.224 s, and no
  // cell goes below 0 before: measured): both bounds on and the limit off give bit-identical fields
  auto run = [](bool limit) {
    Grid2DSetup s = settling_box();
    s.scheme = TimeScheme::bdf2;
    s.packing_limiter = limit;
    Grid2D g(s);
    g.initialise(settling_bed(g), 1e-4);
    int limited = 0;
    while (g.time() < 0.2 - 1e-12) {
      g.step(0.2 - g.time());
      limited += g.diagnostics().packing_limited_faces;
    }
    EXPECT_EQ(limited, 0);
    EXPECT_GT(g.diagnostics().max_alpha, 0.6);  // the bed is packing up (BDF2's history is active)
    std::vector<double> out = g.alpha_s();
    for (const auto* v : {&g.u_s(), &g.v_s(), &g.u_g(), &g.v_g(), &g.theta(), &g.pressure()})
      out.insert(out.end(), v->begin(), v->end());
    return out;
  };
  const auto a = run(true), b = run(false);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << k;
}

TEST(TfmGrid2DPacking, Bdf2PeriodicBoxStaysBelowAlphaMax) {
  // the periodic settling box under BDF2 (the history transfers wrap across the periodic face too);
  // former limit: alpha_max + 6.5e-5 (measured)
  Grid2DSetup s = settling_box();
  s.periodic_x = true;
  s.scheme = TimeScheme::bdf2;
  Grid2D g0(s);
  const BoundsRun r = per_step(s, settling_bed(g0), 0.6);
  EXPECT_LE(r.max_alpha, s.alpha_max + 1e-12) << r.max_alpha - s.alpha_max;
  EXPECT_GE(r.min_alpha, -1e-13);
  EXPECT_LT(r.worst_drift, 1e-12);
  EXPECT_GT(r.limited, 0);
}

TEST(TfmGrid2DPacking, Bdf2HundredMetresPerSecondInletStaysBelowAlphaMax_Scene) {
  // the 100 m/s box of TfmBubblingBed.NonFiniteRunStopsAndKeepsItsStatistics (tfm_bubbling_bed, 4 x 12)
  // with the packing limit, under BDF2: the former limit let it reach alpha_max + 5.9e-4 by 0.1 s
  // (measured; backward Euler: bounded, alpha_max - 6e-14)
  namespace harness = ktgf::harness;
  const harness::RunOutput out = harness::run_scene(harness::resolve_scene(
      {{"scene", "tfm_bubbling_bed"}, {"width", 0.0375}, {"height", 0.25}, {"bed_height", 0.125}, {"nx", 4},
       {"ny", 12}, {"t_end", 0.1}, {"t_start_stats", 0.01}, {"probe_heights", {0.05}}, {"u_inlet", 100.0},
       {"scheme", "bdf2"}}));
  ASSERT_TRUE(out.summary["complete"].get<bool>());
  const auto& r = out.summary["results"];
  const double amax = 0.62;  // alpha_max of harness/scenes/tfm_bubbling_bed.json
  EXPECT_LE(r["max_alpha_s"].get<double>(), amax + 1e-12) << r["max_alpha_s"].get<double>() - amax;
  EXPECT_GT(r["max_alpha_s"].get<double>(), amax - 1e-3);  // the limit is active
  EXPECT_GE(r["min_alpha_s"].get<double>(), -1e-13);
  EXPECT_LT(r["solids_mass_drift_max"].get<double>(), 1e-12);
}
