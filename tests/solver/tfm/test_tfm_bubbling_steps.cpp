// tfm_bubbling_bed with the flux-form solids convection and the viscous lag correction
// (grid2d_momentum.cpp): the near-empty faces above the bed (dilute viscosity D >> their inertia a)
// must not keep undamped checkerboard noise. Uncapped, the correction left |z|^2 = D / (a + D) ~ 1 for
// that mode there: the CFL step collapsed on spurious face velocities (this bed: 8869 steps for
// 0.8 s instead of 1600, alpha_s down to -9.6e-6). The cap C = min(D, (a + D) / 2) on faces with
// alpha_s < 0.01 damps it by |z|^2 <= 1/2: the step stays at dt_max and alpha_s >= 0 to round-off.
#include <gtest/gtest.h>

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
