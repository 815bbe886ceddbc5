// Scene tfm_mms_2d: verification of the 2D two-fluid solver's granular-temperature transport
// (solver/tfm/grid2d.hpp, theta_mode = transport) by a manufactured solution, and its time order.
//
// Part 1, space (grid ladder nx = ny = n): a steady manufactured granular temperature in a closed
// box (walls on all four sides, adiabatic: zero normal gradient), solids at rest at uniform alpha_s,
// no gravity:
//   theta_e = T0 (1 + A cos(pi x / W) cos(pi y / H)),
//   S_theta = gamma_s(theta_e) - div(kappa(theta_e) grad theta_e)       (granular_energy source)
//   f_s     = grad p_s(theta_e)                                          (solids momentum source)
// with gamma_s, kappa and p_s the catalogue models of the scene at the exact theta (div(kappa grad
// theta) = kappa lap theta + dkappa/dtheta |grad theta|^2, dkappa/dtheta by dual number). The
// momentum source keeps the solids at rest only if the discrete solids-pressure gradient matches
// it: the residual O(h^2) force drives a flow that the drag, the projection and the solids
// fraction correction must keep O(h^2) (reported: max speed). The full coupled step runs (closures,
// face predictor, projection, solids correction, theta Picard/PCG solve). Error: RMS over cells
// of theta - theta_e (cell-centre values) / T0; observed order between successive grids. Expected
// 2 (central conduction, second-order point source); tol_order is the margin.
// Part 2, time (dt ladder): homogeneous cooling of the same box at uniform theta0 against the
// exact solution of (3/2) rho_s alpha_s dtheta/dt = -gamma_s(theta) for gamma_s = c theta^(3/2)
// (dissipation/lun: exact power law), theta = theta0/(1 + c sqrt(theta0) t/(3 rho_s alpha_s))^2,
// to two cooling times; observed order of backward Euler (expected 1) and BDF2 (expected 2).
//
// Not covered here (open): wall energy fluxes. The manufactured velocities, solids fraction and
// pressure of the full system (steady, first order) are scene tfm_mms_2d_full
// (scene_tfm_mms2d_full.cpp, with its own open list: the unsteady order, moving/no-slip walls).
#include <fmt/format.h>

#include <cmath>

#include "ktgf/solver/tfm/grid2d.hpp"
#include "scene_tfm_common.hpp"

