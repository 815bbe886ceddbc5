// Two-fluid scenes of the 1D column solver (solver/tfm/column.hpp) against analytic references:
//   tfm_hcs            0D homogeneous cooling vs Haff's law; observed orders of BE and BDF2.
//   tfm_sedimentation  closed-column batch settling: the upper (Kynch) shock falls at the hindered
//                      settling velocity of the steady force balance; solids mass to round-off.
//   tfm_packed_bed     gas through a packed bed below U_mf: pressure drop vs the Ergun sum over
//                      the solver's own voidage profile, for a ladder of superficial velocities.
// Closures are chosen by catalogue id per slot ("closures": {"drag": "drag/gidaspow", ...}) through
// tfm::select, which rejects an id the solver does not carry (listing the accepted ones).
// Every scene reports cell-steps (cells x steps summed over its runs) and cell-steps per second
// of solver wall time in `results`; ctx.particle_steps carries the same count, so the summary's
// particle_steps_per_s is the cell-step rate for these scenes.
#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "scene_tfm_common.hpp"

namespace ktgf::harness::run {

namespace tfm = ktgf::solver::tfm;
using namespace tfm_common;

namespace {

// ---- tfm_hcs ------------------------------------------------------------------------------------
//
// Haff's law. With cells = 1 and no momentum, the column's theta equation is the 0D balance
//   (3/2) rho_s alpha dtheta/dt = -gamma_s,
//   gamma_s = 12 (1 - e^2) g0 rho_s alpha^2 theta^(3/2) / (d sqrt(pi))        (dissipation/lun)
// so dtheta/dt = -K theta^(3/2), K = 8 (1 - e^2) g0 alpha / (d sqrt(pi)). With y = theta^(-1/2),
// dy/dt = -(1/2) theta^(-3/2) dtheta/dt = K/2, hence
//   theta(t) = theta0 / (1 + K sqrt(theta0) t / 2)^2       (Haff 1983, J. Fluid Mech. 134, 401).
// g0 = g0(alpha, alpha_max) of the scene's radial_distribution model (the same function the
// solver calls; the reference is the exact solution of the ODE for that g0).
double haff(double theta0, double K, double t) {
  const double s = 1 + K * std::sqrt(theta0) * t / 2;
  return theta0 / (s * s);
}

bool run_tfm_hcs(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  tfm::ColumnSetup s = setup_from(cfg);
  if (cfg.at("closures").at("dissipation").get<std::string>() != "dissipation/lun")
    throw Error("closures.dissipation: tfm_hcs compares with Haff's law written for dissipation/lun");
  s.cells = 1;
  s.momentum = false;
  s.theta_equation = true;
  s.e = cfg.at("e").get<double>();
  if (!(s.e >= 0 && s.e < 1)) throw Error("e: must be in [0, 1) (e = 1 does not cool)");
  const double alpha = positive(cfg, "alpha_s"), theta0 = positive(cfg, "theta0"), t_end = positive(cfg, "t_end");
  if (alpha >= s.alpha_max) throw Error("alpha_s: must be < alpha_max");
  const json& ladder = cfg.at("dt_ladder");
  if (ladder.size() < 2) throw Error("dt_ladder: needs at least two time steps");
  std::vector<double> dts;
  for (std::size_t i = 0; i < ladder.size(); ++i) {
    const double dt = ladder[i].get<double>();
    if (!(dt > 0) || (i > 0 && !(dt < dts.back())))
      throw Error(fmt::format("dt_ladder[{}]: time steps must be > 0 and decreasing", i));
    dts.push_back(dt);
  }
  const double g0 = std::visit(
      [&](const auto& m) { return m(radial_distribution::Args<double>{alpha, s.alpha_max}); }, s.closures.radial);
  const double K = 8 * (1 - s.e * s.e) * g0 * alpha / (s.d_p * std::sqrt(ktgf::pi));
  const double t_haff = 2 / (K * std::sqrt(theta0));  // theta has fallen to theta0/4 at t = t_haff
  const double th_end = haff(theta0, K, t_end);
  results["g0"] = g0;
  results["haff_K"] = K;
  results["haff_time"] = t_haff;
  results["theta_haff_end"] = th_end;
  ctx.series.columns = {"scheme", "dt", "t", "theta", "theta_haff"};
  Meter meter;
  double min_theta = theta0;  // over every run and every step sample (the stress maps' boundedness)
  const std::vector<std::pair<std::string, tfm::TimeScheme>> schemes = {
      {"backward_euler", tfm::TimeScheme::backward_euler}, {"bdf2", tfm::TimeScheme::bdf2}};
  const double total = double(schemes.size() * dts.size());
  int run = 0;
  for (std::size_t si = 0; si < schemes.size(); ++si) {
    const auto& [name, scheme] = schemes[si];
    std::vector<double> errs;
    json rows = json::array();
    for (double dt : dts) {
      s.scheme = scheme;
      s.dt_max = dt;
      tfm::Column c(s);
      c.initialise({alpha}, theta0);
      ctx.series.row({double(si), dt, 0.0, theta0, theta0});
      const double every = t_end / 50;
      const bool ok = advance_column(c, ctx, meter, t_end, every, run / total, (run + 1) / total, [&] {
        ctx.series.row({double(si), dt, c.time(), c.theta()[0], haff(theta0, K, c.time())});
        min_theta = std::min(min_theta, c.theta()[0]);
      });
      min_theta = std::min(min_theta, c.theta()[0]);
      ++run;
      if (!ok) return false;
      const double err = std::abs(c.theta()[0] - th_end) / th_end;
      errs.push_back(err);
      rows.push_back({{"dt", dt}, {"steps", c.steps()}, {"theta_end", c.theta()[0]}, {"rel_error", err}});
    }
    json orders = json::array();
    for (std::size_t i = 1; i < errs.size(); ++i) {
      const double o = std::log(errs[i - 1] / errs[i]) / std::log(dts[i - 1] / dts[i]);
      orders.push_back(std::isfinite(o) ? o : 0.0);  // an exact (zero-error) run has no order: reported as 0
    }
    results[name] = {{"runs", rows}, {"observed_orders", orders}};
    const double expected = scheme == tfm::TimeScheme::backward_euler ? 1.0 : 2.0;
    const double ord = orders.back().get<double>();
    checks.push_back(check(fmt::format("{}: observed order (dt {:g} -> {:g})", name, dts[dts.size() - 2], dts.back()),
                           ord, expected, cfg.at("tol_order").get<double>() / expected,
                           "the two finest steps of the ladder are in the asymptotic range; the tolerance "
                           "(tol_order, absolute on the order) covers the next term of the error expansion"));
    const std::string tol_key = scheme == tfm::TimeScheme::backward_euler ? "tol_finest_be" : "tol_finest_bdf2";
    checks.push_back(check(fmt::format("{}: theta(t_end = {:g} s) at dt = {:g} vs Haff", name, t_end, dts.back()),
                           rows.back()["theta_end"].get<double>(), th_end,
                           cfg.at(tol_key).get<double>(),
                           "time-discretisation error of the finest step (first/second order in dt); the "
                           "Picard iteration converges to 1e-14"));
  }
  results["min_theta"] = min_theta;
  // the series' scheme column: 0 = backward_euler, 1 = bdf2
  results["series_scheme_codes"] = {{"backward_euler", 0}, {"bdf2", 1}};
  meter.report(ctx, results);
  return true;
}

// ---- tfm_sedimentation ---------------------------------------------------------------------------
//
// Hindered settling velocity of a uniform suspension in a closed column from the steady force
// balance of the two phases (independent of the solver's time stepping):
//   mixture: dp/dx = -(alpha_g rho_g + alpha rho_s) g;
//   solids:  beta (u_g - u_s) = alpha alpha_g (rho_s - rho_g) g;
//   zero net volume flux: u_g = -alpha u_s / alpha_g, so the slip is -u_s / alpha_g and
//   u_s = -alpha alpha_g^2 (rho_s - rho_g) g / beta(slip = |u_s| / alpha_g).
// Solved by bisection on w = -u_s (w beta(w) grows with w for every catalogue drag law).
// The upper interface (Kynch shock between suspension and clear gas) then sits at h0 + u_hs t.
// (hindered_velocity: scene_tfm_common.hpp)
bool run_tfm_sedimentation(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  tfm::ColumnSetup s = column_setup_from(cfg);
  const double alpha0 = positive(cfg, "alpha_s"), h0 = positive(cfg, "h0");
  if (alpha0 >= s.alpha_min_friction) throw Error("alpha_s: must be below alpha_min_friction (a suspension)");
  if (h0 >= s.height) throw Error("h0: must be below the column height");
  const double fallen = positive(cfg, "fraction_fallen");
  if (fallen >= 0.9) throw Error("fraction_fallen: must be < 0.9 (the shock must stay above the sediment)");
  tfm::Column c(s);
  c.initialise(bed_profile(s.cells, c.dx(), h0, alpha0), cfg.at("theta0").get<double>());
  const double m0 = c.diagnostics().solids_mass;
  const double u_hs = hindered_velocity(s, alpha0);
  const double t_end = fallen * h0 / std::abs(u_hs);
  const double level = 0.5 * alpha0;
  ctx.series.columns = {"t", "interface_height", "interface_height_exact", "solids_mass_drift"};
  ctx.series.row({0.0, c.interface_height(level), h0, 0.0});
  Meter meter;
  const int samples = cfg.at("samples").get<int>();
  if (samples < 4) throw Error(fmt::format("samples: {} (at least 4: the speed fit uses the second half)", samples));
  const bool ok = advance_column(c, ctx, meter, t_end, t_end / samples, 0.0, 1.0, [&] {
    ctx.series.row({c.time(), c.interface_height(level), h0 + u_hs * c.time(), c.diagnostics().solids_mass / m0 - 1});
  });
  if (!ok) return false;
  const auto d = c.diagnostics();
  const double h_num = c.interface_height(level), h_exact = h0 + u_hs * t_end;
  // the TVD front spreads over a few cells; the start-up of the velocity lags by ~ u_hs/g
  const double tol_abs = cfg.at("tol_front_cells").get<double>() * c.dx() + u_hs * u_hs / s.g;
  results["u_hindered"] = u_hs;
  results["u_terminal_stokes"] = (s.rho_s - s.rho_g) * s.g * s.d_p * s.d_p / (18 * s.mu_g);
  results["t_end"] = t_end;
  results["interface_height"] = h_num;
  results["interface_height_exact"] = h_exact;
  results["interface_error_m"] = h_num - h_exact;
  results["interface_tolerance_m"] = tol_abs;
  results["dx"] = c.dx();
  // how stiff the drag was per step: the mean step taken (the sampling interval t_end/samples
  // truncates steps) and the solver's own step from the final state, against the Stokes
  // relaxation time
  const double tau_p = s.rho_s * s.d_p * s.d_p / (18 * s.mu_g);
  results["tau_p_stokes"] = tau_p;
  results["dt_over_tau_p"] = c.steps() > 0 ? c.time() / double(c.steps()) / tau_p : 0.0;
  results["dt_stable_over_tau_p"] = c.stable_dt(s.dt_max) / tau_p;
  results["solids_mass_drift"] = d.solids_mass / m0 - 1;
  results["min_alpha_s"] = d.min_alpha;
  results["max_alpha_s"] = d.max_alpha;
  checks.push_back(check(fmt::format("interface height at t = {:.4g} s vs h0 + u_hs t", t_end), h_num, h_exact,
                         tol_abs / h_exact,
                         fmt::format("tol_front_cells = {} cells of TVD front width plus the start-up lag u_hs^2/g "
                                     "= {:.2e} m, relative to the exact height",
                                     cfg.at("tol_front_cells").get<double>(), u_hs * u_hs / s.g)));
  // Front speed: least-squares slope of the interface height over the second half of the run
  // (free of the start-up lag). Measured error 2.6 / 1.7 / 0.7 % at 100 / 200 / 400 cells: it
  // converges with dx (the smeared front's half-level crossing drifts while the limiter sharpens it).
  double st = 0, sh = 0, stt = 0, sth = 0, nn = 0;
  for (const auto& r : ctx.series.rows)
    if (r[0] >= 0.5 * t_end) {
      st += r[0], sh += r[1], stt += r[0] * r[0], sth += r[0] * r[1], nn += 1;
    }
  const double speed = (nn * sth - st * sh) / (nn * stt - st * st);
  results["interface_speed_fit"] = speed;
  checks.push_back(check("interface speed (fit over the second half) vs u_hs", speed, u_hs,
                         cfg.at("tol_front_speed").get<double>(),
                         "measured error 2.6 / 1.7 / 0.7 % at 100 / 200 / 400 cells (first order in dx): the "
                         "tolerance holds from 200 cells"));
  checks.push_back(check("solids mass drift (relative)", d.solids_mass / m0 - 1, 0.0, cfg.at("tol_mass").get<double>(),
                         "conservative finite-volume fluxes with closed walls: round-off only"));
  checks.push_back(check("min alpha_s (negative part)", std::min(d.min_alpha, 0.0), 0.0, 1e-14,
                         "the TVD flux and the implicit correction keep alpha_s >= 0 up to round-off"));
  meter.report(ctx, results);
  return true;
}

// ---- tfm_packed_bed -----------------------------------------------------------------------------
//
// Gas through a packed bed below minimum fluidisation, solids at rest. Gas momentum at a face:
//   0 = -alpha_g dp/dx - alpha_g rho_g g - beta (u_g - u_s),  u_s = 0,  u_g = U / alpha_g,
// so -dp/dx = rho_g g + beta U / alpha_g^2. With the Ergun branch of the drag (Gidaspow for
// alpha_s > 0.2, or drag/ergun), beta = 150 alpha^2 mu / (alpha_g d^2) + 1.75 alpha rho_g U / (alpha_g^2 d)
// (slip |u_g - u_s| = U / alpha_g), which gives per face
//   -dp/dx = 150 alpha^2 mu U / (alpha_g^3 d^2) + 1.75 alpha rho_g U^2 / (alpha_g^3 d) + rho_g g,
// Ergun (1952), Chem. Eng. Prog. 48, 89, at the local voidage plus the gas head. The reference sums
// this over the faces between two cell centres inside the bed, at the solver's own profile.
double ergun_sum(const tfm::Column& c, double U, std::size_t lo_cell, std::size_t hi_cell) {
  const auto& s = c.setup();
  const auto& al = c.alpha_s();
  double sum = 0;
  for (std::size_t f = lo_cell + 1; f <= hi_cell; ++f) {
    const double x = 0.5 * (al[f - 1] + al[f]), e = 1 - x;
    sum += (150 * x * x * s.mu_g * U / (e * e * e * s.d_p * s.d_p) + 1.75 * x * s.rho_g * U * U / (e * e * e * s.d_p) +
            s.rho_g * s.g) *
           c.dx();
  }
  return sum;
}

bool run_tfm_packed_bed(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  tfm::ColumnSetup s = column_setup_from(cfg);
  const double alpha0 = positive(cfg, "alpha_s"), t_end = positive(cfg, "t_end");
  if (alpha0 >= s.alpha_max) throw Error("alpha_s: must be < alpha_max");
  const int lo = integer(cfg, "probe_low_cell", 0), hi = integer(cfg, "probe_high_cell", 1);
  if (!(lo < hi && hi < s.cells)) throw Error("probe_high_cell: need probe_low_cell < probe_high_cell < cells");
  const json& ladder = cfg.at("u_superficial");
  if (ladder.empty()) throw Error("u_superficial: needs at least one velocity");
  ctx.series.columns = {"u_superficial", "t", "pressure_drop", "pressure_drop_ergun", "solids_mass_drift"};
  Meter meter;
  json runs = json::array();
  for (std::size_t i = 0; i < ladder.size(); ++i) {
    const double U = ladder[i].get<double>();
    if (!(U > 0)) throw Error(fmt::format("u_superficial[{}]: must be > 0", i));
    s.u_inlet = U;
    tfm::Column c(s);
    c.initialise(std::vector<double>(std::size_t(s.cells), alpha0), cfg.at("theta0").get<double>());
    const double m0 = c.diagnostics().solids_mass;
    const auto L = std::size_t(lo), H = std::size_t(hi);
    auto dp = [&] { return c.pressure()[L] - c.pressure()[H]; };
    const double n = double(ladder.size());
    const bool ok = advance_column(c, ctx, meter, t_end, t_end / 50, double(i) / n, double(i + 1) / n, [&] {
      ctx.series.row({U, c.time(), dp(), ergun_sum(c, U, L, H), c.diagnostics().solids_mass / m0 - 1});
    });
    if (!ok) return false;
    const double ref = ergun_sum(c, U, L, H), drift = c.diagnostics().solids_mass / m0 - 1;
    double us_max = 0, weight = 0;
    for (std::size_t f = 1; f <= H; ++f) us_max = std::max(us_max, std::abs(c.u_s()[f]));
    for (std::size_t k = L; k < H; ++k) weight += 0.5 * (c.alpha_s()[k] + c.alpha_s()[k + 1]) * (s.rho_s - s.rho_g) * s.g * c.dx();
    runs.push_back({{"u_superficial", U},
                    {"pressure_drop", dp()},
                    {"pressure_drop_ergun", ref},
                    {"rel_error", (dp() - ref) / ref},
                    {"buoyant_weight_between_probes", weight},
                    {"max_abs_u_s", us_max},
                    {"solids_mass_drift", drift},
                    {"steps", c.steps()}});
    if (dp() > weight) ctx.warn(fmt::format("u_superficial = {}: the pressure drop exceeds the buoyant bed weight "
                                            "(above minimum fluidisation?)", U));
    checks.push_back(check(fmt::format("U = {:g} m/s: pressure drop (cells {}-{}) vs Ergun sum", U, lo, hi), dp(), ref,
                           cfg.at("tol_pressure").get<double>(),
                           "Ergun branch of the drag at the local voidage, gas at rest relative to a fixed bed: "
                           "the face balance is exact, the residual is the remaining creep of the bed"));
    checks.push_back(check(fmt::format("U = {:g} m/s: max |u_s| below the probe [m/s]", U), us_max, 0.0,
                           cfg.at("tol_u_s").get<double>(), "a packed bed below U_mf is at rest (compaction creep)"));
    checks.push_back(check(fmt::format("U = {:g} m/s: solids mass drift (relative)", U), drift, 0.0,
                           cfg.at("tol_mass").get<double>(), "closed solids walls, conservative fluxes: round-off"));
  }
  results["runs"] = runs;
  meter.report(ctx, results);
  return true;
}

}  // namespace

SceneKind tfm_hcs_scene() {
  json d = material_defaults({});
  d["closures"] = closure_defaults("drag/gidaspow", "radial_distribution/carnahan_starling", "solids_pressure/lun",
                                   "frictional/johnson_jackson_pressure", "dissipation/lun");
  d["d_p"] = 1e-3;
  d["e"] = 0.8;
  d["alpha_s"] = 0.3;
  d["theta0"] = 1.0;
  d["t_end"] = 0.05;
  d["dt_ladder"] = {2e-4, 1e-4, 5e-5, 2.5e-5};
  d["tol_order"] = 0.1;
  d["tol_finest_be"] = 0.02;
  d["tol_finest_bdf2"] = 2e-4;
  return {"tfm_hcs", "two-fluid 0D homogeneous cooling: theta(t) vs Haff's law, observed orders of BE and BDF2", d,
          run_tfm_hcs};
}

}  // namespace ktgf::harness::run

