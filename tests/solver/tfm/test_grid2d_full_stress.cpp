// solids_full_stress (grid2d.hpp): the solids shear stress as div(mu_s (grad u + grad u^T - 2/3 div u I))
// instead of div(mu_s grad u). The added part is a sum of face differences, so over the domain it
// telescopes to its flux through the bottom and top rows (MomentumBudget2D full_stress_solids vs
// full_stress_solids_ends); the bubbling box's mixture budget closes; the option is not a no-op;
// the scene key is validated; the lagged-neighbour split stays bounded (its pseudo-mass S).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "ktgf/harness/run.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"
#include "support/grid2d_box.hpp"
#include "support/scene_run.hpp"

using namespace ktgf;
using namespace ktgf::solver::tfm;
namespace harness = ktgf::harness;
using harness::json;

namespace {

// over the run: the worst |full_stress_solids - full_stress_solids_ends| per step, relative to the largest
// |full_stress_solids| of the run (which must be > 0: the term is active), and the largest |v_s|
void telescoping(bool no_slip, bool implicit_viscous, double* worst, double* largest, double* v_max) {
  Grid2DSetup s = test::theta_box(10, 40, 0.05, 0.2);
  s.u_inlet = 0.3;
  s.solids_no_slip = no_slip;
  s.solids_full_stress = true;
  s.solids_viscous_implicit = implicit_viscous;
  Grid2D g(s);
  g.initialise(test::bubbling_fill(g), 1e-4);
  double diff = 0;
  *largest = 0, *v_max = 0;
  for (int n = 0; n < 200; ++n) {
    (void)g.step(s.dt_max);
    const MomentumBudget2D& b = g.momentum_budget();
    diff = std::max(diff, std::abs(b.full_stress_solids - b.full_stress_solids_ends));
    *largest = std::max(*largest, std::abs(b.full_stress_solids));
    ASSERT_TRUE(std::isfinite(b.full_stress_solids)) << n;
    for (double v : g.v_s()) *v_max = std::max(*v_max, std::abs(v));
  }
  for (double v : g.v_s()) ASSERT_TRUE(std::isfinite(v));
  *worst = diff / std::max(*largest, 1e-300);
}

}  // namespace

TEST(TfmFullStress, AddedStressTelescopesToTheBottomAndTopRows) {
  // the added stress summed over the internal y-faces equals its flux through the bottom and top rows
  // (no side-wall part: u_s = 0 along a wall), with free-slip and no-slip solids walls, lagged and
  // implicit viscous neighbours
  for (bool implicit_viscous : {false, true})
    for (bool no_slip : {false, true}) {
      double worst = 0, largest = 0, v_max = 0;
      telescoping(no_slip, implicit_viscous, &worst, &largest, &v_max);
      EXPECT_LT(worst, 1e-10) << no_slip << implicit_viscous;
      EXPECT_GT(largest, 0.0) << no_slip << implicit_viscous;
    }
}

TEST(TfmFullStress, TheBubblingBoxStaysBoundedWithLaggedNeighbours) {
  // The box at dt_max (5e-4 s; h = 5 mm): the explicit cross parts next to explicit (lagged) viscous
  // neighbours grew without the pseudo-mass S (|v_s| > 10 m/s at step 72; Grid2DSetup::solids_full_stress).
  // Bound: the solids cannot outrun the gas by far: |v_s| < 2 m/s (inflow 0.3 m/s; with S the run's
  // largest over these 200 steps is 0.24 m/s lagged, 0.21 implicit).
  for (bool implicit_viscous : {false, true}) {
    double worst = 0, largest = 0, v_max = 0;
    telescoping(true, implicit_viscous, &worst, &largest, &v_max);
    EXPECT_LT(v_max, 2.0) << implicit_viscous;
  }
}

TEST(TfmFullStress, BubblingBoxBudgetClosesAndTheFormMatters) {
  json user = {{"scene", "tfm_bubbling_bed"}, {"nx", 12}, {"ny", 40}, {"width", 0.12}, {"height", 0.4},
               {"bed_height", 0.2}, {"t_end", 0.6}, {"t_start_stats", 0.2}, {"probe_heights", {0.05, 0.1}},
               {"solids_no_slip", true}};
  std::map<std::string, json> res;
  for (const char* form : {"laplacian", "full"}) {
    user["solids_stress"] = form;
    res[form] = harness::run_scene(harness::resolve_scene(user)).summary["results"];
    const json& b = res[form]["momentum_budget_over_weight"];
    EXPECT_LT(std::abs(b["correction"].get<double>()), 1e-3) << form;
    EXPECT_NEAR(res[form]["dp_over_weight"].get<double>(), 1.0, 0.05) << form;
  }
  EXPECT_NE(res["laplacian"]["pressure_drop"]["std"].get<double>(), res["full"]["pressure_drop"]["std"].get<double>());
  const std::string e = test::scene_error({{"scene", "tfm_bubbling_bed"}, {"solids_stress", "tensor"}});
  EXPECT_NE(e.find("solids_stress: 'tensor'"), std::string::npos) << e;
}
