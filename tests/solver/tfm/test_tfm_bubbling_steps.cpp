// tfm_bubbling_bed with the flux-form solids convection and the viscous lag correction
// (grid2d_momentum.cpp): the near-empty faces above the bed (dilute viscosity D >> their inertia a)
// must not keep undamped checkerboard noise. Uncapped, the correction left |z|^2 = D / (a + D) ~ 1 for
// that mode there: the CFL step collapsed on spurious face velocities (this bed: 8869 steps for
// 0.8 s instead of 1600, alpha_s down to -9.6e-6). The cap C = min(D, (a + D) / 2) on faces with
// alpha_s < 0.01 damps it by |z|^2 <= 1/2: the step stays at dt_max and alpha_s >= 0 to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ktgf/harness/run.hpp"

namespace harness = ktgf::harness;

TEST(TfmBubblingBed, FluxFormNearEmptyFacesDoNotCollapseTheStep) {
  // a quarter of the half-size bed at the 24 x 80 grid's cells: 0.0375 m x 0.25 m, 12 x 40, bed 0.125 m
  const double t_end = 0.8, dt_max = 5e-4;
  const harness::RunOutput out = harness::run_scene(harness::resolve_scene(
      {{"scene", "tfm_bubbling_bed"}, {"width", 0.0375}, {"height", 0.25}, {"bed_height", 0.125}, {"nx", 12},
       {"ny", 40}, {"t_end", t_end}, {"t_start_stats", 0.4}, {"dt_max", dt_max}, {"probe_heights", {0.05, 0.1}},
       {"solids_convection", "flux"}}));
  ASSERT_TRUE(out.summary["complete"].get<bool>());
  const auto& r = out.summary["results"];
  EXPECT_LE(r["steps"].get<double>(), 1.05 * t_end / dt_max) << "the CFL step collapsed";
  EXPECT_GE(r["min_alpha_s"].get<double>(), -1e-8);
  // and the conservative form still carries the weight (0.4 s window: ~1 % noise)
  EXPECT_NEAR(r["dp_over_weight"].get<double>(), 1.0, 0.03);
}

// A run that becomes non-finite stops with what it measured (the standard: a crash mid-run leaves
// earlier output intact): before, the scene threw and the whole run, series and statistics, was lost
// (the 30 x 200 default bed at t = 4.97 s of 6). A 100 m/s inlet into a 4 x 12 box blows up in ~0.05 s
// with the unbounded continuity (packing_limiter false: alpha_s passes alpha_max within 0.01 s and
// reaches 1.5 by 0.05 s; with the packing limit the same box stays finite to 0.8 s).
TEST(TfmBubblingBed, NonFiniteRunStopsAndKeepsItsStatistics) {
  const double t_end = 0.8;
  const harness::RunOutput out = harness::run_scene(harness::resolve_scene(
      {{"scene", "tfm_bubbling_bed"}, {"width", 0.0375}, {"height", 0.25}, {"bed_height", 0.125}, {"nx", 4},
       {"ny", 12}, {"t_end", t_end}, {"t_start_stats", 0.01}, {"probe_heights", {0.05}}, {"u_inlet", 100.0},
       {"packing_limiter", false}}));
  const auto& s = out.summary;
  EXPECT_FALSE(s["complete"].get<bool>());
  EXPECT_FALSE(s["all_checks_pass"].get<bool>());
  const auto& r = s["results"];
  ASSERT_TRUE(r.contains("non_finite_at_s"));
  const double t_nf = r["non_finite_at_s"].get<double>();
  EXPECT_GT(t_nf, 0.01);
  EXPECT_LT(t_nf, t_end);
  EXPECT_NE(r["stopped_reason"].get<std::string>().find("non-finite"), std::string::npos);
  // the statistics of the finite part are there, and finite
  ASSERT_TRUE(r.contains("pressure_drop"));
  EXPECT_GE(r["pressure_drop"]["samples"].get<double>(), 4);
  EXPECT_TRUE(std::isfinite(r["pressure_drop"]["mean"].get<double>()));
  bool found = false;
  for (const auto& c : s["checks"])
    if (c["name"].get<std::string>().find("solution finite") != std::string::npos) {
      found = true;
      EXPECT_FALSE(c["pass"].get<bool>());
    }
  EXPECT_TRUE(found);
  EXPECT_FALSE(out.series_csv.empty());
}
