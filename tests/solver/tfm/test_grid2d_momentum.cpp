// The 2D two-fluid bed's mixture momentum (solver/tfm/grid2d.hpp, MomentumBudget2D): a conservative
// discretisation carries the bed weight with the gas pressure, so between the bottom and top rows
// the time-mean pressure drop equals the weight (free-slip solids walls, no solids stress at the
// taps). Two defects made the time-mean dp of the bubbling bed exceed the weight (issue 5/7):
//  * the plain solids convection alpha_s u.grad u is not conservative (its sum over the domain is
//    not a boundary flux): inertia - convection != the rate of change of the total momentum;
//  * the viscous stresses, diagonal implicit and neighbours explicit, act as a pseudo-mass
//    (sum mu / d^2) dt on each face: their sum over the domain, -sum D (u^{n+1} - u^n), is not a
//    boundary flux, and where the (frictional) viscosity grows as the solids decelerate it pulls
//    the bed down; first order in dt (halving dt halves it), growing with refinement at fixed dt.
// These tests measure the two residuals directly (the budget's terms), and dp against the weight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ktgf/solver/tfm/grid2d.hpp"
#include "support/grid2d_box.hpp"

using namespace ktgf;
using namespace ktgf::solver::tfm;

namespace {

struct Window {
  MomentumBudget2D b;  ///< time integrals over the window
  double T = 0, weight = 0, dp_mean = 0;
  int min_viscous_iterations = 1 << 30;  ///< fewest face-solve iterations of a step (implicit viscous)
  double min_alpha = 0;
};

/// Runs the small bubbling box (0.05 m x 0.2 m, 10 x 40, d_p 0.3 mm, U = 0.3 m/s ~ 4 U_mf, bed
/// 0.1 m at 0.55 with a seeded perturbation) and integrates the budget over [t0, t1].
Window bubbling_box(bool flux, double t0, double t1, bool periodic = false, bool viscous_implicit = false,
                    bool bulk = false, bool carried_mass = false) {
  Grid2DSetup s;
  s.nx = 10;
  s.ny = 40;
  s.width = 0.05;
  s.height = 0.2;
  s.u_inlet = 0.3;
  s.solids_flux_convection = flux;
  s.periodic_x = periodic;
  s.solids_viscous_implicit = viscous_implicit;
  s.solids_carried_mass = carried_mass;
  if (bulk) s.closures.bulk_viscosity = bulk_viscosity::Lun{};
  Grid2D g(s);
  const std::vector<double> a = test::bubbling_fill(g);
  g.initialise(a, 1e-4);
  g.run_until(t0);
  const MomentumBudget2D b0 = g.momentum_budget_integral();
  Window w;
  int n = 0;
  for (int k = 1; g.time() < t1 - 1e-12; ++k) {
    g.run_until(std::min(t1, t0 + 0.002 * k));
    w.dp_mean += g.row_pressure(0) - g.row_pressure(s.ny - 1);
    w.min_viscous_iterations = std::min(w.min_viscous_iterations, g.diagnostics().viscous_iterations);
    ++n;
  }
  w.min_alpha = g.diagnostics().min_alpha;
  w.dp_mean /= n;
  const MomentumBudget2D& b1 = g.momentum_budget_integral();
  w.T = t1 - t0;
  auto d = [&](double MomentumBudget2D::*m) { return b1.*m - b0.*m; };
  w.b.gas_pressure = d(&MomentumBudget2D::gas_pressure);
  w.b.weight = d(&MomentumBudget2D::weight);
  w.b.solids_pressure = d(&MomentumBudget2D::solids_pressure);
  w.b.convection_gas = d(&MomentumBudget2D::convection_gas);
  w.b.convection_solids = d(&MomentumBudget2D::convection_solids);
  w.b.viscous_gas = d(&MomentumBudget2D::viscous_gas);
  w.b.viscous_solids = d(&MomentumBudget2D::viscous_solids);
  w.b.viscous_solids_bottom = d(&MomentumBudget2D::viscous_solids_bottom);
  w.b.viscous_solids_top = d(&MomentumBudget2D::viscous_solids_top);
  w.b.convection_solids_bottom = d(&MomentumBudget2D::convection_solids_bottom);
  w.b.convection_solids_top = d(&MomentumBudget2D::convection_solids_top);
  w.b.inertia = d(&MomentumBudget2D::inertia);
  w.b.correction = d(&MomentumBudget2D::correction);
  w.b.momentum = d(&MomentumBudget2D::momentum);
  w.weight = -w.b.weight / w.T;  // mean weight between the taps [N/m]
  return w;
}

}  // namespace

