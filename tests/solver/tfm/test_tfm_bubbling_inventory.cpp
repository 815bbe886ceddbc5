// tfm_bubbling_bed: the initial bed holds alpha_bed * bed_height of solids per area exactly when the
// bed surface cuts a cell (the DEM-match bed of bubbling_tfm_vs_cfd_dem has a 23.8 mm bed on
// 2.5 mm rows; a whole-cell fill gave it 10 rows, +5 % solids, so +5 % weight over its CFD-DEM twin).
#include <gtest/gtest.h>

#include <cmath>

#include "ktgf/harness/run.hpp"

namespace harness = ktgf::harness;

TEST(TfmBubblingBed, InventoryMatchesBedHeightWhenTheSurfaceCutsACell) {
  const double h0 = 0.0238, alpha0 = 0.55, dy = 0.1 / 40;
  const harness::RunOutput out = harness::run_scene(harness::resolve_scene(
      {{"scene", "tfm_bubbling_bed"}, {"nx", 4}, {"ny", 40}, {"width", 0.01}, {"height", 0.1}, {"d_p", 1e-3},
       {"u_inlet", 1.2}, {"bed_height", h0}, {"alpha_bed", alpha0}, {"t_end", 0.02}, {"t_start_stats", 0.01},
       {"sample_dt", 0.002}, {"probe_heights", {0.01}}}));
  ASSERT_TRUE(out.summary["complete"].get<bool>());
  const auto& r = out.summary["results"];
  // time-mean solids volume per area from the mean profile (solids are conserved to round-off)
  double vol = 0;
  for (const auto& row : r["profile_vs_height"]) vol += row["alpha_s_mean"].get<double>() * dy;
  EXPECT_NEAR(vol, alpha0 * h0, 1e-9 * alpha0 * h0);
  // the shared statistics: within-cell and streaming theta reported separately
  EXPECT_GT(r["theta_mean_in_bed"].get<double>(), 0.0);
  EXPECT_TRUE(r.contains("theta_streaming_in_bed"));
  EXPECT_TRUE(r.contains("definitions"));
}
