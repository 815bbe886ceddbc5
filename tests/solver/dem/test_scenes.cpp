// Scenes through `ktgf run`'s entry point on small versions: each scene's checks compare with
// the analytic reference (tolerances stated in the scene kinds); strict configuration.
#include <gtest/gtest.h>

#include "ktgf/harness/run.hpp"
#include "support/scene_run.hpp"

using namespace ktgf::harness;

using ktgf::test::run_checked;

TEST(Scenes, WallDropApexHeights3D) {
  const json s = run_checked({{"scene", "dem_wall_drop"}, {"bounces", 3}});
  EXPECT_EQ(s["results"]["apex"].size(), 3u);
}

TEST(Scenes, WallDropApexHeights2D) { run_checked({{"scene", "dem_wall_drop"}, {"dimension", 2}, {"bounces", 3}, {"contact", {{"k_n", 1e7}}}}); }

TEST(Scenes, SlidingSphereStartsToRoll) {
  const json s = run_checked({{"scene", "dem_sliding_roll"}});
  EXPECT_NEAR(s["results"]["v_roll_measured"].get<double>(), 5.0 / 7.0, 5e-3);
}

TEST(Scenes, SlidingDiscStartsToRoll2D) {
  const json s = run_checked({{"scene", "dem_sliding_roll"}, {"dimension", 2}});
  EXPECT_NEAR(s["results"]["v_roll_measured"].get<double>(), 2.0 / 3.0, 5e-3);
}

TEST(Scenes, BinaryCollisionUnequalMassesKineticEnergyLoss) {
  run_checked({{"scene", "dem_binary_collision"},
               {"radius_b", 1e-3},
               {"density_b", 7800.0},
               {"contact", {{"e", 0.6}}},
               {"steps_per_contact_sweep", json::array({50.0})}});
}

// Haff's law on a small box: 343 spheres to t = 0.5 tau (tolerances of the scene: 5%).
TEST(Scenes, HomogeneousCoolingFollowsHaff) {
  const json s = run_checked({{"scene", "dem_hcs"}, {"n_particles", 343}, {"t_end_over_tau", 0.5}});
  EXPECT_GT(s["results"]["collisions"].get<double>(), 343.0);
}

// The same box on an OpenMP team of two (contact.threads): the same physics (statistically; the
// pair order of the force sums differs) and the energy books close.
TEST(Scenes, HomogeneousCoolingOnTwoThreadsFollowsHaff) {
  const json s = run_checked({{"scene", "dem_hcs"}, {"n_particles", 343}, {"t_end_over_tau", 0.5},
                              {"contact", {{"threads", 2}}}});
  EXPECT_GT(s["results"]["collisions"].get<double>(), 343.0);
}

// The spatial sort at every neighbour rebuild vs never (contact.sort_every; dem_hcs's default is
// 10): both follow Haff within the scene's tolerances, and the final temperatures agree within
// the same 5 % (the sort reorders the force sums: round-off, amplified by the gas's chaos).
TEST(Scenes, HomogeneousCoolingSortedOrNotSamePhysics) {
  const json a = run_checked({{"scene", "dem_hcs"}, {"n_particles", 343}, {"t_end_over_tau", 0.5},
                              {"contact", {{"sort_every", 0}}}});
  const json b = run_checked({{"scene", "dem_hcs"}, {"n_particles", 343}, {"t_end_over_tau", 0.5},
                              {"contact", {{"sort_every", 1}}}});
  const double ta = a["results"]["theta_end"], tb = b["results"]["theta_end"];
  EXPECT_NEAR(tb, ta, 0.05 * ta);
}

