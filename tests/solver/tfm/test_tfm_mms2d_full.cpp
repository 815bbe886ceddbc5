// The 2D manufactured solution of the full two-fluid system (scene tfm_mms_2d_full, steady, through
// run_scene): every field's error (alpha_s, u_s, v_s, u_g, v_g, p, theta) falls at first order with
// h on a small ladder, with both solids convection forms and both solids stress forms (full, the
// default, and laplacian), and the solids volume budget closes to
// round-off; one linearised theta pass per step keeps the steady errors and the unsteady orders.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ktgf/harness/run.hpp"

using namespace ktgf;
using harness::json;

namespace {

void expect_first_order(const std::string& solids_convection, const std::string& bulk = "none",
                        const std::string& solids_viscous = "lagged", const std::string& solids_stress = "full") {
  const auto out = harness::run_scene(harness::resolve_scene({{"scene", "tfm_mms_2d_full"},
                                                              {"grid_ladder", {8, 16, 32}},
                                                              {"solids_convection", solids_convection},
                                                              {"solids_viscous", solids_viscous},
                                                              {"solids_stress", solids_stress},
                                                              {"closures", {{"bulk_viscosity", bulk}}}}));
  const json& s = out.summary;
  ASSERT_TRUE(s["complete"].get<bool>());
  for (const auto& c : s["checks"]) EXPECT_TRUE(c["pass"].get<bool>()) << c["name"] << " " << c["measured"];
  // independent of the scene's checks: each field's error ratio between 16 and 32 cells a side
  const auto& runs = s["results"]["runs"];
  ASSERT_EQ(runs.size(), 3u);
  for (const char* f : {"err_alpha_s", "err_u_s", "err_v_s", "err_u_g", "err_v_g", "err_p", "err_theta"}) {
    const double r = runs[1][f].get<double>() / runs[2][f].get<double>();
    EXPECT_GT(r, 1.74) << f;  // order >= 0.8
    EXPECT_LT(r, 5.0) << f;   // not spuriously fast (order < 2.3)
    EXPECT_LT(runs[2][f].get<double>(), 0.05) << f;
  }
  for (const auto& r : runs) {
    EXPECT_LT(std::abs(r["solids_volume_budget_error"].get<double>()), 1e-10);
    EXPECT_TRUE(r["steady_state_reached"].get<bool>());
  }
}

}  // namespace

TEST(TfmMms2dFull, EveryFieldConvergesAtFirstOrderFluxConvection) { expect_first_order("flux"); }

TEST(TfmMms2dFull, EveryFieldConvergesAtFirstOrderPlainConvection) { expect_first_order("plain"); }

// closures.bulk_viscosity = Lun: the manufactured momentum sources carry d/dx_k (lambda_s div u_s),
// the energy source lambda_s (div u_s)^2 (lambda_s ~ 0.03-0.1 Pa s here, of the order of mu_s): the
// solver's bulk stress must match them for the errors to fall at first order (without the bulk
// term in the sources: order 16 -> 32 0.04-0.16). The production lambda_s (div u_s)^2 is ~1e-4 of
// the dissipation in these fields (dropping it from the source leaves the theta error at 64 within
// 2 %), so it is checked by hand in test_grid2d_bulk.cpp instead.
TEST(TfmMms2dFull, EveryFieldConvergesAtFirstOrderWithBulkViscosity) {
  expect_first_order("flux", "bulk_viscosity/lun");
}

TEST(TfmMms2dFull, EveryFieldConvergesAtFirstOrderWithBulkViscosityImplicitViscous) {
  expect_first_order("flux", "bulk_viscosity/lun", "implicit");
}

// solids_stress = full (the default, above): the sources carry the rest of the Newtonian stress,
// d/dx_m (mu_s du_m/dx_k) - 2/3 d/dx_k (mu_s div u_s); the solver's explicit cross parts and mu_s/3
// normal part must match it. Measured with the solver's full stress but the Laplacian-form sources:
// the orders fall to 0.41-0.55 at 16 -> 32 on this ladder (8 / 16 / 32; ratio < 1.47, the test asks
// > 1.74) and to 0.26-0.36 at 32 -> 64, so the ladder sees the form. The former Laplacian form
// (solids_stress = laplacian) with its own sources:
TEST(TfmMms2dFull, EveryFieldConvergesAtFirstOrderWithTheLaplacianSolidsStress) {
  expect_first_order("flux", "none", "lagged", "laplacian");
}

