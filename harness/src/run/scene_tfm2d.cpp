// Scene tfm_bubbling_bed: the 2D bubbling fluidised bed of issue 5 (scene 6) on the 2D two-fluid
// solver (solver/tfm/grid2d.hpp), in the configuration of OpenFOAM's twoPhaseEulerFoam
// RAS/fluidisedBed tutorial taken laminar and isothermal (300 K air): 0.15 m x 1 m, 30 x 200 cells,
// d_p = 3e-4 m, rho_s = 2500 kg/m^3, initial alpha_s = 0.55 below 0.5 m, uniform inflow 0.25 m/s.
//
// Reported (after t_start_stats): time-averaged solids fraction and its RMS fluctuation vs height
// (width averages) and across the bed at the probe heights, the bed height (mean, RMS), the
// granular temperature, the pressure drop between the bottom and top cell rows (mean, std,
// dominant frequency, with batch-means uncertainty), solids mass drift, wall time, steps, cells,
// cell-steps/s and physical time (the fields of the OpenFOAM comparison).
//
// The statistics (profiles, bed height, dp, theta within-cell and streaming parts) are computed by
// the helper shared with cfd_dem_bubbling_bed (bubbling_common.hpp), so the TFM-vs-CFD-DEM
// comparison reads the same definitions on both sides; theta_mean_in_bed is solids-weighted (the
// unweighted cell mean, where bubble cells at theta_max count fully, is kept as
// theta_unweighted_cell_mean_in_bed: 0.037 vs 0.0010 in the quick DEM-match bed). The initial bed
// fills the cell cut by its surface by its share (inventory alpha_bed * bed_height exactly).
// tfm_bubbling_bed_dem_match.json runs at cfl = 0.2: at 0.3 the quick DEM-match bed went
// non-finite at t = 1.75 s (plain convection; 1.62 s with dt_max = 2e-4), and with the former flux
// form the full one at 0.85 s. With the present flux form and the viscous lag correction both beds
// complete at 0.3 (dp / weight 0.984 quick, 0.982 full), but the full one undershoots alpha_s to
// -2.8e-4 (tol_alpha_bound 1e-4); the plain form still fails at 1.746 s in the quick bed at 0.3
// (counting the solids speed of near-empty faces, alpha_s < 1e-6, in the step limit does not change
// that: same failure). Kept at 0.2.
//
// The time-mean mixture momentum budget (tfm::MomentumBudget2D over the statistics window, each
// term relative to the weight) is reported as results.momentum_budget_over_weight: it is how the
// former +8-9 % of dp over the weight was traced (issue 5/7; 30 x 200, 1-4 s): -6.9 % from the
// viscous stresses' pseudo-mass (implicit diagonal, explicit neighbours; fixed in grid2d_momentum.cpp
// by the lag correction) and +2.2 % of non-conservation of the plain solids convection (the flux
// form, solids_convection = flux, now the default, leaves 0.02 %).
//
// Checks:
//  * mean pressure drop vs the weight per area of the material between the two probe rows
//    (mixture weight: buoyant solids + the gas column). Over a time mean the accelerations average
//    out and the solids walls are free-slip (no wall shear carries weight), and the bottom row is
//    not frictional (solids stress at the taps measured 0.02 % of the weight); what is left is the
//    gas wall shear (no-slip, < 0.01 %), the statistical error of the mean and the budget's
//    residuals (see the check's justification): tol_dp = 2 %.
//  * solids mass drift: conservative fluxes, solids walls at the bottom and top: round-off.
//  * alpha_s bounded in [0, alpha_max] (within `tol_alpha_bound` = 1e-4: measured undershoot -5e-5).
//  * bed expansion H/H0 in the range of bubbling-bed simulations and experiments of Geldart B
//    beads: Taghipour, Ellis & Wong (2005, Chem. Eng. Sci. 60, 6857) measured H/H0 ~ 1.2-1.5 at
//    U = 0.2-0.5 m/s for 250-300 um glass beads (2500 kg/m^3) from alpha_s = 0.6; from a looser
//    start (0.55) the expansion is smaller. Checked as H/H0 in [expansion_min, expansion_max].
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>