// contact.sort_every: only dem_hcs has it (a scene that addresses particles by index, as the
// binary collision does, would read the wrong particle after a sort); bad values name the key.
TEST(SceneConfig, SortEveryOnlyWhereSafeAndChecked) {
  try {
    resolve_scene({{"scene", "dem_binary_collision"}, {"contact", {{"sort_every", 1}}}});
    FAIL() << "dem_binary_collision accepted contact.sort_every";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("contact.sort_every: unknown key"), std::string::npos) << e.what();
  }
  for (const json& v : {json(-1), json(2.5), json("10")}) {
    try {
      run_scene(resolve_scene({{"scene", "dem_hcs"}, {"n_particles", 64}, {"contact", {{"sort_every", v}}}}));
      ADD_FAILURE() << "contact.sort_every = " << v.dump() << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("contact.sort_every"), std::string::npos) << e.what();
    }
  }
}

TEST(SceneConfig, UnknownKeyNamesItsPath) {
  try {
    resolve_scene({{"scene", "dem_wall_drop"}, {"contact", {{"k_nn", 1.0}}}});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("contact.k_nn: unknown key"), std::string::npos) << e.what();
  }
}

TEST(SceneConfig, WrongTypeNamesItsPath) {
  try {
    resolve_scene({{"scene", "dem_wall_drop"}, {"contact", {{"e", "high"}}}});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("contact.e: expected a number, got a string"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolve_scene({{"scene", "dem_no_such_scene"}}), Error);
}

TEST(SceneConfig, SetOverridesNestedKeysTypeChecked) {
  json user = {{"scene", "dem_binary_collision"}};
  apply_set(user, "contact.e=0.75");
  apply_set(user, "contact.normal=hertz");
  apply_set(user, "steps_per_contact_sweep=[20, 40]");
  const json s = resolve_scene(user);
  EXPECT_EQ(s["contact"]["e"].get<double>(), 0.75);
  EXPECT_EQ(s["contact"]["normal"].get<std::string>(), "hertz");
  EXPECT_EQ(s["steps_per_contact_sweep"].size(), 2u);
  EXPECT_EQ(s["contact"]["k_n"].get<double>(), scene_defaults("dem_binary_collision")["contact"]["k_n"].get<double>());
  json bad = {{"scene", "dem_binary_collision"}};
  apply_set(bad, "contact.e=true");
  EXPECT_THROW(resolve_scene(bad), Error);
  json bad2 = {{"scene", "dem_binary_collision"}};
  apply_set(bad2, "contact.nonsense.deep=1");
  EXPECT_THROW(resolve_scene(bad2), Error);
}

TEST(SceneConfig, InterruptLeavesIncompleteSummary) {
  std::atomic<bool> stop{true};
  const RunOutput out = run_scene(resolve_scene({{"scene", "dem_wall_drop"}}), &stop);
  EXPECT_FALSE(out.summary["complete"].get<bool>());
  EXPECT_FALSE(out.summary["all_checks_pass"].get<bool>());
}

// Poured polydisperse discs: bulk packing near random close packing (0.84 +- 3%), floor load = weight.
TEST(Scenes, PouredDiscsPackNearRandomClosePacking2D) {
  const json s = run_checked({{"scene", "dem_packing"},
                              {"dimension", 2},
                              {"n_particles", 200},
                              {"width_over_d", 15.0},
                              {"size_spread", 0.2},
                              {"contact", {{"k_n", 1e6}}}});
  EXPECT_GT(s["results"]["packing_fraction"].get<double>(), 0.78);
  EXPECT_LT(s["results"]["packing_fraction"].get<double>(), 0.88);
}

TEST(SceneConfig, NonPhysicalContactValuesAreErrorsNamingTheKey) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, double>>{
           {"e", 0.0}, {"e", 1.5}, {"k_n", -1.0}, {"steps_per_contact", 0.0}, {"mu", -0.1}, {"threads", -1.0},
           {"threads", 1.5}}) {
    try {
      run_scene(resolve_scene({{"scene", "dem_binary_collision"}, {"contact", {{key, value}}}}));
      ADD_FAILURE() << key << " = " << value << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("contact." + key), std::string::npos) << e.what();
    }
  }
}
