// The fluidised 1D CFD-DEM beds (issue 6) on their validation-quick versions: above U_mf the gas
// pressure drop carries the buoyant bed weight within the scene's tol_weight, the floor takes
// less than that, and the particles' momentum balance (gas dp + floor - lid - momentum rate =
// weight) closes within tol_balance, recomputed here from the reported terms. Each run ~5 s (Release).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ktgf/harness/io.hpp"
#include "ktgf/harness/run.hpp"

using ktgf::harness::json;

namespace {

json run(json user) {
  const ktgf::harness::RunOutput out = ktgf::harness::run_scene(ktgf::harness::resolve_scene(user));
  EXPECT_TRUE(out.summary["complete"].get<bool>());
  for (const auto& c : out.summary["checks"])
    EXPECT_TRUE(c["pass"].get<bool>()) << c["name"] << ": measured " << c["measured"] << " reference "
                                       << c["reference"] << " tol " << c["tolerance"];
  return out.summary;
}

double d(const json& j, const char* k) { return j.at(k).get<double>(); }

/// The balance terms of a run record: dp + floor - lid - rate over the weight, and the floor share.
void expect_balance(const json& r, double tol_weight, double tol_balance, const std::string& what) {
  const double w = d(r, "bed_weight_per_area");
  ASSERT_GT(w, 0.0);
  const double dp = d(r, "pressure_drop_minus_head"), fl = d(r, "floor_load_per_area"), lid = d(r, "lid_load_per_area"),
               rate = d(r, "momentum_rate_per_area");
  EXPECT_NEAR(dp / w, 1.0, tol_weight) << what << ": the gas carries the weight";
  EXPECT_GE(fl, 0.0) << what;
  EXPECT_LT(fl / w, tol_weight) << what << ": the floor takes little of the fluidised bed";
  EXPECT_NEAR((dp + fl - lid - rate) / w, 1.0, tol_balance) << what << ": momentum balance incl. the floor load";
  EXPECT_NEAR((dp + fl - lid - rate) / w, d(r, "momentum_balance_over_weight"), 1e-12) << what;
}

}  // namespace

// The packed-bed ladder of the validation quick version: fixed-bed points (Ergun) and 1.25 U_mf.
TEST(CfdDemBeds, PackedBedFluidisedCarriesTheWeight) {
  const json s = run({{"scene", "cfd_dem_packed_bed"},
                      {"n_particles", 600},
                      {"width_over_d", 5.0},
                      {"t_settle", 0.2},
                      {"u_over_umf", {0.3, 0.6, 1.25}},
                      {"throughput_gas_steps", 2}});
  const json& runs = s["results"]["runs"];
  ASSERT_EQ(runs.size(), 3u);
  const json& fl = runs[2];
  EXPECT_DOUBLE_EQ(d(fl, "u_over_umf_predicted"), 1.25);
  expect_balance(fl, 0.05, 0.03, "1.25 U_mf");
  // the fixed-bed points: the floor carries weight - dp (no gas-carried weight missing)
  for (int i = 0; i < 2; ++i) {
    const json& r = runs[std::size_t(i)];
    EXPECT_NEAR(d(r, "pressure_drop_minus_head") / d(r, "ergun_sum"), 1.0, 0.05) << "Ergun, point " << i;
    EXPECT_NEAR(d(r, "momentum_balance_over_weight"), 1.0, 0.03) << "point " << i;
  }
  EXPECT_NEAR(d(s["results"], "u_mf_observed") / d(s["results"], "u_mf_predicted"), 1.0, 0.1);
}