namespace ktgf::harness::run {

using namespace tfm_common;

SceneKind tfm_sedimentation_scene() {
  json d = material_defaults({});
  d["closures"] = closure_defaults("drag/wen_yu", "radial_distribution/lun", "none",
                                   "frictional/johnson_jackson_pressure", "dissipation/lun");
  d["cells"] = 200;
  d["height"] = 0.5;
  d["d_p"] = 1e-4;
  d["e"] = 0.9;
  d["alpha_s"] = 0.1;
  d["h0"] = 0.4;
  d["theta0"] = 0.0;
  d["dt_max"] = 2e-4;
  d["cfl"] = 0.4;
  d["fraction_fallen"] = 0.25;
  d["samples"] = 100;
  d["tol_front_cells"] = 3.0;
  d["tol_front_speed"] = 0.03;
  d["tol_mass"] = 1e-13;
  return {"tfm_sedimentation",
          "two-fluid batch settling in a closed column: the upper shock falls at the hindered settling velocity of "
          "the steady force balance; solids mass conserved",
          d, run_tfm_sedimentation};
}

SceneKind tfm_packed_bed_scene() {
  json d = material_defaults({});
  d["closures"] = closure_defaults("drag/gidaspow", "radial_distribution/lun", "none",
                                   "frictional/johnson_jackson_pressure", "dissipation/lun");
  d["cells"] = 60;
  d["height"] = 0.3;
  d["d_p"] = 5e-4;
  d["e"] = 0.9;
  d["alpha_s"] = 0.55;
  d["theta0"] = 0.0;
  d["dt_max"] = 2e-4;
  d["cfl"] = 0.4;
  d["t_end"] = 1.0;
  d["u_superficial"] = {0.005, 0.01, 0.02};
  d["probe_low_cell"] = 2;
  d["probe_high_cell"] = 40;
  d["tol_pressure"] = 1e-3;
  d["tol_u_s"] = 1e-4;
  d["tol_mass"] = 1e-13;
  return {"tfm_packed_bed",
          "two-fluid packed bed below U_mf: pressure drop vs the Ergun sum over the solver's voidage profile, for a "
          "ladder of superficial velocities",
          d, run_tfm_packed_bed};
}

}  // namespace ktgf::harness::run
