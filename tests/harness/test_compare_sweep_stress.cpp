// ktgf sweep (observed orders of the two-fluid time schemes and of the DEM restitution against
// their exact references) and ktgf stress (every point recorded, none crashes the harness).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "ktgf/harness/compare.hpp"

using namespace ktgf::harness;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ktgf_test_sweep_" + name);
  fs::remove_all(d);
  return d;
}
const fs::path comparisons = fs::path(KTGF_SOURCE_DIR) / "harness" / "comparisons";
}  // namespace

TEST(Sweep, TwoFluidCoolingOrdersAgainstHaff) {
  // Backward Euler is first order, BDF2 second order (the scheme's design orders): the
  // least-squares slope of log(error) on log(dt) over the shipped ladder.
  const fs::path dir = temp_dir("tfm");
  const json rep = run_sweep(read_json_file(comparisons / "sweep_tfm_hcs_dt.json"), comparisons, dir);
  ASSERT_EQ(rep["schema"], "ktgf.sweep/1");
  ASSERT_EQ(rep["metrics"].size(), 2u);
  EXPECT_NEAR(rep["metrics"][0]["observed_order"].get<double>(), 1.0, 0.1);
  EXPECT_NEAR(rep["metrics"][1]["observed_order"].get<double>(), 2.0, 0.15);
  EXPECT_TRUE(rep["pass"].get<bool>());
  EXPECT_EQ(rep["rungs"].size(), 5u);
  EXPECT_DOUBLE_EQ(rep["rungs"][0]["x"].get<double>(), 4e-4);  // x = the finest dt of each rung's ladder
  EXPECT_TRUE(fs::exists(dir / "sweep.json"));
  EXPECT_TRUE(fs::exists(dir / "convergence.svg"));
  EXPECT_TRUE(fs::exists(dir / "work_precision.svg"));
}

TEST(Sweep, DemRestitutionFirstOrderInDtOverTcFromTheCommandLine) {
  // The half-step dashpot velocity and the contact onset between steps: O(dt/t_c).
  const fs::path dir = temp_dir("dem");
  std::ostringstream out, err;
  const int rc = cmd_sweep({(fs::path(KTGF_SOURCE_DIR) / "harness" / "scenes" / "dem_binary_collision.json").string(),
                            "--param", "contact.steps_per_contact", "--values", "[20, 40, 80, 160]", "--x", "inverse",
                            "--metric", "results.sweep[0].e_measured", "--reference", "config.contact.e", "--set",
                            "steps_per_contact_sweep=[]", "--expected-order", "1", "--out", dir.string()},
                           out, err);
  EXPECT_EQ(rc, 0) << err.str() << out.str();
  const json rep = read_json_file(dir / "sweep.json");
  EXPECT_NEAR(rep["metrics"][0]["observed_order"].get<double>(), 1.0, 0.2) << out.str();
  // finest rung: restitution error below 1e-3 (README: 3.4e-5 at t_c/500)
  EXPECT_LT(rep["metrics"][0]["rungs"][3]["error"].get<double>(), 1e-3);
}

TEST(Sweep, BadInputNamesTheKey) {
  json s = read_json_file(comparisons / "sweep_tfm_hcs_dt.json");
  s["metrics"][0]["reference"] = "coarsest";
  try {
    run_sweep(s, comparisons, temp_dir("bad"));
    FAIL() << "accepted a bad reference";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("metrics[0].reference"), std::string::npos) << e.what();
  }
  s = read_json_file(comparisons / "sweep_tfm_hcs_dt.json");
  s["values"] = json::array({json::array({1e-4, 2e-4}), json::array({5e-5, 2.5e-5})});
  try {
    run_sweep(s, comparisons, temp_dir("bad"));
    FAIL() << "accepted an increasing ladder";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("values[0] (dt_ladder = [0.0001,0.0002]): dt_ladder[1]"), std::string::npos)
        << e.what();
  }
}

TEST(Sweep, FullBlockReplacesTheQuickKeysOnlyWhenAsked) {
  const json s = {{"scene", "x.json"}, {"values", {1, 2}}, {"full", {{"values", {3, 4, 5}}, {"set", {{"t_end", 4.0}}}}}};
  const json quick = with_full_block(s, false), full = with_full_block(s, true);
  EXPECT_EQ(quick["values"], json({1, 2}));
  EXPECT_FALSE(quick.contains("full"));
  EXPECT_FALSE(quick.contains("set"));
  EXPECT_EQ(full["values"], json({3, 4, 5}));
  EXPECT_EQ(full["set"]["t_end"], 4.0);
  EXPECT_FALSE(full.contains("full"));
  EXPECT_THROW(with_full_block(json{{"full", 3}}, true), std::exception);
  // the command line: --full on a scene file (no ladder) is refused with the reason
  std::ostringstream out, err;
  EXPECT_EQ(cmd_sweep({(fs::path(KTGF_SOURCE_DIR) / "harness" / "scenes" / "tfm_hcs.json").string(), "--full"}, out, err), 1);
  EXPECT_NE(err.str().find("--full takes a sweep file"), std::string::npos) << err.str();
}