TEST(TfmMms2dFull, EveryFieldConvergesAtFirstOrderWithTheLaplacianSolidsStressAndBulkViscosity) {
  expect_first_order("flux", "bulk_viscosity/lun", "lagged", "laplacian");
}

TEST(TfmMms2dFull, EveryFieldConvergesAtFirstOrderWithTheLaplacianSolidsStressImplicitViscous) {
  expect_first_order("flux", "bulk_viscosity/lun", "implicit", "laplacian");
}

namespace {

/// The unsteady manufactured run at a fixed Courant number (dt = 0.4 h / u_ref, t = 0.3 s, viscous
/// stresses off: the convection alone) on 16 / 32 / 64: the observed orders of 32 -> 64.
json unsteady_orders(const std::string& solids_convection, const std::string& theta_iteration = "converged") {
  const auto out = harness::run_scene(harness::resolve_scene({{"scene", "tfm_mms_2d_full"},
                                                              {"grid_ladder", {16, 32, 64}},
                                                              {"solids_convection", solids_convection},
                                                              {"theta_iteration", theta_iteration},
                                                              {"steady", false},
                                                              {"viscous", false},
                                                              {"t_end", 0.3},
                                                              {"u_ref", 0.1},
                                                              {"courant", 0.4}}));
  EXPECT_TRUE(out.summary["complete"].get<bool>());
  return out.summary["results"]["observed_orders"];
}

}  // namespace

TEST(TfmMms2dFull, UnsteadyAtFixedCourantConvergesWithTheExplicitConservativeFluxForm) {
  // explicit conservative upwind with the predicted control-volume mass: consistent at any fixed
  // Courant number (measured 32 -> 64: 0.74 / 0.84 / 1.02 / 0.91 / 1.00 / 0.82 / 0.79)
  const json o = unsteady_orders("flux");
  for (const char* f : {"alpha_s", "u_s", "v_s", "u_g", "v_g", "p", "theta"}) EXPECT_GT(o[f][1].get<double>(), 0.6) << f;
}

TEST(TfmMms2dFull, UnsteadyAtFixedCourantStallsWithTheImplicitOwnFluxForm) {
  // the former form, implicit in the face's own velocity and explicit upstream: pseudo-inertia
  // sigma = Q dt / (alpha d) ~ the Courant number, so the errors stop falling (measured 32 -> 64:
  // alpha_s -0.24, u_g -0.77, theta -0.32); documents what the default removed
  const json o = unsteady_orders("flux_implicit");
  double worst = 1e300;
  for (const char* f : {"alpha_s", "u_g", "theta"}) worst = std::min(worst, o[f][1].get<double>());
  EXPECT_LT(worst, 0.3);
}

TEST(TfmMms2dFull, UnsteadyOrdersKeptWithOneLinearisedThetaPassPerStep) {
  // the bubbling scene's theta form (one linearised pass, backward Euler, dt ~ h): a first-order
  // consistent lag, so every field's 32 -> 64 order stays > 0.6 as with the converged passes
  const json o = unsteady_orders("flux", "linearised");
  for (const char* f : {"alpha_s", "u_s", "v_s", "u_g", "v_g", "p", "theta"}) EXPECT_GT(o[f][1].get<double>(), 0.6) << f;
}

TEST(TfmMms2dFull, SteadyErrorsEqualWithOneLinearisedThetaPassPerStep) {
  // at a steady state one linearised pass has the converged passes' fixed point, so every field's
  // error equals the converged one up to the march's steady_tol stop (2e-3 of a norm's change)
  json r[2];
  int k = 0;
  for (const char* ti : {"converged", "linearised"}) {
    const auto out = harness::run_scene(harness::resolve_scene(
        {{"scene", "tfm_mms_2d_full"}, {"grid_ladder", {4, 8, 16}}, {"theta_iteration", ti}}));
    ASSERT_TRUE(out.summary["complete"].get<bool>());
    r[k++] = out.summary["results"]["runs"];
  }
  for (std::size_t g = 0; g < 3; ++g)
    for (const char* f : {"err_alpha_s", "err_u_s", "err_v_s", "err_u_g", "err_v_g", "err_p", "err_theta"}) {
      const double a = r[0][g][f].get<double>(), b = r[1][g][f].get<double>();
      EXPECT_NEAR(b, a, 2e-3 * a) << f << " grid " << g;
    }
}