namespace ktgf::harness::run {

namespace tfm = ktgf::solver::tfm;
using namespace tfm_common;

namespace {

struct Meter2 {
  double seconds = 0;
  std::uint64_t cell_steps = 0;
  void add(double cs, double secs) {
    cell_steps += std::uint64_t(cs);
    seconds += secs;
  }
};

double order_of(double e_coarse, double e_fine, double ratio) {
  if (!(e_coarse > 0 && e_fine > 0)) return 0.0;
  return std::log(e_coarse / e_fine) / std::log(ratio);
}

kinetic::State<double> state_at(const tfm::Grid2DSetup& s, double alpha, double theta) {
  kinetic::State<double> st;
  st.alpha_s = alpha, st.rho_s = s.rho_s, st.d_p = s.d_p, st.theta = theta, st.e = s.e, st.alpha_max = s.alpha_max;
  st.g0 = std::visit([&](const auto& m) { return m(radial_distribution::Args<double>{alpha, s.alpha_max}); },
                     s.closures.base.radial);
  return st;
}

template <class V>
double eval(const V& slot, const kinetic::State<double>& st, bool derivative = false) {
  return std::visit(
      [&](const auto& m) -> double {
        if constexpr (std::is_same_v<std::decay_t<decltype(m)>, tfm::None>) return 0.0;
        else return derivative ? kinetic::d_dtheta(m, st) : m(st);
      },
      slot);
}

tfm::Grid2DSetup setup_2d(const json& cfg) {
  const tfm::ColumnSetup base = setup_from(cfg);
  tfm::Grid2DSetup s;
  s.rho_g = base.rho_g, s.mu_g = base.mu_g, s.rho_s = base.rho_s, s.alpha_max = base.alpha_max;
  s.alpha_min_friction = base.alpha_min_friction;
  s.d_p = positive(cfg, "d_p");
  s.e = cfg.at("e").get<double>();
  if (!(s.e > 0 && s.e <= 1)) throw Error(fmt::format("e: must be in (0, 1], got {}", s.e));
  s.width = positive(cfg, "width");
  s.height = positive(cfg, "height");
  s.g = 0.0;
  s.u_inlet = 0.0;
  s.closures.base = base.closures;
  const json& c = cfg.at("closures");
  s.closures.conductivity = tfm::select<tfm::ConductivityModel>("conductivity", c.at("conductivity").get<std::string>());
  if (std::holds_alternative<tfm::None>(s.closures.conductivity) ||
      std::holds_alternative<ktgf::conductivity::Lun>(s.closures.conductivity))
    throw Error("closures.conductivity: tfm_mms_2d needs a gas-free conductivity (conductivity/gidaspow or "
                "conductivity/syamlal_obrien; conductivity/lun reads the drag)");
  s.closures.exchange = tfm::None{};
  s.theta_mode = tfm::ThetaMode::transport;
  s.theta_tol = 1e-13;
  s.theta_max_iter = 100;
  return s;
}

struct SpaceRun {
  double err = 0, max_speed = 0;
  std::size_t steps = 0;
};

SpaceRun space_run(const json& cfg, int n, Meter2& meter) {
  tfm::Grid2DSetup s = setup_2d(cfg);
  s.nx = s.ny = n;
  const double alpha = positive(cfg, "alpha_s"), T0 = positive(cfg, "theta_mean"), A = positive(cfg, "theta_amplitude");
  if (A >= 1) throw Error("theta_amplitude: must be < 1 (theta_e > 0)");
  s.dt_max = positive(cfg, "dt_steady");
  const double W = s.width, H = s.height, kx = M_PI / W, ky = M_PI / H;
  const double dx = W / n, dy = H / n;
  const auto NX = std::size_t(n);
  std::vector<double> src(NX * NX), ex(NX * NX), fx((NX + 1) * NX, 0.0), fy(NX * (NX + 1), 0.0);
  const double pi1 = eval(s.closures.base.kinetic_pressure, state_at(s, alpha, 1.0));
  auto th = [&](double x, double y) { return T0 * (1 + A * std::cos(kx * x) * std::cos(ky * y)); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dy, t = th(x, y);
      const double tx = -T0 * A * kx * std::sin(kx * x) * std::cos(ky * y);
      const double ty = -T0 * A * ky * std::cos(kx * x) * std::sin(ky * y);
      const double lap = -(kx * kx + ky * ky) * (t - T0);
      const auto st = state_at(s, alpha, t);
      const double kap = eval(s.closures.conductivity, st), dkap = eval(s.closures.conductivity, st, true);
      const std::size_t c = std::size_t(i) + NX * std::size_t(j);
      src[c] = eval(s.closures.base.dissipation, st) - (kap * lap + dkap * (tx * tx + ty * ty));
      ex[c] = t;
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= n; ++i)
      fx[std::size_t(i) + (NX + 1) * std::size_t(j)] =
          pi1 * (-T0 * A * kx * std::sin(kx * i * dx) * std::cos(ky * (j + 0.5) * dy));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i < n; ++i)
      fy[std::size_t(i) + NX * std::size_t(j)] =
          pi1 * (-T0 * A * ky * std::cos(kx * (i + 0.5) * dx) * std::sin(ky * j * dy));
  s.sources = [src, fx, fy](const tfm::Grid2D&, double, double, tfm::Grid2DSources& o) {
    if (o.granular_energy.empty()) o.granular_energy = src, o.solids_x = fx, o.solids_y = fy;
  };
  tfm::Grid2D g(s);
  g.initialise(std::vector<double>(NX * NX, alpha), T0);
  const int max_steps = integer(cfg, "max_steady_steps", 10);
  const double t0 = now_s();
  double last = 0;
  for (int k = 0; k < max_steps; ++k) {
    g.step(s.dt_max);
    double sum = 0;
    for (double t : g.theta()) sum += t;
    if (k > 5 && std::abs(sum - last) < 1e-14 * std::abs(sum)) break;
    last = sum;
  }
  meter.add(double(NX * NX) * double(g.steps()), now_s() - t0);
  SpaceRun r;
  for (std::size_t c = 0; c < ex.size(); ++c) r.err += (g.theta()[c] - ex[c]) * (g.theta()[c] - ex[c]);
  r.err = std::sqrt(r.err / double(ex.size())) / T0;
  r.max_speed = g.diagnostics().max_speed;
  r.steps = g.steps();
  return r;
}

double time_run(const json& cfg, tfm::TimeScheme scheme, int steps, Meter2& meter, double& exact_out) {
  tfm::Grid2DSetup s = setup_2d(cfg);
  s.nx = s.ny = 4;
  s.scheme = scheme;
  const double alpha = positive(cfg, "alpha_s"), th0 = positive(cfg, "theta_mean");
  const auto st = state_at(s, alpha, 1.0);
  const double c = eval(s.closures.base.dissipation, st);
  if (!(c > 0)) throw Error("closures.dissipation: the time ladder needs a dissipation (e < 1)");
  const double tau = 3 * s.rho_s * alpha / (c * std::sqrt(th0)), t_end = positive(cfg, "cooling_times") * tau;
  s.dt_max = t_end / steps;
  tfm::Grid2D g(s);
  g.initialise(std::vector<double>(16, alpha), th0);
  const double t0 = now_s();
  for (int k = 0; k < steps; ++k) g.step(s.dt_max);
  meter.add(16.0 * steps, now_s() - t0);
  exact_out = th0 / ((1 + t_end / tau) * (1 + t_end / tau));
  return std::abs(g.theta()[5] - exact_out) / exact_out;
}

bool run_tfm_mms2d(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  Meter2 meter;
  const auto grids = cfg.at("grid_ladder").get<std::vector<int>>();
  const auto ladder = cfg.at("steps_ladder").get<std::vector<int>>();
  if (grids.size() < 3) throw Error("grid_ladder: needs 3 or more grids");
  if (ladder.size() < 3) throw Error("steps_ladder: needs 3 or more step counts");
  for (std::size_t i = 1; i < grids.size(); ++i)
    if (!(grids[i] > grids[i - 1] && grids[0] >= 4)) throw Error("grid_ladder: increasing, >= 4");
  for (std::size_t i = 1; i < ladder.size(); ++i)
    if (!(ladder[i] > ladder[i - 1] && ladder[0] >= 2)) throw Error("steps_ladder: increasing, >= 2");
  const double tol_order = positive(cfg, "tol_order");
  ctx.series.columns = {"part", "n", "error"};
  // part 1: space
  json rows = json::array();
  std::vector<double> errs;
  double worst_speed = 0;
  for (std::size_t k = 0; k < grids.size(); ++k) {
    const SpaceRun r = space_run(cfg, grids[k], meter);
    errs.push_back(r.err);
    worst_speed = std::max(worst_speed, r.max_speed);
    ctx.series.row({0.0, double(grids[k]), r.err});
    rows.push_back({{"n", grids[k]}, {"err_theta_rms", r.err}, {"max_speed", r.max_speed}, {"steps", r.steps}});
    ctx.tick(0.5 * double(k + 1) / double(grids.size()), meter.cell_steps);
    if (ctx.stopped()) return false;
  }
  json orders = json::array();
  for (std::size_t k = 1; k < errs.size(); ++k)
    orders.push_back(order_of(errs[k - 1], errs[k], double(grids[k]) / grids[k - 1]));
  results["space"] = {{"runs", rows}, {"observed_orders", orders}};
  const double fin = orders.back().get<double>();
  checks.push_back(check(fmt::format("space: observed order of theta ({} -> {} cells a side)", grids[grids.size() - 2],
                                     grids.back()),
                         std::min(fin, 2.0), 2.0, tol_order,
                         "second order expected (an order above 2 is capped at 2, not a failure): central conduction fluxes with face-mean kappa, cell-centre point "
                         "sources and errors (both O(h^2)); tol_order is the margin for the next term"));
  // part 2: time
  const std::vector<std::pair<const char*, tfm::TimeScheme>> schemes = {{"backward_euler", tfm::TimeScheme::backward_euler},
                                                                        {"bdf2", tfm::TimeScheme::bdf2}};
  int si = 0;
  for (const auto& [name, scheme] : schemes) {
    std::vector<double> e;
    json trows = json::array();
    for (int steps : ladder) {
      double exact = 0;
      e.push_back(time_run(cfg, scheme, steps, meter, exact));
      ctx.series.row({1.0 + si, double(steps), e.back()});
      trows.push_back({{"steps", steps}, {"rel_err_theta", e.back()}, {"theta_exact", exact}});
    }
    json o = json::array();
    for (std::size_t k = 1; k < e.size(); ++k) o.push_back(order_of(e[k - 1], e[k], double(ladder[k]) / ladder[k - 1]));
    results[std::string("time_") + name] = {{"runs", trows}, {"observed_orders", o}};
    const double expected = scheme == tfm::TimeScheme::bdf2 ? 2.0 : 1.0;
    checks.push_back(check(fmt::format("time, {}: observed order of theta (Haff cooling, {} -> {} steps)", name,
                                       ladder[ladder.size() - 2], ladder.back()),
                           std::min(o.back().get<double>(), expected), expected, tol_order,
                           std::string(scheme == tfm::TimeScheme::bdf2
                                           ? "variable-step BDF2 (first step backward Euler: a local O(dt^2) error, "
                                             "global order 2 kept); the Picard passes converge to theta_tol = 1e-13"
                                           : "backward Euler, implicit dissipation converged by Newton passes") +
                               "; exact solution of the model's own ODE, so only the time error is measured"));
    ++si;
    ctx.tick(0.5 + 0.25 * si, meter.cell_steps);
  }
  results["max_speed_space_runs"] = worst_speed;
  checks.push_back(check("space: solids at rest (max face speed / sqrt(theta_mean))",
                         worst_speed / std::sqrt(positive(cfg, "theta_mean")), 0.0, 1e-3,
                         "the solids momentum source balances grad p_s(theta_e) to O(h^2); the residual flow is "
                         "held by drag, projection and correction: 1e-3 of the thermal speed"));
  ctx.particle_steps = meter.cell_steps;
  results["cell_steps"] = meter.cell_steps;
  results["solver_time_s"] = meter.seconds;
  results["cell_steps_per_s"] = meter.seconds > 0 ? double(meter.cell_steps) / meter.seconds : 0.0;
  return true;
}

}  // namespace

SceneKind tfm_mms_2d_scene() {
  json d = material_defaults({});
  d["closures"] = closure_defaults("drag/gidaspow", "radial_distribution/lun", "solids_pressure/lun", "none",
                                   "dissipation/lun");
  d["closures"]["conductivity"] = "conductivity/gidaspow";
  d["d_p"] = 3e-4;
  d["e"] = 0.8;
  d["width"] = 0.04;
  d["height"] = 0.06;
  d["alpha_s"] = 0.35;
  d["theta_mean"] = 1e-2;
  d["theta_amplitude"] = 0.5;
  d["dt_steady"] = 10.0;
  d["max_steady_steps"] = 400;
  d["cooling_times"] = 2.0;
  d["grid_ladder"] = {8, 16, 32};
  d["steps_ladder"] = {20, 40, 80};
  d["tol_order"] = 0.15;
  return {"tfm_mms_2d",
          "two-fluid 2D manufactured granular temperature (conduction, dissipation, solids-pressure balance) on a grid "
          "ladder, and Haff-cooling time orders of BE and BDF2",
          d, run_tfm_mms2d};
}

}  // namespace ktgf::harness::run