TEST(TfmGrid2DMomentum, BudgetClosesAndTheFluxFormConservesMixtureMomentum) {
  const Window w = bubbling_box(true, 0.3, 1.5);
  const double W = w.weight * w.T;
  const MomentumBudget2D& b = w.b;
  // the identity: inertia = forces + correction (the terms as the step discretises them)
  EXPECT_NEAR(b.inertia, b.gas_pressure + b.weight + b.solids_pressure + b.convection_gas + b.convection_solids +
                             b.viscous_gas + b.viscous_solids + b.correction,
              1e-12 * W);
  // conservative convection: inertia - convection = the change of the total momentum, up to the
  // lag of the mass fluxes (previous step's) in the momentum (measured below)
  const double nonconservation = (b.inertia - b.convection_gas - b.convection_solids - b.momentum) / W;
  // free-slip side walls, solids walls at rest at the bottom and top: the viscous stresses carry
  // nothing over the window but the bounded pseudo-momentum of the lag correction
  const double viscous = (b.viscous_solids + b.viscous_gas) / W;
  EXPECT_LT(std::abs(nonconservation), 5e-3) << nonconservation;
  EXPECT_LT(std::abs(viscous), 5e-3) << viscous;
  // little solids stress at the taps (the bottom row is not frictional here; measured 1.4e-3 of the
  // weight with the full solids stress, 4.6e-4 with the Laplacian form): dp = weight + the budget's
  // residuals + the time-mean acceleration
  EXPECT_LT(std::abs(b.solids_pressure / W), 3e-3);
  // so the time-mean dp is the weight per area (width 0.05 m) within the error of a 1.2 s mean
  // (a chaotic bubbling run: the mean moves with round-off between builds within its ~1 % error)
  EXPECT_NEAR(w.dp_mean / (w.weight / 0.05), 1.0, 0.02);
}

TEST(TfmGrid2DMomentum, FluxFormRunsXPeriodicAndConserves) {
  // the flux form with periodic_x (the fluxes and the stencils wrap): the same box without side walls
  const Window w = bubbling_box(true, 0.3, 1.5, true);
  const double W = w.weight * w.T;
  const MomentumBudget2D& b = w.b;
  const double nonconservation = (b.inertia - b.convection_gas - b.convection_solids - b.momentum) / W;
  EXPECT_LT(std::abs(nonconservation), 5e-3) << nonconservation;
  // the lag correction's bounded pseudo-momentum: measured 7.5e-3 of the weight with the full solids
  // stress (its mu_s/3 normal part and the cross parts' pseudo-mass S enlarge the lagged diagonal),
  // 2.4e-3 with the Laplacian form; the walled box above 1.7e-3 / 4.3e-4
  EXPECT_LT(std::abs((b.viscous_solids + b.viscous_gas) / W), 1.2e-2);
  EXPECT_NEAR(w.dp_mean / (w.weight / 0.05), 1.0, 0.02);
}

TEST(TfmGrid2DMomentum, PlainFormWithoutTheLagCorrectionIsNotConservative) {
  // the same box with the plain alpha_s u.grad u (and so without the viscous lag correction, which
  // needs the flux form's damping): both residuals the flux form removes are there
  const Window w = bubbling_box(false, 0.3, 1.5);
  const double W = w.weight * w.T;
  const MomentumBudget2D& b = w.b;
  const double nonconservation = (b.inertia - b.convection_gas - b.convection_solids - b.momentum) / W;
  const double viscous = (b.viscous_solids + b.viscous_gas) / W;
  EXPECT_GT(std::abs(nonconservation), 1e-2) << nonconservation;
  EXPECT_GT(std::abs(viscous), 1e-2) << viscous;
  EXPECT_GT(w.dp_mean / w.weight * 0.05, 1.03) << w.dp_mean / (w.weight / 0.05);
}

