// Scene tfm_couette: granular Couette flow (homogeneous shear between moving walls) in the 2D
// two-fluid solver (solver/tfm/grid2d.hpp) against the Lun et al. (1984) simple-shear solution.
//
// Set-up: x-periodic strip of nx x ny cells, height H, no gravity; the bottom and top walls move in
// x at -U_w/2 and +U_w/2 (U_w = shear_rate H) for both phases; drag off (the reference is gas-free,
// the gas is carried along but exchanges no momentum or energy with the solids); theta transport
// with conduction (conductivity/lun), dissipation/lun, shear_viscosity/lun (its alpha_lun = the
// reference's a_lun), solids_pressure/lun, no frictional stress. Initial state: uniform alpha_s, the
// linear profile u = shear_rate (y - H/2) in both phases and theta = theta0_over_lun theta_Lun.
// Two wall types per alpha_s:
//   no_slip           no-slip walls, adiabatic for theta: the homogeneous simple shear at U_w/H is
//                     the exact steady state, so the whole strip must reach Lun's theta, p_s, tau.
//   johnson_jackson   Johnson-Jackson partial slip (slip relative to the moving wall) with its wall
//                     energy flux: a slip layer and a theta profile; in the core (the middle
//                     core_fraction of the rows) theta, p_s, tau are compared with Lun evaluated at
//                     the measured core shear rate and alpha_s. The deviation of the core from Lun
//                     is its conduction fraction (production - dissipation) / production, reported.
// Both: the x-momentum balance (the solids shear-stress profile as the solver discretises it, the
// wall stresses included: top = bottom = bulk at steady state), the mirror symmetry of the profile
// about mid-height (theta, alpha_s even, u_s odd) and the x-invariance of every field.
// Reference: granular_temperature/lun_simple_shear{,_pressure,_shear_stress} (the catalogue models
// the tfm_homogeneous_shear scene checks), at the measured core state.
// Series (CSV): the steady profile of every run (alpha_s, wall type, y, alpha, theta, u_s, p_s, tau).
// Step: dt = dt_shear / shear_rate, the CFL limit off (x-uniform flow has no x-transport). Measured:
// dt_shear = 0.05 runs, 0.1 diverges within 300 steps (JJ walls, alpha_s = 0.3; no-slip walls from
// theta_Lun / 2 likewise): an explicit coupling of the step (open; candidates: the lagged theta in
// the solids pressure gradient, the lagged viscosities), so the default is 0.04. Not the viscous
// diffusion: with solids_viscous = implicit (the solids viscous neighbours at the new level, issue 5)
// 0.07 runs, 0.08 loses the mirror symmetry at 2e-8 and 0.1 diverges at every alpha_s (lagged: 0.08
// runs; at 0.1 alpha_s = 0.3 diverges, 0.1 and 0.5 end off their tolerances). The JJ strip relaxes
// slowly (the slowest mode is the alpha_s / theta redistribution across the gap): t_end_shear_jj =
// 2000 shear times leaves a tau spread of 3e-4 at alpha_s = 0.3 (1e-14 at 0.1, 2e-5 at 0.5).
// Measured at H = 40 d_p, 20 rows: JJ cores deviate from Lun by -4.1 % (alpha_s 0.1), -2.1 % (0.3),
// +3.5 % (0.5) in theta, each equal to the core's conduction fraction (the walls drain energy at
// 0.1, 0.3 and feed it at 0.5); a wider gap would shrink it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ktgf/granular_temperature/lun_simple_shear.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"
#include "scene_tfm_common.hpp"

