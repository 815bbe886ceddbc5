// CFD-DEM scene cfd_dem_settling (issue 6), two-way coupled DEM + 1D gas column (solver/coupling/):
// one particle settling in a closed column: the slip at steady state vs the force balance of the
// same drag law (the scheme's own terminal state, and the catalogue's isolated-sphere terminal
// velocity), the gas counter-flow (closed bottom: eps_g u_g + eps_s u_s = 0) and the bottom
// pressure carrying the particle's buoyant weight. Reports the momentum exchange residual and
// particle-steps/s with the coupling on and off. Shared set-up: scene_cfd_dem_common.hpp.
#include "ktgf/numerics/root.hpp"
#include "ktgf/numerics/terminal_velocity.hpp"
#include "ktgf/registry/registry.hpp"
#include "scene_cfd_dem_common.hpp"

namespace ktgf::harness::run {

namespace {

using namespace cfd_dem;

// ---- cfd_dem_settling ---------------------------------------------------------------------------

bool run_settling(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  const json& c = cfg.at("contact");
  const double d = pos(cfg, "diameter"), rho_s = pos(cfg, "density"), g = pos(cfg, "g");
  const double rho_g = pos(cfg.at("gas"), "rho_g"), mu_g = pos(cfg.at("gas"), "mu_g");
  if (!(rho_s > rho_g)) throw Error("density: must exceed gas.rho_g for the particle to settle");
  const double width = pos(cfg, "width_over_d") * d, height = pos(cfg, "height");
  const int cells = whole(cfg, "cells", 2);
  const double y_start = num(cfg, "start_height_fraction");
  if (!(y_start > 0 && y_start < 1)) throw Error("start_height_fraction: must be in (0, 1)");
  const cp::DragLaw drag = drag_from(cfg, false, ctx);
  const cp::CouplingOptions opt = options_from(cfg);
  const registry::Entry& cd = registry::get(cfg.at("reference_drag_coefficient").get<std::string>());
  if (cd.family != "drag_coefficient") throw Error("reference_drag_coefficient: not a drag_coefficient closure");
  const registry::ResolvedParams cpar = registry::resolve(cd, {});
  const double u_t_iso = numerics::terminal_velocity(
      [&](double re) {
        const registry::NamedPoint pt{{"re", re}};
        return registry::evaluate(cd, cpar, std::span<const registry::NamedPoint>(&pt, 1)).values[0];
      },
      numerics::SettlingSphere{d, rho_s, rho_g, mu_g, g});
  bool complete = true;
  with_cfd_engine(cfg, [&](auto& e) {
    using E = std::remove_reference_t<decltype(e)>;
    constexpr int D = E::dim, up = D - 1;
    make_box(e, c, width, height);
    Vec<D> x{}, v{};
    for (int k = 0; k < up; ++k) x[k] = 0.5 * width;
    x[up] = y_start * height;
    e.p.add(x, v, d / 2, rho_s);
    e.gravity[up] = -g;
    const double tau_p = rho_s * d * d / (18 * mu_g);
    e.dt = tau_p / pos(cfg, "steps_per_relaxation_time");
    e.nl.set_skin(0.1 * d);
    cp::GasColumn gas(gas_from(cfg, cells, height, cross_section<D>(width)));
    cp::CfdDem<E> cpl(e, gas, drag, opt);
    cpl.init();
    const double t_end = pos(cfg, "t_end_over_tau_p") * tau_p, t_avg = (1 - pos(cfg, "average_fraction")) * t_end;
    const double vp = Particles<D>::measure(d / 2), area = cross_section<D>(width);
    const double w_buoy = (rho_s - rho_g) * vp * g;
    ctx.series.columns = {"t", "y", "v_particle", "u_gas_at_particle", "slip", "phi_at_particle",
                          "pressure_drop_minus_head_times_area_over_buoyant_weight"};
    double s_slip = 0, s_v = 0, s_ug = 0, s_phi = 0, s_dp = 0, s_kappa = 0, s_flux = 0;
    int n_avg = 0;
    const auto every = std::max<std::uint64_t>(1, std::uint64_t(t_end / 400 / cpl.dt_gas()));
    const double t0 = cpu_seconds();
    while (e.time < t_end - 0.5 * cpl.dt_gas()) {
      const double vy0 = e.p.v[up][0];  // the velocity the step's deposition sees
      cpl.step();
      ctx.particle_steps += std::uint64_t(opt.substeps);
      const double vy = e.p.v[up][0], ug = cpl.ug_p[0];
      const double dpn = (gas.pressure_drop() - rho_g * g * height) * area / w_buoy;
      if (cpl.books.gas_steps % every == 0)
        ctx.series.row({e.time, e.p.x[up][0], vy, ug, ug - vy, cpl.phi_p[0], dpn});
      if (e.time >= t_avg) {
        s_slip += ug - vy;
        s_v += vy;
        s_ug += ug;
        s_phi += cpl.phi_p[0];
        s_dp += dpn;
        // self-interaction of the particle through its own pressure-gradient force:
        // V sum_f w_f (w_f F / V_f) / eps_g,f = kappa F
        const auto st = cp::stencil<1, D>(opt.kernel, cpl.grid(), cp::GasColumn::faces_loc, e.p, 0);
        double kap = 0;
        for (int q = 0; q < st.n; ++q) {
          const int f = st.idx[std::size_t(q)];
          kap += vp * st.w[std::size_t(q)] * st.w[std::size_t(q)] /
                 (cpl.grid().volume(cp::GasColumn::faces_loc, f) * gas.eps_g_face[std::size_t(f)]);
        }
        s_kappa += kap;
        double fl = 0;
        for (std::size_t f = 0; f < gas.flux_g.size(); ++f)
          fl += gas.flux_g[f] * cpl.grid().volume(cp::GasColumn::faces_loc, int(f));
        s_flux += (fl + vp * vy0) / (vp * std::abs(vy0));
        ++n_avg;
      }
      if ((cpl.books.gas_steps & 63) == 0) {
        if (ctx.stopped()) {
          complete = false;
          return;
        }
        ctx.tick(e.time / t_end, ctx.particle_steps);
      }
      if (e.p.x[up][0] < 2 * d) throw Error("the particle reached the bottom before t_end: raise height or lower t_end_over_tau_p");
    }
    const double wall = cpu_seconds() - t0;
    if (n_avg == 0) throw Error("average_fraction: no gas step in the averaging window");
    const double slip = s_slip / n_avg, phi = s_phi / n_avg, kappa = s_kappa / n_avg, dp = s_dp / n_avg;
    // the scheme's terminal state for this drag law: (beta/phi) V s (1 + kappa) = (rho_s - rho_g) V g
    double slip_ref = 0;
    drag.visit([&](const auto& law) {
      auto f = [&](double s) { return law(phi, rho_g, mu_g, d, s, 1.0) / phi * s * (1 + kappa) - (rho_s - rho_g) * g; };
      slip_ref = numerics::brent_expanding(f, 0.0, 0.1 * u_t_iso + 1e-9, 1e6, "cfd_dem_settling terminal slip");
    });
    results["u_t_isolated_catalogue"] = u_t_iso;
    results["slip_measured"] = slip;
    results["slip_force_balance_same_drag"] = slip_ref;
    results["particle_velocity"] = s_v / n_avg;
    results["gas_velocity_at_particle"] = s_ug / n_avg;
    results["phi_at_particle"] = phi;
    results["kappa_self_pressure"] = kappa;
    results["re_t"] = rho_g * slip * d / mu_g;
    results["tau_p_stokes"] = tau_p;
    results["kernel"] = opt.kernel.name();
    results["kernel_support_over_d"] = opt.kernel.support(gas.dy()) / d;
    results["cell_over_d"] = gas.dy() / d;
    results["exchange"] = books_out(cpl.books);
    results["coupling_time_share_main_run"] = cpl.coupling_seconds / wall;
    checks.push_back(check("terminal slip vs the force balance of the same drag law at the particle's phi", slip,
                           slip_ref, num(cfg, "tol_slip"),
                           "steady state of the scheme: beta(phi, s)/phi V s (1 + kappa) = buoyant weight, kappa "
                           "the particle's share of its own pressure-gradient force; the remaining approach "
                           "exp(-t/tau) and the face-crossing noise of the gas inertia average out"));
    checks.push_back(check("terminal slip vs catalogue isolated-sphere terminal velocity (reference C_D)", slip, u_t_iso,
                           num(cfg, "tol_isolated"),
                           "the drag law at phi ~ 1e-3 differs from its dilute limit by O(phi) (Wen-Yu: alpha_g^-2.65 "
                           "and alpha_g Re) and the pressure split adds kappa ~ phi"));
    checks.push_back(check("gas counter-flow: (sum_f eps_g u_g V_f + V_p v_p) / (V_p |v_p|)", s_flux / n_avg, 0.0, 1e-12,
                           "closed column: the mixture volume flux is zero at every face, so the gas displaced by the "
                           "particle flows up (eps_g u_g = -eps_s u_s): exact up to round-off"));
    checks.push_back(check("(p_bottom - p_top - rho_g g H) A / buoyant weight", dp, 1.0, num(cfg, "tol_pressure"),
                           "the gas carries the settling particle's weight to the bottom wall (two-way coupling); "
                           "deviation O(phi) from the face-averaged eps_g in the pressure-gradient split"));
    checks.push_back(exchange_check(cpl.books));
    results["throughput"] = throughput(e, gas, drag, opt, whole(cfg, "throughput_gas_steps", 1), ctx);
  });
  return complete;
}

}  // namespace

SceneKind cfd_dem_settling_scene() {
  json d = cfd_dem::common_defaults();
  d["drag"] = "drag/wen_yu";
  d["kernel"] = {{"type", "cell"}, {"half_width_cells", 1}};
  d["substeps"] = 10;
  d["diameter"] = 1e-4;
  d["density"] = 2500.0;
  d["width_over_d"] = 10.0;
  d["height"] = 0.5;
  d["cells"] = 500;
  d["start_height_fraction"] = 0.95;
  d["reference_drag_coefficient"] = "drag_coefficient/schiller_naumann";
  d["steps_per_relaxation_time"] = 1000.0;
  d["t_end_over_tau_p"] = 8.0;
  d["average_fraction"] = 0.2;
  d["tol_slip"] = 1e-3;
  d["tol_isolated"] = 1e-2;
  d["tol_pressure"] = 5e-3;
  d["throughput_gas_steps"] = 200;
  return {"cfd_dem_settling",
          "two-way CFD-DEM: one particle settling in a closed gas column (terminal slip, counter-flow, pressure)", d,
          run_settling};
}

}  // namespace ktgf::harness::run