TEST(TfmGrid2DMomentum, ImplicitSolidsViscousRemovesThePseudoMass) {
  // solids_viscous_implicit: the solids viscous neighbours solved implicitly (grid2d_facesolve.cpp),
  // so a pair of faces exchanges mu (u_n - u_f) at one time level and the viscous forces sum to the
  // boundary stresses: with the plain convection (no lag correction) the residual that the test
  // above finds (> 1e-2 of the weight) is gone, and the incremental projection keeps the budget
  // identity and dp = weight
  for (const bool flux : {false, true}) {
    const Window w = bubbling_box(flux, 0.3, 1.5, false, true);
    ASSERT_GT(w.min_viscous_iterations, 0);
    const MomentumBudget2D& b = w.b;
    const double W = -b.weight;
    EXPECT_NEAR(b.inertia,
                b.gas_pressure - W + b.solids_pressure + b.convection_gas + b.convection_solids + b.viscous_gas +
                    b.viscous_solids + b.correction,
                1e-12 * W);
    const double viscous = (b.viscous_solids + b.viscous_gas) / W;
    EXPECT_LT(std::abs(viscous), 2e-3) << "flux " << flux << ": " << viscous;
    // dp = weight with the conservative flux form (the plain form keeps its convective residual)
    if (flux) {
      EXPECT_NEAR(w.dp_mean / (w.weight / 0.05), 1.0, 0.02);
    }
    EXPECT_GE(w.min_alpha, -1e-6);
  }
}

TEST(TfmGrid2DMomentum, BulkViscosityKeepsTheBudgetClosed) {
  // closures.bulk_viscosity = Lun: the solids normal stress gains lambda_s div u_s (viscous_solids
  // holds it). Lagged (default) and implicit solids viscous forms: the budget identity holds to
  // round-off, the bulk stress's normal part telescopes like the shear Laplacian (the lag correction
  // / the face solve) and its cross part exactly, so over the window the viscous forces are the
  // bounded residual of the lagged form only, and dp = weight.
  for (const bool implicit : {false, true}) {
    const Window w = bubbling_box(true, 0.3, 1.5, false, implicit, true);
    const double W = w.weight * w.T;
    const MomentumBudget2D& b = w.b;
    EXPECT_NEAR(b.inertia, b.gas_pressure + b.weight + b.solids_pressure + b.convection_gas + b.convection_solids +
                               b.viscous_gas + b.viscous_solids + b.correction,
                1e-12 * W);
    const double nonconservation = (b.inertia - b.convection_gas - b.convection_solids - b.momentum) / W;
    const double viscous = (b.viscous_solids + b.viscous_gas) / W;
    EXPECT_LT(std::abs(nonconservation), 5e-3) << "implicit " << implicit << ": " << nonconservation;
    EXPECT_LT(std::abs(viscous), implicit ? 2e-3 : 5e-3) << "implicit " << implicit << ": " << viscous;
    EXPECT_NEAR(w.dp_mean / (w.weight / 0.05), 1.0, 0.02) << "implicit " << implicit;
    EXPECT_GE(w.min_alpha, -1e-6);
  }
}

namespace {

/// A closed box (no inflow, solids walls all round; 0.04 m x 0.06 m, 8 x 12) holding solids at
/// alpha_s 0.2-0.4 (a smooth non-uniform field) that start in a swirl of 0.2 m/s, both phases, the
/// flux-form solids convection, the solids side walls no-slip or free-slip. Runs `steps` steps and
/// returns the largest |domain sum - boundary flux| of the solids convection of a step over both
/// momentum components, relative to the scale of the terms (rho_s alpha_mean U^2 width ny).
double convection_telescoping_error(bool no_slip, bool periodic, int steps, double& smallest_scale) {
  Grid2DSetup s;
  s.nx = 8;
  s.ny = 12;
  s.width = 0.04;
  s.height = 0.06;
  s.u_inlet = 0.0;
  s.solids_flux_convection = true;
  s.solids_no_slip = no_slip;
  s.periodic_x = periodic;
  Grid2D g(s);
  const double pi = std::acos(-1.0);
  std::vector<double> a(std::size_t(s.nx * s.ny));
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i)
      a[g.cell(i, j)] = 0.3 + 0.1 * std::sin(2 * pi * (i + 0.5) / s.nx) * std::cos(pi * (j + 0.5) / s.ny);
  // the swirl psi = sin(pi x / w) sin(pi y / h): u = dpsi/dy, v = -dpsi/dx (zero normal velocity on the walls)
  std::vector<double> u(std::size_t((s.nx + 1) * s.ny)), v(std::size_t(s.nx * (s.ny + 1)));
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i <= s.nx; ++i)
      u[std::size_t(i + (s.nx + 1) * j)] =
          0.2 * std::sin(pi * i / s.nx) * std::cos(pi * (j + 0.5) / s.ny);
  for (int j = 0; j <= s.ny; ++j)
    for (int i = 0; i < s.nx; ++i)
      v[std::size_t(i + s.nx * j)] = -0.2 * std::cos(pi * (i + 0.5) / s.nx) * std::sin(pi * j / s.ny);
  g.initialise(a, std::vector<double>(a.size(), 1e-3), u, v, u, v);
  double worst = 0;
  smallest_scale = 1e300;
  for (int k = 0; k < steps; ++k) {
    g.step(1.0);
    const double U = g.diagnostics().max_speed;
    const double scale = s.rho_s * 0.3 * U * U * s.width * s.ny;
    smallest_scale = std::min(smallest_scale, scale);
    const MomentumBudget2D& b = g.momentum_budget();
    const SolidsConvectionX2D& x = g.solids_convection_x();
    worst = std::max(worst, std::abs(b.convection_solids - b.convection_solids_bottom - b.convection_solids_top) / scale);
    worst = std::max(worst, std::abs(x.domain - x.sides) / scale);
  }
  return worst;
}

}  // namespace

