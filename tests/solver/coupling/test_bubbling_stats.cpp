// The shared bubbling-bed statistics (harness/src/run/bubbling_common.hpp) that both
// cfd_dem_bubbling_bed and tfm_bubbling_bed report, so the TFM-vs-CFD-DEM comparison measures the
// same thing on both sides: bed height, weight between the taps, within-cell vs streaming theta.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../../../harness/src/run/bubbling_common.hpp"

namespace bb = ktgf::harness::run::bubbling;

// Hand calculation: rows 0.5, 0.5, 0.3, 0 (dy = 1 cm), level 0.1: row 2 is the highest at or above
// the level; the crossing lies (0.3 - 0.1) / (0.3 - 0) = 2/3 of a row above its centre: 2.5 + 0.667.
TEST(BubblingStats, BedHeightHandCalculation) {
  const std::vector<double> rows{0.5, 0.5, 0.3, 0.0};
  EXPECT_NEAR(bb::bed_height(rows, 0.01, 0.1), 0.01 * (2.5 + 2.0 / 3.0), 1e-15);
  // the top row at the level: the column height; nothing above the level: 0
  EXPECT_DOUBLE_EQ(bb::bed_height(std::vector<double>{0.5, 0.2}, 0.01, 0.1), 0.02);
  EXPECT_DOUBLE_EQ(bb::bed_height(std::vector<double>{0.05, 0.0}, 0.01, 0.1), 0.0);
}

// Hand calculation of the OpenFOAM peer's definition (postprocess.py): rows 0.5, 0.5, 0.3, 0 (dy = 1 cm)
// hold 1.3 row-volumes; 95 % = 1.235 is reached in row 2, 0.235 / 0.3 of the way up it: 2.7833 cm.
TEST(BubblingStats, BedHeightSolidsFractionHandCalculation) {
  const std::vector<double> rows{0.5, 0.5, 0.3, 0.0};
  EXPECT_NEAR(bb::bed_height_solids_fraction(rows, 0.01, 0.95), 0.01 * (2.0 + 0.235 / 0.3), 1e-15);
  // uniform column: 95 % of its height; all solids in the bottom row: 95 % of that row; empty: 0
  EXPECT_NEAR(bb::bed_height_solids_fraction(std::vector<double>(10, 0.4), 0.01, 0.95), 0.095, 1e-15);
  EXPECT_NEAR(bb::bed_height_solids_fraction(std::vector<double>{0.6, 0.0, 0.0}, 0.01, 0.95), 0.0095, 1e-15);
  EXPECT_DOUBLE_EQ(bb::bed_height_solids_fraction(std::vector<double>(3, 0.0), 0.01, 0.95), 0.0);
}

// Uniform alpha between the tap centres: (rho_s - rho_g) g alpha (ny - 1) dy + rho_g g (ny - 1) dy.
TEST(BubblingStats, WeightBetweenTapsUniformColumn) {
  const std::vector<double> rows(10, 0.4);
  const double w = bb::weight_between_taps(rows, 0.002, 2500, 1.2, 9.81);
  EXPECT_NEAR(w, (2500 - 1.2) * 9.81 * 0.4 * 9 * 0.002 + 1.2 * 9.81 * 9 * 0.002, 1e-12);
  // the half rows below the bottom tap and above the top tap do not count
  std::vector<double> r2 = rows;
  r2[0] = 0.6;
  EXPECT_NEAR(bb::weight_between_taps(r2, 0.002, 2500, 1.2, 9.81) - w, (2500 - 1.2) * 9.81 * 0.5 * 0.2 * 0.002, 1e-12);
}