// The observed U_mf against the prediction from this run's own packing, for a seed whose bed packs
// denser than the others: with the former prediction (catalogue balance at alpha_s = V_s / (A 2<y>_V))
// seed 2 gave +12.2 % (seeds 1, 3, 4: +6.7..+6.9 %). The prediction over the settled face voidage
// (u_mf_predicted) must hold within tol_umf = 5 % (checked by run()); the half-height bed-average
// alpha_s must agree with the interior cells' mean within 0.02 (a loose floor / surface only), and
// the catalogue's uniform balance at it lies below the profile's prediction (the smeared surface).
TEST(CfdDemBeds, PackedBedObservedUmfFromItsOwnPacking_Seed2) {
  const json s = run({{"scene", "cfd_dem_packed_bed"},
                      {"seed", 2},
                      {"n_particles", 600},
                      {"width_over_d", 5.0},
                      {"t_settle", 0.2},
                      {"u_over_umf", {0.3, 0.6, 1.25}},
                      {"throughput_gas_steps", 2}});
  const json& r = s["results"];
  EXPECT_NEAR(d(r, "u_mf_observed") / d(r, "u_mf_predicted"), 1.0, 0.05);
  EXPECT_GT(d(r, "u_mf_predicted"), d(r, "u_mf_catalogue_uniform"));
  EXPECT_NEAR(d(r, "bed_solids_fraction_average"), d(r, "bed_solids_fraction_interior_cells"), 0.02);
}

TEST(CfdDemBeds, BinaryBedFluidisedCarriesTheWeight) {
  const json s = run({{"scene", "cfd_dem_binary_bed"},
                      {"n_particles", 300},
                      {"width_over_d", 5.0},
                      {"t_settle", 0.2},
                      {"u_over_umf_heavy", 1.5},
                      {"throughput_gas_steps", 2}});
  const json& r = s["results"];
  expect_balance(r["momentum_balance"], 0.05, 0.03, "binary bed at 1.5 U_mf,heavy");
  EXPECT_GT(d(r, "segregation_index_fluidised_mean") - d(r, "segregation_index_settled"), 0.1);
  EXPECT_LT(d(r["pressure_drop_series"], "std_over_weight"), 0.15) << "the 8 d tall 1D bed does not slug";
}

// Where the full binary bed's missing weight went (dp -5.4 % with 2000 particles in an 8 d column):
// a 1D bed 24 d tall slugs - the dp swings by ~0.2 W, the bed lands on the floor in most gas steps
// and the floor's contact load is the weight the gas does not carry (dp + floor = weight within the
// balance). Here 800 particles in a 5 d column (the same 24 d height; 0.8 s fluidised): the
// scene's slugging guard (dp std < 0.15 W) must flag it, and the floor must carry > 3 % of W.
// Measured: dp std 0.18 W at 5.4 Hz, floor 5.0 % of W (on the floor in 62 % of the gas steps).
TEST(CfdDemBeds, TallBinaryBedSlugsAndTheFloorTakesTheMissingWeight) {
  const ktgf::harness::RunOutput out = ktgf::harness::run_scene(ktgf::harness::resolve_scene(
      {{"scene", "cfd_dem_binary_bed"},
       {"n_particles", 800},
       {"width_over_d", 5.0},
       {"t_settle", 0.2},
       {"t_fluidise", 0.8},
       {"u_over_umf_heavy", 1.5},
       {"throughput_gas_steps", 2}}));
  ASSERT_TRUE(out.summary["complete"].get<bool>());
  const json& r = out.summary["results"];
  bool flagged = false;
  for (const auto& c : out.summary["checks"])
    if (c["name"].get<std::string>().find("does not slug") != std::string::npos) flagged = !c["pass"].get<bool>();
  EXPECT_TRUE(flagged) << "dp std / W = " << r["pressure_drop_series"]["std_over_weight"];
  const json& mb = r["momentum_balance"];
  EXPECT_GT(d(mb, "floor_load_over_weight"), 0.03);
  EXPECT_GT(d(r["floor_contact"], "loaded_fraction_of_gas_steps"), 0.3);
  EXPECT_NEAR(d(mb, "momentum_balance_over_weight"), 1.0, 0.03) << "the weight is not lost: the floor has it";
}

// The full scene file keeps the validation-quick bed's height (particles per column cross-section in
// d^2: 2000 / 13^2 = 11.8 vs 300 / 5^2 = 12): the full run differs by sample size, not by a taller
// (slugging) 1D bed.
TEST(CfdDemBeds, FullBinaryBedHasTheQuickBedsHeight) {
  const json f = ktgf::harness::read_json_file(std::string(KTGF_SOURCE_DIR) + "/harness/scenes/cfd_dem_binary_bed.json");
  const double per_area = f.at("n_particles").get<double>() / std::pow(f.at("width_over_d").get<double>(), 2);
  EXPECT_NEAR(per_area / (300.0 / 25.0), 1.0, 0.05);
}