TEST(TfmGrid2DMomentum, FluxConvectionTelescopesInAClosedNoSlipBox) {
  // The flux-form solids convection, summed over the control volumes of a face grid, is the
  // momentum flux through the ends of that grid's domain (the first / last row or column of cell
  // centres; the walls are not crossed): in each momentum component, every step, to round-off. The
  // control volume's mass change (in - out) u^{n+1} belongs to the inertia (the change of the control
  // volume's momentum), not to the convection: booked there (as before), the convection of this
  // swirling box misses its boundary flux by 2.4 % of the scale of its terms (the sum of u dM/dt).
  // No-slip and free-slip side walls, and x-periodic.
  for (const bool no_slip : {true, false})
    for (const bool periodic : {false, true}) {
      if (periodic && !no_slip) continue;
      double scale = 0;
      const double err = convection_telescoping_error(no_slip, periodic, 40, scale);
      EXPECT_GT(scale, 1e-3) << "the solids must move";
      EXPECT_LT(err, 1e-12) << "no_slip " << no_slip << " periodic " << periodic;
    }
}

TEST(TfmGrid2DMomentum, CarriedMassRemovesTheMassFluxLag) {
  // With the flux form, the change of the total momentum is not the inertia (the sum of the
  // control volumes' momentum changes) but differs by the one-step lag of the mass fluxes: the
  // control volume's predicted mass (the fluxes of the step's start velocities) is not the
  // continuity's (its end velocities), and the next step starts from the continuity's.
  // solids_carried_mass starts it from the predicted one, so the carried momentum telescopes in
  // time: over the window only the bounded difference of the two momenta at its ends, the faces
  // below alpha_s 0.01 (which keep alpha_s) and the gas's own lag (its plain convection) are left.
  // (inertia - convection - d(momentum)/dt, the older measure, also holds minus the genuine momentum
  // flux through the bottom and top row centres, which the convection now is.)
  const Window lag = bubbling_box(true, 0.3, 1.5);
  const Window carried = bubbling_box(true, 0.3, 1.5, false, false, false, true);
  auto rate_minus_inertia = [](const Window& w) { return (w.b.momentum - w.b.inertia) / (w.weight * w.T); };
  const double n_lag = rate_minus_inertia(lag), n_carried = rate_minus_inertia(carried);
  EXPECT_GT(std::abs(n_lag), 1e-3) << n_lag;  // the lag: measured -3.0e-3
  EXPECT_LT(std::abs(n_carried), 1e-4) << n_carried;  // measured -3.2e-5
  EXPECT_LT(std::abs(n_carried), 0.05 * std::abs(n_lag)) << n_carried << " vs " << n_lag;
  const MomentumBudget2D& b = carried.b;
  const double W = carried.weight * carried.T;
  EXPECT_NEAR(b.inertia, b.gas_pressure + b.weight + b.solids_pressure + b.convection_gas + b.convection_solids +
                             b.viscous_gas + b.viscous_solids + b.correction,
              1e-12 * W);
  EXPECT_NEAR(b.convection_solids, b.convection_solids_bottom + b.convection_solids_top, 1e-12 * W);
  EXPECT_NEAR(carried.dp_mean / (carried.weight / 0.05), 1.0, 0.02);
  EXPECT_GE(carried.min_alpha, -1e-6);
}