namespace ktgf::harness::run {

namespace tfm = ktgf::solver::tfm;
using namespace tfm_common;

namespace {

struct CouetteRun {
  double alpha_core = 0, gamma_core = 0, theta_core = 0, p_core = 0, tau_core = 0;
  double theta_lun = 0, p_lun = 0, tau_lun = 0, conduction_fraction = 0;
  double tau_bottom = 0, tau_top = 0, tau_spread = 0, asym = 0, x_var = 0, slip_bottom = 0;
  std::size_t steps = 0;
  double seconds = 0;
};

template <class V>
double eval_slot(const V& slot, const kinetic::State<double>& st) {
  return std::visit(
      [&](const auto& m) -> double {
        if constexpr (std::is_same_v<std::decay_t<decltype(m)>, tfm::None>) return 0.0;
        else return m(st);
      },
      slot);
}

tfm::Grid2DSetup couette_setup(const json& cfg) {
  const tfm::ColumnSetup base = setup_from(cfg);
  tfm::Grid2DSetup s;
  s.rho_g = base.rho_g, s.mu_g = base.mu_g, s.rho_s = base.rho_s, s.alpha_max = base.alpha_max;
  s.alpha_min_friction = base.alpha_min_friction;
  s.d_p = base.d_p;
  s.e = cfg.at("e").get<double>();
  if (!(s.e > 0 && s.e < 1)) throw Error(fmt::format("e: must be in (0, 1), got {}", s.e));
  s.nx = integer(cfg, "nx", 2);
  s.ny = integer(cfg, "ny", 4);
  s.height = positive(cfg, "height");
  s.width = s.height / s.ny * s.nx;  // square cells
  s.g = 0.0;
  s.u_inlet = 0.0;
  s.periodic_x = true;
  s.moving_walls = true;
  s.drag = false;
  s.gas_no_slip = true;
  s.solids_no_slip = true;
  s.closures.base = base.closures;
  if (!std::holds_alternative<tfm::None>(s.closures.base.friction_pressure))
    throw Error("closures.frictional_pressure: tfm_couette compares with the kinetic theory alone: none");
  if (!std::holds_alternative<dissipation::Lun>(s.closures.base.dissipation) ||
      !std::holds_alternative<solids_pressure::Lun>(s.closures.base.kinetic_pressure))
    throw Error("closures: tfm_couette compares with Lun et al. (1984): dissipation/lun and solids_pressure/lun");
  shear_viscosity::Lun visc{};
  visc.alpha_lun = cfg.at("alpha_lun").get<double>();
  if (!(visc.alpha_lun >= 1.0 && visc.alpha_lun <= 2.0))
    throw Error(fmt::format("alpha_lun = {}: must be in [1, 2] (Lun 1; MFiX 1.6)", visc.alpha_lun));
  s.closures.shear_viscosity = visc;
  s.closures.friction_viscosity = tfm::None{};
  s.closures.conductivity =
      tfm::select<tfm::ConductivityModel>("conductivity", cfg.at("closures").at("conductivity").get<std::string>());
  s.closures.exchange = tfm::None{};
  s.theta_mode = tfm::ThetaMode::transport;
  s.theta_tol = 1e-12;
  s.theta_max_iter = 50;
  s.pressure_tol = 1e-12;
  s.solids_viscous_implicit = solids_viscous_implicit_from(cfg);
  s.specularity = cfg.at("specularity").get<double>();
  s.e_wall = cfg.at("e_wall").get<double>();
  if (!(s.specularity > 0 && s.specularity <= 1)) throw Error("specularity: must be in (0, 1]");
  if (!(s.e_wall > 0 && s.e_wall <= 1)) throw Error("e_wall: must be in (0, 1]");
  return s;
}

CouetteRun couette_run(Context& ctx, const json& cfg, double alpha, bool jj, double frac0, double frac1, bool& ok) {
  tfm::Grid2DSetup s = couette_setup(cfg);
  s.solids_johnson_jackson = jj;
  const double gamma = positive(cfg, "shear_rate"), H = s.height, U = gamma * H;
  s.u_wall_bottom = -0.5 * U;
  s.u_wall_top = 0.5 * U;
  s.cfl = 1e6;  // x-uniform flow: u du/dx = 0, no x-transport; the step is set by dt_shear
  s.dt_max = positive(cfg, "dt_shear") / gamma;
  const double a_lun = std::get<shear_viscosity::Lun>(s.closures.shear_viscosity).alpha_lun;
  auto g0_of = [&](double a) {
    return std::visit([&](const auto& m) { return m(radial_distribution::Args<double>{a, s.alpha_max}); },
                      s.closures.base.radial);
  };
  auto lun = [&](double a, double gam, double& th, double& p, double& tau) {
    granular_temperature::Args<double> ga;
    ga.alpha_s = a, ga.rho_s = s.rho_s, ga.d_p = s.d_p, ga.e = s.e, ga.g0 = g0_of(a), ga.shear_rate = gam;
    granular_temperature::LunSimpleShearTheta rt{};
    rt.a_lun = a_lun;
    granular_temperature::LunSimpleShearPressure rp{};
    rp.theta.a_lun = a_lun;
    granular_temperature::LunSimpleShearShearStress rs{};
    rs.theta.a_lun = a_lun;
    th = rt(ga), p = rp(ga), tau = rs(ga);
  };
  auto state = [&](double a, double th) {
    kinetic::State<double> st;
    st.alpha_s = a, st.rho_s = s.rho_s, st.d_p = s.d_p, st.theta = th, st.e = s.e, st.g0 = g0_of(a);
    st.alpha_max = s.alpha_max;
    return st;
  };
  double th0 = 0, p0 = 0, tau0 = 0;
  lun(alpha, gamma, th0, p0, tau0);
  tfm::Grid2D g(s);
  const int nx = s.nx, ny = s.ny;
  const auto nc = std::size_t(nx) * std::size_t(ny), NXF = std::size_t(nx + 1);
  std::vector<double> u((NXF) * std::size_t(ny)), v(std::size_t(nx) * std::size_t(ny + 1), 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i <= nx; ++i) u[std::size_t(i) + NXF * std::size_t(j)] = gamma * ((j + 0.5) * g.dy() - 0.5 * H);
  g.initialise(std::vector<double>(nc, alpha), std::vector<double>(nc, positive(cfg, "theta0_over_lun") * th0), u, v,
               u, v);
  const double t_end = positive(cfg, jj ? "t_end_shear_jj" : "t_end_shear") / gamma;
  const double t0 = now_s();
  ok = true;
  while (g.time() < t_end * (1 - 1e-12)) {
    g.step(std::min(s.dt_max, t_end - g.time()));
    if ((g.steps() & 1023) == 0) {
      if (ctx.stopped()) {
        ok = false;
        return {};
      }
      ctx.tick(frac0 + (frac1 - frac0) * g.time() / t_end, ctx.particle_steps + nc * g.steps());
    }
  }
  CouetteRun r;
  r.seconds = now_s() - t0;
  r.steps = g.steps();
  // row profiles (column 0) and the x-invariance
  std::vector<double> al(static_cast<std::size_t>(ny), 0.0), th(al.size(), 0.0), us(al.size(), 0.0);
  const auto& A = g.alpha_s();
  const auto& T = g.theta();
  const auto& Us = g.u_s();
  for (int j = 0; j < ny; ++j) {
    const std::size_t c = g.cell(0, j);
    al[std::size_t(j)] = A[c], th[std::size_t(j)] = T[c];
    us[std::size_t(j)] = 0.5 * (Us[NXF * std::size_t(j)] + Us[NXF * std::size_t(j) + 1]);
    for (int i = 1; i < nx; ++i) {
      const std::size_t ci = g.cell(i, j), f = std::size_t(i) + NXF * std::size_t(j);
      r.x_var = std::max({r.x_var, std::abs(A[ci] - A[c]) / alpha, std::abs(T[ci] - T[c]) / th0,
                          std::abs(Us[f] - Us[NXF * std::size_t(j)]) / U});
    }
  }
  for (int j = 0; j < ny; ++j) {
    const std::size_t k = std::size_t(j), m = std::size_t(ny - 1 - j);
    r.asym = std::max({r.asym, std::abs(al[k] - al[m]) / alpha, std::abs(th[k] - th[m]) / th0,
                       std::abs(us[k] + us[m]) / U});
  }
  // core: the middle core_fraction of the rows (at least 2), shear rate by least squares
  const double cf = positive(cfg, "core_fraction");
  if (cf > 1) throw Error("core_fraction: must be <= 1");
  const int nrow = std::max(2, int(std::lround(cf * ny))), j0 = (ny - nrow) / 2;
  double sy = 0, su = 0, syy = 0, syu = 0;
  for (int j = j0; j < j0 + nrow; ++j) {
    const double y = (j + 0.5) * g.dy(), uu = us[std::size_t(j)];
    sy += y, su += uu, syy += y * y, syu += y * uu;
    r.alpha_core += al[std::size_t(j)] / nrow;
    r.theta_core += th[std::size_t(j)] / nrow;
  }
  r.gamma_core = (nrow * syu - sy * su) / (nrow * syy - sy * sy);
  lun(r.alpha_core, r.gamma_core, r.theta_lun, r.p_lun, r.tau_lun);
  const auto st = state(r.alpha_core, r.theta_core);
  r.p_core = eval_slot(s.closures.base.kinetic_pressure, st);
  const double mu = eval_slot(s.closures.shear_viscosity, st);
  r.tau_core = mu * r.gamma_core;
  const double prod = mu * r.gamma_core * r.gamma_core, diss = eval_slot(s.closures.base.dissipation, st);
  r.conduction_fraction = (prod - diss) / prod;
  // the x-momentum balance: the solver's shear-stress profile, walls included
  const std::vector<double> tau = g.shear_stress_profile(true);
  r.tau_bottom = tau.front(), r.tau_top = tau.back();
  const auto [lo, hi] = std::minmax_element(tau.begin(), tau.end());
  r.tau_spread = (*hi - *lo) / std::abs(tau[std::size_t(ny / 2)]);
  r.slip_bottom = 1.5 * us[0] - 0.5 * us[1] - s.u_wall_bottom;  // u_s extrapolated to the wall - U_w
  for (int j = 0; j < ny; ++j) {
    const auto sj = state(al[std::size_t(j)], th[std::size_t(j)]);
    const double tj = 0.5 * (tau[std::size_t(j)] + tau[std::size_t(j + 1)]);
    ctx.series.row({alpha, jj ? 1.0 : 0.0, (j + 0.5) * g.dy(), al[std::size_t(j)], th[std::size_t(j)], us[std::size_t(j)],
                    eval_slot(s.closures.base.kinetic_pressure, sj), tj});
  }
  return r;
}

bool run_tfm_couette(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  const json& al = cfg.at("alpha_s");
  if (al.empty()) throw Error("alpha_s: needs at least one solids fraction");
  std::vector<bool> walls;
  for (const auto& w : cfg.at("walls")) {
    const std::string n = w.get<std::string>();
    if (n == "no_slip") walls.push_back(false);
    else if (n == "johnson_jackson") walls.push_back(true);
    else throw Error(fmt::format("walls: '{}' is not one of no_slip, johnson_jackson", n));
  }
  if (walls.empty()) throw Error("walls: needs at least one wall type");
  ctx.series.columns = {"alpha_s", "johnson_jackson", "y", "alpha", "theta", "u_s", "p_s", "tau_xy"};
  const double tol_ns = positive(cfg, "tol_lun_no_slip"), tol_jj = positive(cfg, "tol_lun_jj");
  const double tol_bal = positive(cfg, "tol_balance"), tol_bal_jj = positive(cfg, "tol_balance_jj");
  const double tol_sym = positive(cfg, "tol_symmetry"), tol_x = positive(cfg, "tol_x_invariance");
  json runs = json::array();
  double seconds = 0;
  std::uint64_t cell_steps = 0;
  const std::size_t nruns = al.size() * walls.size();
  std::size_t k = 0;
  for (std::size_t ia = 0; ia < al.size(); ++ia) {
    const double a = al[ia].get<double>();
    if (!(a > 0 && a < 0.6)) throw Error(fmt::format("alpha_s[{}] = {}: must be in (0, 0.6)", ia, a));
    for (bool jj : walls) {
      bool ok = true;
      const CouetteRun r = couette_run(ctx, cfg, a, jj, double(k) / nruns, double(k + 1) / nruns, ok);
      ++k;
      if (!ok) return false;
      seconds += r.seconds;
      cell_steps += std::uint64_t(integer(cfg, "nx", 2) * integer(cfg, "ny", 4)) * r.steps;
      ctx.particle_steps = cell_steps;
      const std::string wn = jj ? "johnson_jackson" : "no_slip";
      runs.push_back({{"alpha_s", a}, {"walls", wn}, {"alpha_core", r.alpha_core}, {"shear_rate_core", r.gamma_core},
                      {"shear_rate_nominal", positive(cfg, "shear_rate")}, {"theta_core", r.theta_core},
                      {"theta_lun", r.theta_lun}, {"p_s_core", r.p_core}, {"p_s_lun", r.p_lun},
                      {"tau_core", r.tau_core}, {"tau_lun", r.tau_lun}, {"conduction_fraction_core", r.conduction_fraction},
                      {"tau_wall_bottom", r.tau_bottom}, {"tau_wall_top", r.tau_top},
                      {"tau_profile_spread", r.tau_spread}, {"asymmetry", r.asym}, {"x_variation", r.x_var},
                      {"slip_bottom", r.slip_bottom}, {"steps", r.steps}, {"solver_time_s", r.seconds}});
      const std::string tag = fmt::format("alpha_s = {:g}, {} walls", a, wn);
      const double tl = jj ? tol_jj : tol_ns;
      const std::string why =
          jj ? fmt::format("Lun's homogeneous balance at the measured core alpha_s and shear rate; the core's theta "
                           "departs from it by its conduction fraction (production - dissipation)/production = {:.3g} "
                           "(conduction carries the walls' energy flux through the core, H = {:g} d_p): the tolerance "
                           "bounds it",
                           r.conduction_fraction, positive(cfg, "height") / positive(cfg, "d_p"))
             : std::string("no-slip adiabatic walls: the homogeneous shear at U_w/H is the exact steady state of the "
                           "discrete equations; the tolerance is the decay of the initial theta transient (and the "
                           "Picard / PCG tolerances 1e-12)");
      checks.push_back(check(tag + ": core theta vs Lun et al. 1984 simple shear", r.theta_core, r.theta_lun, tl, why));
      checks.push_back(check(tag + ": core p_s vs Lun et al. 1984 simple shear", r.p_core, r.p_lun, tl, why));
      checks.push_back(check(tag + ": core shear stress vs Lun et al. 1984 simple shear", r.tau_core, r.tau_lun, tl, why));
      if (!jj)
        checks.push_back(check(tag + ": core shear rate vs U_w/H", r.gamma_core, positive(cfg, "shear_rate"), tol_ns,
                               "linear profile of the homogeneous state (no slip at the walls)"));
      checks.push_back(check(tag + ": x-momentum balance, max spread of tau_xy over the faces incl. both walls / tau_xy",
                             r.tau_spread, 0.0, jj ? tol_bal_jj : tol_bal,
                             jj ? "steady state: the spread is the remaining momentum transient (slowest mode: the "
                                  "alpha_s / theta redistribution across the gap), decaying; at t_end_shear_jj below "
                                  "the tolerance"
                                : "steady state: the wall and bulk stresses of the discrete x-momentum agree to the "
                                  "decayed transient and round-off"));
      checks.push_back(check(tag + ": mirror symmetry about mid-height (theta, alpha_s even, u_s odd)", r.asym, 0.0, tol_sym,
                             "the set-up is symmetric; the step breaks it only by round-off and solver tolerances"));
      checks.push_back(check(tag + ": x-invariance of alpha_s, theta, u_s (periodic x)", r.x_var, 0.0, tol_x,
                             "x-uniform initial state on a periodic strip: every column solves the same equations "
                             "(differences are round-off of the PCG sums)"));
    }
  }
  results["runs"] = runs;
  results["cell_steps"] = cell_steps;
  results["solver_time_s"] = seconds;
  results["cell_steps_per_s"] = seconds > 0 ? double(cell_steps) / seconds : 0.0;
  return true;
}

}  // namespace

SceneKind tfm_couette_scene() {
  json d = material_defaults({});
  d["closures"] = closure_defaults("drag/gidaspow", "radial_distribution/carnahan_starling", "solids_pressure/lun",
                                   "none", "dissipation/lun");
  d["closures"]["conductivity"] = "conductivity/lun";
  d["d_p"] = 1e-3;
  d["e"] = 0.9;
  d["alpha_lun"] = 1.6;
  d["nx"] = 4;
  d["ny"] = 20;
  d["height"] = 0.04;
  d["shear_rate"] = 100.0;
  d["alpha_s"] = {0.1, 0.3, 0.5};
  d["walls"] = {"no_slip", "johnson_jackson"};
  d["specularity"] = 0.5;
  d["solids_viscous"] = "lagged";
  d["e_wall"] = 0.9;
  d["theta0_over_lun"] = 0.5;
  d["dt_shear"] = 0.04;
  d["t_end_shear"] = 400.0;
  d["t_end_shear_jj"] = 2000.0;
  d["core_fraction"] = 0.2;
  d["tol_lun_no_slip"] = 1e-6;
  d["tol_lun_jj"] = 0.05;
  d["tol_balance"] = 1e-9;
  d["tol_balance_jj"] = 1e-3;
  d["tol_symmetry"] = 1e-8;
  d["tol_x_invariance"] = 1e-10;
  return {"tfm_couette",
          "two-fluid 2D granular Couette flow (x-periodic, moving no-slip / Johnson-Jackson walls): core theta, p_s, "
          "shear stress vs Lun et al. (1984), x-momentum balance, symmetry, x-invariance",
          d, run_tfm_couette};
}

}  // namespace ktgf::harness::run