#include "ktgf/harness/stats.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"
#include "bubbling_common.hpp"
#include "scene.hpp"
#include "scene_tfm_common.hpp"

namespace ktgf::harness::run {

namespace tfm = ktgf::solver::tfm;

namespace {

using bubbling::integer;
using bubbling::number;

tfm::ClosureSet2D closures_2d(const json& c, const json& cfg) {
  tfm::ClosureSet2D s;
  s.base.drag = tfm::select<tfm::DragModel>("drag", c.at("drag").get<std::string>());
  s.base.radial = tfm::select<tfm::RadialModel>("radial_distribution", c.at("radial_distribution").get<std::string>());
  s.base.kinetic_pressure =
      tfm::select<tfm::KineticPressureModel>("solids_pressure", c.at("solids_pressure").get<std::string>());
  s.base.friction_pressure =
      tfm::select<tfm::FrictionPressureModel>("frictional_pressure", c.at("frictional_pressure").get<std::string>());
  s.base.dissipation = tfm::select<tfm::DissipationModel>("dissipation", c.at("dissipation").get<std::string>());
  s.shear_viscosity = tfm::select<tfm::ShearViscosityModel>("shear_viscosity", c.at("shear_viscosity").get<std::string>());
  s.friction_viscosity =
      tfm::select<tfm::FrictionViscosityModel>("frictional_viscosity", c.at("frictional_viscosity").get<std::string>());
  // Johnson-Jackson parameters (the frictional block), one set for pressure and viscosity
  const json& f = cfg.at("friction");
  frictional::JohnsonJacksonPressure jj;
  jj.fr = number(f, "fr", 0, 1e6, false);
  jj.n = number(f, "n", 0, 20, false);
  jj.p = number(f, "p", 0, 20, false);
  jj.alpha_delta_min = number(f, "alpha_delta_min", 0, 0.5, false);
  if (std::holds_alternative<frictional::JohnsonJacksonPressure>(s.base.friction_pressure)) s.base.friction_pressure = jj;
  if (auto* v = std::get_if<frictional::JohnsonJacksonViscosity>(&s.friction_viscosity)) {
    v->pressure = jj;
    v->mu_max = number(f, "mu_max", 0, 1e12);
    // OpenFOAM's JohnsonJackson::nu = 0.5 s p_f sin(phi): sqrt_i2d_fixed = 1 s^-1 (0: the flow's I2D)
    v->sqrt_i2d_fixed = number(f, "sqrt_i2d_fixed", 0, 1e6, false);
  }
  if (auto* v = std::get_if<frictional::SchaefferViscosity>(&s.friction_viscosity)) v->mu_max = number(f, "mu_max", 0, 1e12);
  return s;
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool run_tfm_bubbling_bed(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  tfm::Grid2DSetup s;
  s.nx = integer(cfg, "nx", 2);
  s.ny = integer(cfg, "ny", 4);
  s.width = number(cfg, "width", 0, 1e3);
  s.height = number(cfg, "height", 0, 1e3);
  s.rho_g = number(cfg, "rho_g", 0, 1e4);
  s.mu_g = number(cfg, "mu_g", 0, 1);
  s.rho_s = number(cfg, "rho_s", 0, 1e5);
  s.d_p = number(cfg, "d_p", 0, 0.1);
  s.e = number(cfg, "e", 0, 1);
  s.alpha_max = number(cfg, "alpha_max", 0, 0.74);
  s.alpha_min_friction = number(cfg, "alpha_min_friction", 0, 0.74);
  // OpenFOAM compatibility: g0 at min(alpha_s, g0_alpha_limit) (Grid2DSetup::g0_alpha_limit); null: no cap
  if (const json& gl = cfg.at("g0_alpha_limit"); !gl.is_null()) {
    if (!gl.is_number() || !(gl.get<double>() > 0 && gl.get<double>() <= s.alpha_max))
      throw Error(fmt::format("g0_alpha_limit = {}: expected a number in (0, alpha_max = {}] or null (no cap)",
                              gl.dump(), s.alpha_max));
    s.g0_alpha_limit = gl.get<double>();
  }
  s.phi_friction = number(cfg.at("friction"), "phi_deg", 0, 90) * ktgf::pi / 180.0;
  s.u_inlet = number(cfg, "u_inlet", 0, 100, false);
  s.g = number(cfg, "g", 0, 1e3, false);
  s.cfl = number(cfg, "cfl", 0, 1);
  s.dt_max = number(cfg, "dt_max", 0, 1);
  s.theta_max = number(cfg, "theta_max", 0, 1e3);
  s.gas_no_slip = cfg.at("gas_no_slip").get<bool>();
  s.solids_no_slip = cfg.at("solids_no_slip").get<bool>();
  if (const auto ps = cfg.at("pressure_solver").get<std::string>(); ps == "mic0")
    s.pressure_solver = tfm::PressureSolver::mic0;
  else if (ps != "mg")
    throw Error(fmt::format("pressure_solver: '{}' is not one of mg (MG-PCG), mic0 (MIC(0)-PCG)", ps));
  if (const auto sc = cfg.at("solids_convection").get<std::string>(); sc == "flux" || sc == "flux_implicit") {
    s.solids_flux_convection = true;
    s.solids_flux_explicit = sc == "flux";
  } else if (sc != "plain")
    throw Error(fmt::format("solids_convection: '{}' is not one of flux (upwind in the solids fluxes, explicit "
                            "conservative), flux_implicit (the same, implicit in the face's own velocity), plain",
                            sc));
  // the flux form's old-level solids momentum with the previous step's predicted face mass (grid2d.hpp)
  s.solids_carried_mass = cfg.at("solids_carried_mass").get<bool>();
  // OpenFOAM compatibility: the solids-pressure face force as the mean slope times the jump of alpha_s
  if (const auto pf = cfg.at("solids_pressure_form").get<std::string>(); pf == "slope")
    s.solids_pressure_slope_form = true;
  else if (pf != "difference")
    throw Error(fmt::format("solids_pressure_form: '{}' is not one of difference (-(p_s,N - p_s,P)/h, conservative), "
                            "slope (-p_s'_f (alpha_N - alpha_P)/h, OpenFOAM's pPrimef snGrad(alpha))", pf));
  s.solids_full_stress = tfm_common::solids_full_stress_from(cfg);
  if (const auto sv = cfg.at("solids_viscous").get<std::string>(); sv == "implicit")
    s.solids_viscous_implicit = true;
  else if (sv != "lagged")
    throw Error(fmt::format("solids_viscous: '{}' is not one of implicit (neighbours implicit, one face solve per "
                            "face grid, incremental projection), lagged (neighbours explicit)", sv));
  // packing limit of the continuity (Grid2DSetup::packing_limiter): false reproduces the unbounded form
  s.packing_limiter = cfg.at("packing_limiter").get<bool>();
  // with it, alpha_s >= 0 (Grid2DSetup::positivity_limiter): false reproduces runs from before the lower bound
  s.positivity_limiter = cfg.at("positivity_limiter").get<bool>();
  if (s.alpha_min_friction >= s.alpha_max) throw Error("alpha_min_friction: must be < alpha_max");
  if (!(s.rho_s > s.rho_g)) throw Error("rho_s: must exceed rho_g");
  s.closures = closures_2d(cfg.at("closures"), cfg);
  // granular temperature: "algebraic" (local equilibrium) or "transport" (PDE); time scheme of the step
  if (const auto th = cfg.at("theta").get<std::string>(); th == "transport") s.theta_mode = tfm::ThetaMode::transport;
  else if (th != "algebraic") throw Error(fmt::format("theta: '{}' is not one of algebraic, transport", th));
  // theta transport: each step's Picard passes converged to theta_tol, or a fixed theta_passes of them
  if (const auto ti = cfg.at("theta_iteration").get<std::string>(); ti == "linearised")
    s.theta_iteration = tfm::ThetaIteration::linearised;
  else if (ti != "converged")
    throw Error(fmt::format("theta_iteration: '{}' is not one of converged (Picard passes to theta_tol), linearised "
                            "(theta_passes passes, no convergence test)", ti));
  s.theta_passes = integer(cfg, "theta_passes", 1);
  s.theta_tol = number(cfg, "theta_tol", 0, 0.1);
  s.theta_solve_tol = number(cfg, "theta_solve_tol", 0, 0.1);
  if (const auto sc = cfg.at("scheme").get<std::string>(); sc == "bdf2") s.scheme = tfm::TimeScheme::bdf2;
  else if (sc != "backward_euler") throw Error(fmt::format("scheme: '{}' is not one of backward_euler, bdf2", sc));
  if (const json& c = cfg.at("closures"); c.contains("conductivity"))
    s.closures.conductivity = tfm::select<tfm::ConductivityModel>("conductivity", c.at("conductivity").get<std::string>());
  if (const json& c = cfg.at("closures"); c.contains("fluctuation_exchange"))
    s.closures.exchange =
        tfm::select<tfm::ExchangeModel>("fluctuation_exchange", c.at("fluctuation_exchange").get<std::string>());
  // solids bulk viscosity lambda_s tr(D) I (absent: none, the former stress)
  if (const json& c = cfg.at("closures"); c.contains("bulk_viscosity"))
    s.closures.bulk_viscosity =
        tfm::select<tfm::BulkViscosityModel>("bulk_viscosity", c.at("bulk_viscosity").get<std::string>());
  const double alpha0 = number(cfg, "alpha_bed", 0, s.alpha_max);
  if (alpha0 >= s.alpha_max) throw Error("alpha_bed: must be < alpha_max");
  const double h0 = number(cfg, "bed_height", 0, s.height);
  if (h0 >= s.height) throw Error("bed_height: must be below the column height");
  const double t_end = number(cfg, "t_end", 0, 1e4), t_stats = number(cfg, "t_start_stats", 0, t_end, false);
  if (t_stats >= t_end) throw Error("t_start_stats: must be < t_end");
  const double every = number(cfg, "sample_dt", 0, t_end);
  const double level = number(cfg, "bed_level_alpha", 0, s.alpha_max);
  std::vector<double> probes;
  for (const auto& p : cfg.at("probe_heights")) {
    const double y = p.get<double>();
    if (!(y > 0 && y < s.height)) throw Error(fmt::format("probe_heights: {} is outside (0, height)", y));
    probes.push_back(y);
  }

  tfm::Grid2D g(s);
  const int nx = s.nx, ny = s.ny;
  const auto nc = std::size_t(nx) * std::size_t(ny);
  // the bed alpha_bed up to bed_height; the cell cut by the surface holds its share, so the
  // inventory per area is alpha_bed * bed_height exactly (a whole-cell fill made the quick
  // DEM-match bed 5 % heavier than its CFD-DEM twin: 10 rows of 2.5 mm for a 23.8 mm bed)
  std::vector<double> a0(nc, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) a0[g.cell(i, j)] = alpha0 * std::clamp(h0 / g.dy() - j, 0.0, 1.0);
  g.initialise(a0, cfg.at("theta0").get<double>());
  const double m0 = g.diagnostics().solids_mass;

  bubbling::BedStatistics stats(nx, ny, g.dx(), g.dy(), level, probes);
  std::vector<double> rows(static_cast<std::size_t>(ny)), uc(nc), vc(nc);
  auto weight = [&] {
    for (int j = 0; j < ny; ++j) rows[std::size_t(j)] = g.row_alpha(j);
    return bubbling::weight_between_taps(rows, g.dy(), s.rho_s, s.rho_g, s.g);
  };
  auto dp = [&] { return g.row_pressure(0) - g.row_pressure(ny - 1); };

  ctx.series.columns = {"t", "pressure_drop", "weight_per_area", "bed_height", "mean_theta", "solids_mass_drift",
                        "min_alpha_s", "max_alpha_s", "pressure_iterations", "bed_height_solids_fraction",
                        "theta_iterations"};
  std::vector<double> th_unweighted(nc, 0.0);
  std::size_t nsamp = 0;
  double theta_iter_sum = 0;  // Picard passes of the last step before each sample (theta transport)
  double amin = 1, amax = 0, max_div = 0, worst_drift = 0;
  std::size_t n_limited = 0, n_rows = 0;  // samples whose last step hit the packing limit, all samples
  const double t0 = now_s();
  const std::clock_t cpu0 = std::clock();
  bool complete = true;
  tfm::MomentumBudget2D budget0{};
  double t_budget0 = -1;
  double non_finite_t = -1;  // the time the solution became non-finite (< 0: it did not)
  std::string stop_reason;   // the solver's message, when a step threw
  for (int k = 1; g.time() < t_end - 1e-12; ++k) {
    try {
      g.run_until(std::min(t_end, every * k));
    } catch (const std::runtime_error& ex) {  // e.g. a pressure solve that fails on a non-finite field
      stop_reason = ex.what();
      non_finite_t = g.time();
      complete = false;
      break;
    }
    const auto d = g.diagnostics();
    const double drift = d.solids_mass / m0 - 1;
    worst_drift = std::max(worst_drift, std::abs(drift));
    amin = std::min(amin, d.min_alpha);
    amax = std::max(amax, d.max_alpha);
    max_div = std::max(max_div, d.max_divergence);
    n_limited += d.packing_limited_faces > 0, ++n_rows;
    const double h = stats.height_of(g.alpha_s());
    ctx.series.row({g.time(), dp(), weight(), h, d.mean_theta, drift, d.min_alpha, d.max_alpha,
                    double(d.pressure_iterations), stats.height_solids_fraction_of(g.alpha_s()),
                    double(d.theta_iterations)});
    if (!std::isfinite(dp()) || !std::isfinite(d.solids_mass) || !std::isfinite(d.max_alpha)) {
      // stop, keep what was measured (the series with this last row, the statistics so far)
      non_finite_t = g.time();
      complete = false;
      break;
    }
    if (g.time() >= t_stats - 1e-12) {
      if (t_budget0 < 0) budget0 = g.momentum_budget_integral(), t_budget0 = g.time();
      // cell-centred solids velocity (mean of the cell's two faces per direction)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t c = g.cell(i, j), xw = std::size_t(i) + std::size_t(nx + 1) * std::size_t(j);
          uc[c] = 0.5 * (g.u_s()[xw] + g.u_s()[xw + 1]);
          vc[c] = 0.5 * (g.v_s()[c] + g.v_s()[c + std::size_t(nx)]);
        }
      bubbling::BedSample smp;
      smp.alpha = g.alpha_s();
      smp.w = g.alpha_s();
      smp.theta = g.theta();
      smp.u = uc;
      smp.v = vc;
      smp.dp = dp();
      smp.weight = weight();
      stats.add(g.time(), smp);
      for (std::size_t c = 0; c < nc; ++c) th_unweighted[c] += g.theta()[c];
      theta_iter_sum += d.theta_iterations;
      ++nsamp;
    }
    ctx.tick(g.time() / t_end, std::uint64_t(nx) * std::uint64_t(ny) * g.steps());
    if (ctx.stopped()) {
      complete = false;
      break;
    }
  }
  const double wall = now_s() - t0;
  const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const std::uint64_t cell_steps = std::uint64_t(nx) * std::uint64_t(ny) * g.steps();
  ctx.particle_steps = cell_steps;
  results["cells"] = nx * ny;
  results["nx"] = nx;
  results["ny"] = ny;
  results["steps"] = g.steps();
  results["physical_time_s"] = g.time();
  results["solver_time_s"] = wall;
  results["cell_steps"] = cell_steps;
  results["cell_steps_per_s"] = wall > 0 ? double(cell_steps) / wall : 0.0;
  results["solver_cpu_s"] = cpu;
  results["cell_steps_per_cpu_s"] = cpu > 0 ? double(cell_steps) / cpu : 0.0;
  results["mean_dt_s"] = g.steps() ? g.time() / double(g.steps()) : 0.0;
  results["solids_volume_per_area"] = alpha0 * h0;
  if (non_finite_t >= 0) {
    results["non_finite_at_s"] = non_finite_t;
    results["stopped_reason"] = fmt::format("the solution became non-finite at t = {:.4g} s (reduce cfl or dt_max){}",
                                            non_finite_t, stop_reason.empty() ? "" : ": " + stop_reason);
  }
  if (nsamp < 4) return false;  // statistics need samples; an interrupted run keeps the ones it took

  stats.write(results, every);
  results["t_start_stats_s"] = t_stats;
  // theta = transport: Picard passes of the step before each sample, averaged over the statistics
  // window (algebraic theta: 0)
  results["theta_iterations_mean"] = theta_iter_sum / double(nsamp);
  const SeriesStats sdp = stats.dp_stats(), sh = stats.height_stats(), sw = stats.weight_stats();
  const double h_meanprof = results["bed_height_of_mean_profile"].get<double>();
  {
    // the cell-mean theta without solids weighting (bubble cells at theta_max count fully): kept to
    // show why the weighting matters
    double t = 0;
    int n = 0;
    for (int j = 0; j < ny && (j + 0.5) * g.dy() < h_meanprof; ++j)
      for (int i = 0; i < nx; ++i) t += th_unweighted[g.cell(i, j)] / double(nsamp), ++n;
    results["theta_unweighted_cell_mean_in_bed"] = n ? t / n : 0.0;
  }
  results["bed_expansion_ratio"] = sh.mean / h0;
  results["solids_mass_drift_max"] = worst_drift;
  results["min_alpha_s"] = amin;
  results["max_alpha_s"] = amax;
  // the share of samples whose last step scaled solids fluxes at alpha_max (packing_limiter)
  results["packing_limited_sample_fraction"] = n_rows ? double(n_limited) / double(n_rows) : 0.0;
  results["max_projection_residual"] = max_div;
  {
    // time-mean mixture vertical momentum budget over the statistics window (MomentumBudget2D),
    // each term over the width, relative to the mean weight between the taps (> 0 upward)
    const tfm::MomentumBudget2D& b1 = g.momentum_budget_integral();
    const double T = g.time() - t_budget0, scale = sw.mean * s.width * T;
    json& mb = results["momentum_budget_over_weight"];
    using B = tfm::MomentumBudget2D;
    const std::pair<const char*, double B::*> terms[] = {
        {"gas_pressure", &B::gas_pressure},       {"weight", &B::weight},
        {"solids_pressure", &B::solids_pressure}, {"convection_gas", &B::convection_gas},
        {"convection_solids", &B::convection_solids}, {"viscous_gas", &B::viscous_gas},
        {"viscous_solids", &B::viscous_solids},   {"viscous_solids_bottom", &B::viscous_solids_bottom},
        {"viscous_solids_top", &B::viscous_solids_top}, {"convection_solids_bottom", &B::convection_solids_bottom},
        {"convection_solids_top", &B::convection_solids_top}, {"inertia", &B::inertia},
        {"correction", &B::correction},           {"momentum_rate", &B::momentum}};
    for (const auto& [name, m] : terms) mb[name] = (b1.*m - budget0.*m) / scale;
    mb["definitions"] = "time integrals of the terms of tfm::MomentumBudget2D (grid2d.hpp) over the statistics "
                        "window / (T x width x mean weight per area); forces > 0 upward; inertia = sum of the terms";
  }

  checks.push_back(check("time-mean pressure drop (bottom to top row) vs weight per area", sdp.mean, sw.mean,
                         cfg.at("tol_dp").get<double>(),
                         fmt::format("momentum balance of the column over a time mean: accelerations average out, "
                                     "solids walls free-slip, no solids stress at the taps; left are the gas wall "
                                     "shear (< 0.01 %), the error of the mean ({:.2g} % of the weight from batch "
                                     "means) and the residuals of the discrete budget (results."
                                     "momentum_budget_over_weight: the one-step lag of the mass fluxes in the flux "
                                     "convection, the viscous lag correction's second difference; 0.2-0.3 % "
                                     "measured). Measured with the default flux convection: -0.2 +- 0.5 % (30 x 200, "
                                     "statistics 1-4 s; the same with the lag correction capped on near-empty "
                                     "faces), -0.6 +- 0.5 % (quick 12 x 40, 0.5-1.5 s); before the viscous "
                                     "lag correction and with the plain convection +8.8 % and +8.3 %. 2 % = about two "
                                     "batch-means sigmas of the quick window plus the residuals",
                                     100 * sdp.uncertainty() / sw.mean)));
  checks.push_back(check("solids mass drift (max over the run, relative)", worst_drift, 0.0,
                         cfg.at("tol_mass").get<double>(),
                         "conservative face fluxes, solids walls at bottom and top: round-off of the sums"));
  checks.push_back(check("max alpha_s below alpha_max", std::max(amax - s.alpha_max, 0.0), 0.0,
                         cfg.at("tol_alpha_bound").get<double>(),
                         "the implicit solids-pressure correction keeps packed cells below the frictional divergence"));
  checks.push_back(check("min alpha_s >= 0", std::max(-amin, 0.0), 0.0, cfg.at("tol_alpha_bound").get<double>(),
                         "TVD fluxes at CFL < 1; the solids-pressure correction undershoots at the bed surface "
                         "(not clipped, so mass stays exact): measured -5e-5 at 30 x 200, -3e-8 at 12 x 40"));
  const double lo = cfg.at("expansion_min").get<double>(), hi = cfg.at("expansion_max").get<double>();
  const double ratio = sh.mean / h0, mid = 0.5 * (lo + hi);
  checks.push_back(check(fmt::format("bed expansion H/H0 within [{}, {}] (Taghipour et al. 2005 range)", lo, hi), ratio,
                         mid, 0.5 * (hi - lo) / mid,
                         "measured H/H0 of Geldart B glass beads at U = 0.2-0.5 m/s; the check is the range"));
  if (non_finite_t >= 0)
    checks.push_back(check("solution finite up to t_end (fraction of t_end reached)", non_finite_t / t_end, 1.0, 1e-12,
                           "a run that becomes non-finite fails; its statistics above cover only the finite part"));
  return complete;
}

}  // namespace

SceneKind tfm_bubbling_bed_scene() {
  json d;
  d["closures"] = {{"drag", "drag/gidaspow"},
                   {"radial_distribution", "radial_distribution/lun"},
                   {"solids_pressure", "solids_pressure/lun"},
                   {"frictional_pressure", "frictional/johnson_jackson_pressure"},
                   {"dissipation", "dissipation/lun"},
                   {"shear_viscosity", "shear_viscosity/gidaspow"},
                   {"frictional_viscosity", "frictional/johnson_jackson_viscosity"},
                   {"bulk_viscosity", "none"},  // bulk_viscosity/lun, bulk_viscosity/garzo_dufty
                   // theta = transport only (the solver's defaults, ClosureSet2D)
                   {"conductivity", "conductivity/gidaspow"},
                   {"fluctuation_exchange", "fluctuation_exchange/viscous_damping"}};
  d["friction"] = {{"fr", 0.05}, {"n", 2.0}, {"p", 5.0}, {"alpha_delta_min", 0.05}, {"phi_deg", 28.5}, {"mu_max", 100.0},
                   {"sqrt_i2d_fixed", 0.0}};
  d["nx"] = 30;
  d["ny"] = 200;
  d["width"] = 0.15;
  d["height"] = 1.0;
  d["rho_g"] = 1.16;
  d["mu_g"] = 1.84e-5;
  d["rho_s"] = 2500.0;
  d["d_p"] = 3e-4;
  d["e"] = 0.8;
  d["alpha_max"] = 0.62;
  d["alpha_min_friction"] = 0.5;
  // OpenFOAM compatibility: g0 evaluated at min(alpha_s, g0_alpha_limit) in every kinetic-theory term
  // (its SinclairJackson radial model caps at alphaMinFriction: 0.5 in RAS/fluidisedBed); null: no cap
  d["g0_alpha_limit"] = nullptr;
  bubbling::add_shared_defaults(d);  // g, bed_level_alpha
  d["u_inlet"] = 0.25;
  d["alpha_bed"] = 0.55;
  d["bed_height"] = 0.5;
  d["theta0"] = 1e-4;
  d["cfl"] = 0.3;
  d["dt_max"] = 5e-4;
  d["theta_max"] = 1.0;
  d["gas_no_slip"] = true;
  d["solids_no_slip"] = false;
  d["theta"] = "algebraic";
  d["scheme"] = "backward_euler";
  // theta = transport: one linearised pass per step with a 1e-6 conduction solve (statistics of the
  // 30 x 200 no-slip bed over 1-3 s within 0.5 batch-means scatters of the converged form, 2.8x the
  // throughput; README); "converged" iterates to theta_tol
  d["theta_iteration"] = "linearised";
  d["theta_passes"] = 1;
  d["theta_tol"] = 1e-6;
  d["theta_solve_tol"] = 1e-6;
  d["pressure_solver"] = "mg";
  // "flux" (grid2d_momentum.cpp): conservative (the momentum budget's convection telescopes to
  // 0.02 % of the weight); "plain" alpha_s u.grad u leaves +2.2 % (30 x 200) of non-conservation
  d["solids_convection"] = "flux";
  d["solids_viscous"] = "lagged";
  // true: the continuity's solids fluxes are limited at alpha_max (grid2d_packing.cpp); false: unbounded
  d["packing_limiter"] = true;
  // true (with packing_limiter): outflows of a cell that would end below 0 are limited too
  d["positivity_limiter"] = true;
  d["solids_carried_mass"] = false;
  // "difference" (conservative, telescopes); "slope": OpenFOAM's non-conservative p_s' grad alpha_s
  d["solids_pressure_form"] = "difference";
  // "full": div(mu_s (grad u + grad u^T - 2/3 div u I)) (OpenFOAM's form); "laplacian": div(mu_s grad u)
  d["solids_stress"] = "full";
  d["t_end"] = 6.0;
  d["t_start_stats"] = 1.5;
  d["sample_dt"] = 1e-3;
  d["probe_heights"] = {0.1, 0.2, 0.3, 0.4};
  d["tol_dp"] = 0.02;
  d["tol_mass"] = 1e-12;
  d["tol_alpha_bound"] = 1e-4;
  d["expansion_min"] = 1.0;
  d["expansion_max"] = 1.6;
  return {"tfm_bubbling_bed",
          "2D bubbling fluidised bed (OpenFOAM RAS/fluidisedBed configuration, laminar, 300 K): time-mean solids "
          "fraction profiles, bed height, pressure-drop statistics vs the bed weight, cell-steps/s",
          d, run_tfm_bubbling_bed};
}

}  // namespace ktgf::harness::run