// A 2 x 2 bed whose cell-mean velocity flips between +a and -a in time (streaming) while every
// cell holds the within-cell theta T0: the two parts come out separate, T0 and (a^2 + 0) / 3.
TEST(BubblingStats, StreamingAndWithinCellPartsSeparate) {
  const double T0 = 2e-3, a = 0.3;
  bb::BedStatistics st(2, 2, 0.01, 0.01, 0.1, {0.005});
  const std::vector<double> alpha(4, 0.5), th(4, T0), v(4, 0.0);
  for (int n = 0; n < 100; ++n) {
    const std::vector<double> u(4, n % 2 ? a : -a);
    bb::BedSample s;
    s.alpha = alpha, s.w = alpha, s.theta = th, s.u = u, s.v = v, s.dp = 100, s.weight = 100;
    st.add(0.01 * n, s);
  }
  ktgf::harness::json r;
  st.write(r, 0.01);
  EXPECT_NEAR(r["theta_mean_in_bed"].get<double>(), T0, 1e-15);
  EXPECT_NEAR(r["theta_streaming_in_bed"].get<double>(), a * a / 3, 1e-14);
  EXPECT_NEAR(r["bed_height_of_mean_profile"].get<double>(), 0.02, 1e-15);  // the top row holds solids
}

// Solids weighting: a bubble cell (w = 1e-4) at theta = 1 m^2/s^2 next to emulsion cells at 1e-3
// moves the bed theta by ~w theta / sum w = 3e-5 only; the unweighted cell mean would be 0.25.
TEST(BubblingStats, ThetaIsSolidsWeighted) {
  bb::BedStatistics st(2, 2, 0.01, 0.01, 0.1, {});
  const std::vector<double> alpha{0.5, 1e-4, 0.5, 0.5}, th{1e-3, 1.0, 1e-3, 1e-3}, z(4, 0.0);
  bb::BedSample s;
  s.alpha = alpha, s.w = alpha, s.theta = th, s.u = z, s.v = z;
  for (int n = 0; n < 10; ++n) st.add(n, s);
  ktgf::harness::json r;
  st.write(r, 1.0);
  const double expect = (1.5 * 1e-3 + 1e-4 * 1.0) / (1.5 + 1e-4);
  EXPECT_NEAR(r["theta_mean_in_bed"].get<double>(), expect, 1e-15);
  EXPECT_LT(r["theta_mean_in_bed"].get<double>(), 1.1e-3);
  EXPECT_DOUBLE_EQ(r["theta_streaming_in_bed"].get<double>(), 0.0);
}

// lateral_profile_bed: per column over the bed rows, the time-mean alpha_s and the solids-weighted
// vertical velocity sum(w v) / sum(w). Column 0 alternates between alpha 0.5 rising at +0.2 m/s and
// alpha 0.1 falling at -0.2 m/s: (0.5 * 0.2 - 0.1 * 0.2) / (0.5 + 0.1) = +0.1333 m/s (the unweighted
// mean would be 0), alpha_s mean 0.3; column 1 stays at alpha 0.5, descending at -0.05 m/s.
TEST(BubblingStats, LateralProfileCarriesTheSolidsWeightedCirculation) {
  bb::BedStatistics st(2, 2, 0.01, 0.01, 0.1, {});
  for (int n = 0; n < 10; ++n) {
    const bool up = n % 2 == 0;
    const double a0 = up ? 0.5 : 0.1, v0 = up ? 0.2 : -0.2;
    const std::vector<double> alpha{a0, 0.5, a0, 0.5}, v{v0, -0.05, v0, -0.05}, z(4, 0.0), th(4, 1e-3);
    bb::BedSample s;
    s.alpha = alpha, s.w = alpha, s.theta = th, s.u = z, s.v = v;
    st.add(n, s);
  }
  ktgf::harness::json r;
  st.write(r, 1.0);
  const auto& lat = r["lateral_profile_bed"];
  ASSERT_EQ(lat.size(), 2u);
  EXPECT_NEAR(lat[0]["x"].get<double>(), 0.005, 1e-15);
  EXPECT_NEAR(lat[0]["alpha_s_mean"].get<double>(), 0.3, 1e-15);
  EXPECT_NEAR(lat[0]["v_s_solids_weighted"].get<double>(), (0.5 * 0.2 - 0.1 * 0.2) / 0.6, 1e-15);
  EXPECT_NEAR(lat[1]["alpha_s_mean"].get<double>(), 0.5, 1e-15);
  EXPECT_NEAR(lat[1]["v_s_solids_weighted"].get<double>(), -0.05, 1e-15);
}