TEST(Stress, EveryPointRecordedNoneCrashes) {
  // Sedimentation: a suspension, a refused dense start (past alpha_min_friction) and a point cut
  // by the time limit: each one a record, the harness goes on.
  const fs::path dir = temp_dir("stress");
  json spec = {{"scene", "tfm_sedimentation.json"},
               {"set", {{"cells", 40}, {"fraction_fallen", 0.1}}},
               {"grid", {{{"key", "alpha_s"}, {"values", {0.1, 0.6}}}, {{"key", "cfl"}, {"values", {0.2, 1.0}}}}},
               {"max_seconds", 20}};
  const json rep = run_stress(spec, comparisons, dir);
  ASSERT_EQ(rep["points"].size(), 4u);
  for (const auto& p : rep["points"]) {
    if (p["point"]["alpha_s"] == 0.6) {
      EXPECT_EQ(p["status"], "rejected");
      EXPECT_NE(p["message"].get<std::string>().find("alpha_s"), std::string::npos) << p.dump();
    } else {
      EXPECT_TRUE(p["finite"].get<bool>()) << p.dump();
      EXPECT_TRUE(p["bounded"].get<bool>()) << p.dump();
      EXPECT_TRUE(p["conservative"].get<bool>()) << p.dump();
      EXPECT_EQ(p["reached"], 1.0);
    }
  }
  EXPECT_TRUE(fs::exists(dir / "stress.json"));
  EXPECT_TRUE(fs::exists(dir / "stress_map.svg"));
  // a point that runs out of time: incomplete, with how far it got
  json slow = {{"scene", "dem_hcs.json"},
               {"set", {{"n_particles", 1000}, {"t_end_over_tau", 3.0}}},
               {"grid", {{"alpha_s", {0.1}}}},
               {"time_column", "t_over_tau"},
               {"t_end_path", "config.t_end_over_tau"},
               {"max_seconds", 0.5}};
  const json r2 = run_stress(slow, comparisons, temp_dir("slow"));
  const auto& p = r2["points"][0];
  EXPECT_EQ(p["status"], "incomplete") << p.dump();
  EXPECT_FALSE(p["complete"].get<bool>());
  if (p["reached"].is_number()) {
    EXPECT_GE(p["reached"].get<double>(), 0.0);
    EXPECT_LT(p["reached"].get<double>(), 1.0);
  }
}

TEST(Stress, StiffDragPointsRecordTheirStepOverTauP) {
  // 5 um particles in the scene's gas (mu_g = 1.8e-5 Pa s): Stokes tau_p = 2500 (5e-6)^2 / (18 1.8e-5)
  // = 1.929e-4 s. dt_max = 1.929e-5 s and 1.929 s: the solver's step is 0.1 tau_p and (CFL 1 on 20 cells of 25 mm, u ~ 1.9e-3 m/s:
  // the CFL bound is ~13 s) 1e4 tau_p; both runs stay finite, bounded and conservative.
  const double tau_p = 2500 * 5e-6 * 5e-6 / (18 * 1.8e-5);
  json spec = {{"scene", "tfm_sedimentation.json"},
               {"set", {{"cells", 20}, {"d_p", 5e-6}, {"fraction_fallen", 0.002}, {"cfl", 1.0}, {"samples", 4},
                        {"tol_mass", 1e-11}}},
               {"grid", {{"dt_max", {0.1 * tau_p, 1e4 * tau_p}}}},
               {"record", {"results.dt_stable_over_tau_p", "results.no_such_result"}},
               {"max_seconds", 20}};
  const json rep = run_stress(spec, comparisons, temp_dir("stiff"));
  ASSERT_EQ(rep["points"].size(), 2u);
  const double expect[] = {0.1, 1e4};
  for (int i = 0; i < 2; ++i) {
    const auto& p = rep["points"][i];
    EXPECT_TRUE(p["finite"].get<bool>()) << p.dump();
    EXPECT_TRUE(p["bounded"].get<bool>()) << p.dump();
    EXPECT_TRUE(p["conservative"].get<bool>()) << p.dump();
    EXPECT_NEAR(p["recorded"]["results.dt_stable_over_tau_p"].get<double>(), expect[i], 1e-3 * expect[i]) << p.dump();
    EXPECT_TRUE(p["recorded"]["results.no_such_result"].is_null());  // absent: null, not an error
  }
  // a record entry that is not a path string is an error naming the key
  spec["record"] = {1};
  try {
    (void)run_stress(spec, comparisons, temp_dir("stiff_bad"));
    ADD_FAILURE() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("record[0]"), std::string::npos) << e.what();
  }
}
