// CFD-DEM bed scenes (issue 6), two-way coupled DEM + 1D gas column (solver/coupling/):
//   cfd_dem_packed_bed   a bed under a ladder of superficial velocities: pressure drop vs the
//                        catalogue's packed_bed/ergun below U_mf, vs the buoyant bed weight per
//                        area above; observed U_mf vs fluidization/u_mf_force_balance for the same
//                        drag law at the bed's own solids fraction.
//   cfd_dem_binary_bed   the seed's binary bed (light small "blue" and heavy "red" particles)
//                        fluidised: segregation index over time (polydisperse drag), pressure drop
//                        vs the bed weight.
// Both report the particles' momentum balance over the averaging window (gas dp + floor load -
// lid load - momentum rate = buoyant weight: where the weight goes when the gas does not carry it),
// the momentum exchange residual and particle-steps/s with the coupling on and off.
// Shared set-up: scene_cfd_dem_common.hpp.
//
// Kernel width (measured on the validation-quick beds, 5 d x 5 d cross-section): with cloud-in-cell
// on cells of 2 d (support +-2 d) the fluidised bed on the 1D gas breathes (bed height +-7 %,
// period ~0.09 s at 1.25 U_mf, ~0.15 s in the binary bed: voidage waves, the 1D form of slugging)
// and lands on the floor, which then takes 4-8 % of the weight on average: dp -8.3 % (300
// particles), -2.4 % (600), binary -5.6..-9.3 %. The exchange books and the momentum balance
// (dp + floor - lid - rate = weight, 0.985-0.99) show the weight is not lost, only carried by the
// floor. A support of +-3..4.5 d (hat over 2-3 cells of 1.5 d; std 1.2-1.8 d) filters the shortest
// voidage waves: packed 1.25 U_mf dp -0.07 %, floor 1.2 %; binary dp -3.4..-4.1 % over 3 seeds,
// floor 2.3-3.0 %. Wider (a hat over 2 cells of 2 d, or the 2D-bubbling set-up's width on short
// beds) smears the top surface: the fixed-bed dp falls 4-16 % below the Ergun sum in a 10 d bed
// and the observed U_mf moves +14..21 %; hence more particles (600) for the packed quick version.
// A wider voidage-only kernel (voidage_kernel, exchange stencils unchanged) did not stop the
// breathing (binary -7.1 %), nor did face_voidage_from_faces alone (it closes the balance to
// 0.999 but moves the fixed-bed dp to -8 % of the face-voidage Ergun sum).
#include <memory>

#include "ktgf/harness/stats.hpp"
#include "ktgf/numerics/root.hpp"
#include "ktgf/registry/registry.hpp"
#include "scene_cfd_dem_common.hpp"

namespace ktgf::harness::run {

namespace {

using namespace cfd_dem;

// ---- cfd_dem_packed_bed -------------------------------------------------------------------------

bool run_packed_bed(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  BedSpec b;
  b.n = std::size_t(whole(cfg, "n_particles", 1));
  b.d = pos(cfg, "diameter");
  b.rho = pos(cfg, "density");
  b.spread = num(cfg, "size_spread");
  if (b.spread < 0 || b.spread >= 0.5) throw Error("size_spread: must be in [0, 0.5)");
  b.seed = cfg.at("seed").get<std::uint64_t>();
  const double g = pos(cfg, "g"), rho_g = pos(cfg.at("gas"), "rho_g"), mu_g = pos(cfg.at("gas"), "mu_g");
  const std::vector<double> ladder = cfg.at("u_over_umf").get<std::vector<double>>();
  if (ladder.empty()) throw Error("u_over_umf: needs at least one value");
  for (std::size_t i = 0; i < ladder.size(); ++i)
    if (!(ladder[i] > 0) || (i && ladder[i] <= ladder[i - 1]))
      throw Error(fmt::format("u_over_umf[{}] = {}: the ladder must be positive and increasing", i, ladder[i]));
  const cp::DragLaw drag = drag_from(cfg, b.spread > 0, ctx);
  const cp::CouplingOptions opt = options_from(cfg);
  const registry::Entry& ergun = registry::get(cfg.at("packed_bed").get<std::string>());
  if (ergun.family != "packed_bed") throw Error("packed_bed: not a closure of family packed_bed");
  const registry::ResolvedParams epar = registry::resolve(ergun, {});
  const double packed_below = num(cfg, "packed_below"), fluidised_above = num(cfg, "fluidised_above");
  bool complete = true;
  with_cfd_engine(cfg, [&](auto& e) {
    using E = std::remove_reference_t<decltype(e)>;
    constexpr int D = E::dim, up = D - 1;
    const BedBox box = build_bed(e, cfg, b, ctx);
    const double area = box.area, height = box.height, weight = box.weight, vs = box.solids_volume;
    cp::GasColumnSetup gs = gas_from(cfg, box.cells, height, area);
    gs.u_inlet = 0;
    cp::GasColumn gas(gs);
    auto cpl = std::make_unique<cp::CfdDem<E>>(e, gas, drag, opt);
    cpl->init();
    const double t_settle = pos(cfg, "t_settle"), t_hold = pos(cfg, "t_hold");
    const double avg = pos(cfg, "average_fraction");
    const double n_phase = 1.0 + double(ladder.size());
    ctx.series.columns = {"t", "u_superficial", "pressure_drop_minus_head", "bed_weight_per_area", "floor_load_per_area",
                          "bed_height"};
    auto bed_top = [&] {
      double t = 0;
      for (std::size_t i = 0; i < e.p.size(); ++i) t = std::max(t, e.p.x[up][i] + e.p.r[i]);
      return t;
    };
    const auto every = std::max<std::uint64_t>(1, std::uint64_t(t_hold / 40 / cpl->dt_gas()));
    double u_now = 0;
    auto row = [&] {
      if (cpl->books.gas_steps % every) return;
      ctx.series.row({e.time, u_now, gas.pressure_drop() - rho_g * g * height, weight, -e.wall_load[0][up] / area,
                      bed_top()});
    };
    const double tw0 = cpu_seconds();
    if (!run_until(*cpl, e, ctx, t_settle, 0, 1 / n_phase, row)) {
      complete = false;
      return;
    }
    const BedState bed = bed_state(gas);
    // The settled bed's voidage. U_mf ~ eps^3 / (1 - eps) moves ~10 % per 0.01 of alpha_s, so the
    // prediction needs the packing of this run, measured robustly:
    //  - the deposited face voidage (the field the gas and the particles' drag see): the force
    //    balance of the same drag law face by face, sum_f beta(eps_f, U/eps_f) U/eps_f^2 dy_f =
    //    weight (the two-fluid form of fluidization/u_mf_force_balance over the bed's own profile,
    //    walls and surface included) -> u_mf_predicted, which sets the ladder;
    //  - the bed-average alpha_s = V_s / (A H), H where the deposited eps_s profile falls to half the
    //    interior value (the mean surface: a symmetric kernel keeps the half point of a step), for
    //    the catalogue's uniform fluidization/u_mf_force_balance (-> u_mf_catalogue_uniform).
    // The former estimate, H = 2 <y>_V after settling, moved by 3 % between seeds (the sparse top
    // layer and the loose floor layer weigh in the centroid): alpha_s 0.634 / 0.652 / 0.640 / 0.640
    // and the prediction 0.452 / 0.398 / 0.448 / 0.448 m/s for seeds 1-4 (observed 0.483 / 0.447 /
    // 0.477 / 0.479 m/s: +6.9 / +12.2 / +6.7 / +6.9 %).
    double yv = 0;
    for (std::size_t i = 0; i < e.p.size(); ++i) yv += Particles<D>::measure(e.p.r[i]) * e.p.x[up][i];
    const double h_centroid = 2 * yv / vs, phi_centroid = vs / (area * h_centroid);
    const std::vector<double> eg_settled = gas.eps_g_face;
    const std::vector<double> es_settled = gas.eps_s;
    double h_half = gas.dy() * gas.cells();
    for (int k = bed.hi; k < gas.cells(); ++k) {
      const double lo = es_settled[std::size_t(k - 1)], hi = es_settled[std::size_t(k)], half = 0.5 * bed.phi;
      if (hi <= half && lo > half) {
        h_half = (double(k) - 0.5 + (lo - half) / (lo - hi)) * gas.dy();
        break;
      }
    }
    const double phi_avg = vs / (area * h_half), h_bed = h_half;
    // the catalogue's uniform U_mf for the same drag law at the bed-average solids fraction
    const registry::Entry& umf_e = registry::get("fluidization/u_mf_force_balance");
    const registry::ResolvedParams upar =
        registry::resolve(umf_e, {{"drag", std::string(drag.id())}, {"alpha_s_mf", phi_avg}});
    const registry::NamedPoint upt{{"d_p", b.d}, {"rho_s", b.rho}, {"rho_g", rho_g}, {"mu_g", mu_g}, {"g", g}};
    const double u_mf_uniform = registry::evaluate(umf_e, upar, std::span<const registry::NamedPoint>(&upt, 1)).values[0];
    // the same drag law's force balance over the settled face voidage
    const cp::Grid<1> grid1 = gas.grid(up);
    auto field_dp = [&](const std::vector<double>& egf, double U) {
      double dr = 0;
      drag.visit([&](const auto& law) {
        for (std::size_t f = 0; f < egf.size(); ++f) {
          const double eg = egf[f], ctrl = grid1.volume(cp::GasColumn::faces_loc, int(f)) / area;
          if (eg >= 1.0) continue;
          const double slip = U / eg;
          dr += law(1 - eg, rho_g, mu_g, b.d, slip, 1.0) * slip / eg * ctrl;
        }
      });
      return dr;
    };
    const double u_mf_pred = numerics::brent_expanding([&](double U) { return field_dp(eg_settled, U) / weight - 1.0; },
                                                       0.0, 1e-3, 1e3, "cfd_dem_packed_bed: U_mf over the settled voidage");
    json runs = json::array();
    std::vector<double> us, dps;
    for (std::size_t li = 0; li < ladder.size(); ++li) {
      const double U = ladder[li] * u_mf_pred;
      u_now = U;
      cp::GasColumnSetup s2 = gas.setup();
      s2.u_inlet = U;
      // new inlet: rebuild the gas with the same grid (its fields follow from the particles)
      gas = cp::GasColumn(s2);
      cpl = std::make_unique<cp::CfdDem<E>>(e, gas, drag, opt);
      cpl->init();
      const double t0 = e.time, t_a = t0 + (1 - avg) * t_hold;
      MomentumBalance<E> mb;
      mb.area = area;
      mb.head = rho_g * g * height;
      double s_ergun = 0, s_drag_ref = 0, s_h = 0;
      const bool ok = run_until(*cpl, e, ctx, t0 + t_hold, (1 + double(li)) / n_phase, (2 + double(li)) / n_phase, [&] {
        row();
        if (e.time < t_a) return;
        mb.sample(e, gas);
        s_h += bed_top();
        // Ergun (catalogue) and the drag law's own packed-bed sum over the faces, at the face voidage
        double er = 0, dr = 0;
        drag.visit([&](const auto& law) {
          for (std::size_t f = 0; f < gas.eps_g_face.size(); ++f) {
            const double eg = gas.eps_g_face[f], ctrl = cpl->grid().volume(cp::GasColumn::faces_loc, int(f)) / area;
            if (eg >= 1.0) continue;
            const double slip = U / eg;
            dr += law(1 - eg, rho_g, mu_g, b.d, slip, 1.0) * slip / eg * ctrl;
            const registry::NamedPoint pt{
                {"d_p", b.d}, {"voidage", eg}, {"u_superficial", U}, {"rho_g", rho_g}, {"mu_g", mu_g}};
            er += registry::evaluate(ergun, epar, std::span<const registry::NamedPoint>(&pt, 1)).values[0] * ctrl;
          }
        });
        s_ergun += er;
        s_drag_ref += dr;
      });
      if (!ok) {
        complete = false;
        return;
      }
      if (mb.n == 0) throw Error("average_fraction: no gas step in the averaging window");
      const double dp = mb.dp(), er = s_ergun / mb.n, dr = s_drag_ref / mb.n;
      us.push_back(U);
      dps.push_back(dp);
      json run = mb.out(weight);
      run.update({{"u_superficial", U}, {"u_over_umf_predicted", ladder[li]}, {"ergun_sum", er}, {"drag_law_sum", dr},
                  {"bed_height", s_h / mb.n}, {"exchange_max_residual", cpl->books.max_residual}});
      runs.push_back(run);
      const std::string tag = fmt::format("U = {:.3g} m/s ({:g} U_mf,pred): ", U, ladder[li]);
      if (ladder[li] <= packed_below) {
        checks.push_back(check(tag + "pressure drop vs Ergun (" + std::string(ergun.id()) + ") sum at the deposited "
                                     "face voidage",
                               dp, er, num(cfg, "tol_ergun"),
                               "fixed bed: the gas momentum balance is Ergun face by face for a drag whose dense "
                               "branch is Ergun (Gidaspow); the drag per particle is taken at the particle's "
                               "interpolated phi and slip, the sum at the face average (nonlinear), and the "
                               "top-surface faces use the drag law's dilute branch"));
        checks.push_back(check(tag + "pressure drop vs the same drag law's fixed-bed sum", dp, dr,
                               num(cfg, "tol_ergun"), "as above without the Ergun/drag-law difference"));
      } else if (ladder[li] >= fluidised_above) {
        checks.push_back(check(tag + "pressure drop vs buoyant bed weight per area", dp, weight,
                               num(cfg, "tol_weight"),
                               "fluidised: the gas carries the buoyant weight (time average over the hold; the "
                               "floor takes the rest, see floor_load_over_weight and the momentum balance)"));
      }
      checks.push_back(balance_check(tag, mb.closure(weight), num(cfg, "tol_balance")));
      checks.push_back(exchange_check(cpl->books));
    }
    // observed U_mf: fit dp = a U + b U^2 to the fixed-bed points (u/U_mf,pred <= packed_below and dp < packed_fit_max x weight),
    // intersect with the bed weight (Kunii & Levenspiel's construction).
    double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
    int np = 0;
    for (std::size_t i = 0; i < us.size(); ++i) {
      if (ladder[i] > packed_below || dps[i] >= num(cfg, "packed_fit_max") * weight) continue;
      const double u = us[i];
      s11 += u * u;
      s12 += u * u * u;
      s22 += u * u * u * u;
      r1 += u * dps[i];
      r2 += u * u * dps[i];
      ++np;
    }
    double u_mf_obs = 0, fa = 0, fb = 0;
    if (np >= 2) {
      const double det = s11 * s22 - s12 * s12;
      fa = (r1 * s22 - r2 * s12) / det;
      fb = (s11 * r2 - s12 * r1) / det;
    } else if (np == 1) {
      fa = r1 / s11;
    }
    // the fluidised branch: the measured plateau (mean dp of the fluidised points), else the weight
    double plateau = 0;
    int nf = 0;
    for (std::size_t i = 0; i < us.size(); ++i)
      if (ladder[i] >= fluidised_above) plateau += dps[i], ++nf;
    plateau = nf ? plateau / nf : weight;
    if (np >= 1) {
      const double disc = fa * fa + 4 * fb * plateau;
      u_mf_obs = (std::abs(fb) > 1e-300 && disc >= 0) ? (-fa + std::sqrt(disc)) / (2 * fb) : plateau / fa;
    } else {
      ctx.warn("no fixed-bed point below packed_fit_max x weight: no observed U_mf");
    }
    results["runs"] = runs;
    results["bed_solids_fraction_interior_cells"] = bed.phi;
    results["bed_solids_fraction_average"] = phi_avg;
    results["bed_height_settled"] = h_bed;
    results["bed_probe_cells"] = {bed.lo, bed.hi};
    results["bed_weight_per_area"] = weight;
    results["u_mf_predicted"] = u_mf_pred;
    results["u_mf_prediction"] = "the drag law's force balance over the settled bed's deposited face voidage";
    results["u_mf_catalogue_uniform"] = u_mf_uniform;
    results["bed_height_centroid"] = h_centroid;
    results["bed_solids_fraction_centroid"] = phi_centroid;
    results["fluidised_plateau"] = {{"pressure_drop_minus_head", plateau}, {"points", nf}};
    results["u_mf_observed"] = u_mf_obs;
    results["fixed_bed_fit"] = {{"a", fa}, {"b", fb}, {"points", np}};
    results["kernel"] = opt.kernel.name();
    results["voidage_kernel"] = opt.voidage().name();
    results["cell_over_d"] = gas.dy() / b.d;
    results["cells"] = box.cells;
    results["n_particles"] = e.p.size();
    results["run_cpu_s"] = cpu_seconds() - tw0;
    if (np >= 1) {
      checks.push_back(check("observed U_mf (fixed-bed fit meets the fluidised plateau) vs the same drag law's force "
                             "balance over the settled bed's deposited voidage",
                             u_mf_obs, u_mf_pred, num(cfg, "tol_umf"),
                             "both from this run's packing (no fixed eps_mf): the fixed-bed dp runs 1.3-1.5 % below "
                             "the drag-law sum (drag per particle at its interpolated phi and slip vs the face "
                             "average; nonlinear), i.e. ~+1.2 % in U_mf; the fit is a two-parameter Ergun form through "
                             "the fixed-bed points extrapolated to the plateau, and the bed rearranges slightly under "
                             "the gas (the settled field is the one before the gas is on)"));
      // the catalogue's uniform balance at the bed-average alpha_s, reported (not a check): the
      // settled profile is not uniform (a loose floor layer, and the top surface spread by the
      // kernel over +-3 d at low alpha_s, where the drag per solids volume is small), so the
      // uniform prediction sits 7-10 % below the profile's, which the DEM bed follows
      results["u_mf_observed_over_catalogue_uniform"] = u_mf_obs / u_mf_uniform;
      results["u_mf_predicted_over_catalogue_uniform"] = u_mf_pred / u_mf_uniform;
    }
    results["throughput"] = throughput(e, gas, drag, opt, whole(cfg, "throughput_gas_steps", 1), ctx);
  });
  return complete;
}

// ---- cfd_dem_binary_bed -------------------------------------------------------------------------

/// Segregation index S = (<y>_light - <y>_heavy) / <y>_all: 0 mixed, 1 for two equal-volume
/// layers with the light one on top, -1 inverted.
template <int D>
double segregation(const Particles<D>& p) {
  double yl = 0, yh = 0, ya = 0;
  std::size_t nl = 0, nh = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double y = p.x[D - 1][i];
    ya += y;
    if (p.type[i]) {
      yl += y;
      ++nl;
    } else {
      yh += y;
      ++nh;
    }
  }
  if (!nl || !nh) return 0.0;
  return (yl / double(nl) - yh / double(nh)) / (ya / double(p.size()));
}

bool run_binary_bed(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  BedSpec b;
  b.n = std::size_t(whole(cfg, "n_particles", 2));
  b.d = pos(cfg, "heavy_diameter");
  b.rho = pos(cfg, "heavy_density");
  b.d2 = pos(cfg, "light_diameter");
  b.rho2 = pos(cfg, "light_density");
  b.frac2 = num(cfg, "light_number_fraction");
  if (!(b.frac2 > 0 && b.frac2 < 1)) throw Error("light_number_fraction: must be in (0, 1)");
  if (!(b.rho2 < b.rho)) throw Error("light_density: must be below heavy_density");
  b.seed = cfg.at("seed").get<std::uint64_t>();
  const double g = pos(cfg, "g"), rho_g = pos(cfg.at("gas"), "rho_g"), mu_g = pos(cfg.at("gas"), "mu_g");
  const cp::DragLaw drag = drag_from(cfg, b.d2 != b.d, ctx);
  const cp::CouplingOptions opt = options_from(cfg);
  bool complete = true;
  with_cfd_engine(cfg, [&](auto& e) {
    using E = std::remove_reference_t<decltype(e)>;
    constexpr int up = E::dim - 1;
    const BedBox box = build_bed(e, cfg, b, ctx);
    const double area = box.area, height = box.height, weight = box.weight;
    // U_mf of each species alone from the catalogue (same drag, alpha_s_mf from the scene)
    const registry::Entry& umf_e = registry::get("fluidization/u_mf_force_balance");
    const registry::ResolvedParams upar = registry::resolve(
        umf_e, {{"drag", std::string(drag.id())}, {"alpha_s_mf", num(cfg, "alpha_s_mf")}});
    auto umf = [&](double d, double rho) {
      const registry::NamedPoint pt{{"d_p", d}, {"rho_s", rho}, {"rho_g", rho_g}, {"mu_g", mu_g}, {"g", g}};
      return registry::evaluate(umf_e, upar, std::span<const registry::NamedPoint>(&pt, 1)).values[0];
    };
    const double umf_h = umf(b.d, b.rho), umf_l = umf(b.d2, b.rho2);
    const double U = pos(cfg, "u_over_umf_heavy") * umf_h;
    cp::GasColumnSetup gs = gas_from(cfg, box.cells, height, area);
    gs.u_inlet = 0;
    cp::GasColumn gas(gs);
    auto cpl = std::make_unique<cp::CfdDem<E>>(e, gas, drag, opt);
    cpl->init();
    const double t_settle = pos(cfg, "t_settle"), t_fluid = pos(cfg, "t_fluidise");
    ctx.series.columns = {"t", "u_superficial", "segregation_index", "pressure_drop_minus_head_over_weight",
                          "floor_load_over_weight", "mean_height_light", "mean_height_heavy"};
    double u_now = 0;
    const auto every = std::max<std::uint64_t>(1, std::uint64_t(t_fluid / 200 / cpl->dt_gas()));
    auto row = [&] {
      if (cpl->books.gas_steps % every) return;
      double yl = 0, yh = 0, nl2 = 0, nh2 = 0;
      for (std::size_t i = 0; i < e.p.size(); ++i) (e.p.type[i] ? yl : yh) += e.p.x[up][i], (e.p.type[i] ? nl2 : nh2) += 1;
      ctx.series.row({e.time, u_now, segregation<E::dim>(e.p), (gas.pressure_drop() - rho_g * g * height) / weight,
                      -e.wall_load[0][up] / area / weight, yl / nl2, yh / nh2});
    };
    const double tw0 = cpu_seconds();
    if (!run_until(*cpl, e, ctx, t_settle, 0, 0.2, row)) {
      complete = false;
      return;
    }
    const double s0 = segregation<E::dim>(e.p);
    cp::GasColumnSetup s2 = gas.setup();
    s2.u_inlet = U;
    u_now = U;
    gas = cp::GasColumn(s2);
    cpl = std::make_unique<cp::CfdDem<E>>(e, gas, drag, opt);
    cpl->init();
    const double t0 = e.time, t_a = t0 + (1 - pos(cfg, "average_fraction")) * t_fluid;
    MomentumBalance<E> mb;
    mb.area = area;
    mb.head = rho_g * g * height;
    double s_seg = 0;
    std::vector<double> dp_series, floor_series;  // every gas step of the averaging window
    const bool ok = run_until(*cpl, e, ctx, t0 + t_fluid, 0.2, 1.0, [&] {
      row();
      if (e.time < t_a) return;
      s_seg += segregation<E::dim>(e.p);
      mb.sample(e, gas);
      dp_series.push_back(gas.pressure_drop() - mb.head);
      floor_series.push_back(-e.wall_load[0][up] / area);
    });
    if (!ok) {
      complete = false;
      return;
    }
    if (mb.n == 0) throw Error("average_fraction: no gas step in the averaging window");
    const double s_end = s_seg / mb.n, dp = mb.dp();
    results["segregation_index_settled"] = s0;
    results["segregation_index_fluidised_mean"] = s_end;
    results["u_superficial"] = U;
    results["u_mf_heavy_catalogue"] = umf_h;
    results["u_mf_light_catalogue"] = umf_l;
    results["bed_weight_per_area"] = weight;
    results["pressure_drop_minus_head"] = dp;
    results["floor_load_per_area"] = mb.floor();
    results["dp_plus_floor_over_weight"] = (dp + mb.floor()) / weight;
    results["momentum_balance"] = mb.out(weight);
    double dp_std_over_weight = 0;
    {
      // where the weight the gas does not carry goes: the floor's contact load over the window
      // (fraction of gas steps with the bed on the floor, its mean while loaded) and the breathing
      // of the 1D bed (dp fluctuation, dominant frequency, batch-means uncertainty of the mean)
      const SeriesStats sdp = summarize(dp_series, 0);
      dp_std_over_weight = sdp.std_dev / weight;
      std::size_t loaded = 0;
      double on = 0;
      for (double x : floor_series)
        if (x > 0) ++loaded, on += x;
      results["floor_contact"] = {
          {"loaded_fraction_of_gas_steps", double(loaded) / double(std::max<std::size_t>(1, floor_series.size()))},
          {"mean_load_while_loaded_over_weight", loaded ? on / double(loaded) / weight : 0.0},
          {"mean_load_over_weight", mb.floor() / weight}};
      results["pressure_drop_series"] = {{"mean_over_weight", sdp.mean / weight},
                                         {"std_over_weight", sdp.std_dev / weight},
                                         {"uncertainty_of_mean_over_weight", sdp.uncertainty() / weight},
                                         {"dominant_frequency_hz", dominant_frequency(dp_series, cpl->dt_gas())}};
    }
    results["polydisperse_drag"] = drag.polydisperse;
    results["exchange"] = books_out(cpl->books);
    results["kernel"] = opt.kernel.name();
    results["voidage_kernel"] = opt.voidage().name();
    results["cells"] = box.cells;
    results["n_particles"] = e.p.size();
    results["run_cpu_s"] = cpu_seconds() - tw0;
    checks.push_back(check("segregation index at the end (light particles rise) minus the required rise",
                           s_end - s0 - num(cfg, "min_rise"), 0.0, inf, "documentation record; pass flag below"));
    checks.back()["pass"] = s_end - s0 >= num(cfg, "min_rise");
    checks.back()["justification"] =
        fmt::format("the fluidised binary bed segregates by density (seed: the light blue particles move to the "
                    "top): the index must rise by at least {} from the settled mixed state", num(cfg, "min_rise"));
    checks.push_back(check("fluidised: pressure drop vs buoyant bed weight per area", dp, weight, num(cfg, "tol_weight"),
                           "above both species' U_mf the gas carries the whole bed (time average; the floor takes "
                           "the rest, see the momentum balance)"));
    checks.push_back(balance_check("fluidised: ", mb.closure(weight), num(cfg, "tol_balance")));
    checks.push_back(check("fluidised: pressure-drop fluctuation std / bed weight (the 1D bed does not slug)",
                           dp_std_over_weight, 0.0, num(cfg, "max_dp_std_over_weight"),
                           "the 1D column stands for a homogeneous region of a bed; a bed too tall for it slugs (no "
                           "lateral gas bypass: the voidage waves grow into plugs that land on the floor, which then "
                           "takes the weight the gas does not carry). Measured at 2000 particles: 24 d tall (8 d "
                           "column) dp std 0.22 W at 6.4 Hz, floor 5.6 % of W, dp -5.4 % (-6.1 % over 2.4 s); 8 d "
                           "tall (13 d column) dp std 0.015 W, floor 1.1 %, dp -2.3 %; 300 particles 8 d tall in 5 d "
                           "(25 per layer: number noise and light impacts) 0.04-0.11 W. The bound lies between the "
                           "homogeneous and the slugging beds"));
    checks.push_back(exchange_check(cpl->books));
    results["throughput"] = throughput(e, gas, drag, opt, whole(cfg, "throughput_gas_steps", 1), ctx);
  });
  return complete;
}

}  // namespace

SceneKind cfd_dem_packed_bed_scene() {
  json d = bed_defaults();
  d["n_particles"] = 3000;
  d["diameter"] = 1e-3;
  d["density"] = 2500.0;
  d["size_spread"] = 0.0;
  d["packed_bed"] = "packed_bed/ergun";
  // hat over 2 cells of 1.5 d: support +-3 d (std 1.2 d); with hat(1) on cells of 2 d the short
  // bed breathes above U_mf (period ~0.09 s) and lands on the floor
  d["kernel"] = {{"type", "hat"}, {"half_width_cells", 2}};
  d["cell_over_d"] = 1.5;
  d["t_hold"] = 0.3;
  d["average_fraction"] = 0.7;
  d["u_over_umf"] = {0.25, 0.5, 0.75, 1.25, 1.5};
  d["packed_below"] = 0.8;
  d["fluidised_above"] = 1.2;
  d["packed_fit_max"] = 0.9;
  d["tol_ergun"] = 0.05;
  d["tol_umf"] = 0.05;
  return {"cfd_dem_packed_bed",
          "two-way CFD-DEM packed/fluidised bed: dp vs Ergun below U_mf, vs bed weight above; observed vs catalogue U_mf",
          d, run_packed_bed};
}

SceneKind cfd_dem_binary_bed_scene() {
  json d = bed_defaults();
  d["n_particles"] = 2000;
  d["heavy_diameter"] = 1e-3;
  d["heavy_density"] = 2500.0;
  d["light_diameter"] = 0.8e-3;
  d["light_density"] = 1000.0;
  d["light_number_fraction"] = 0.5;
  d["alpha_s_mf"] = 0.62;
  d["seed"] = 2;
  // 13 d x 13 d: 2000 particles stand ~8 d tall, as the validation-quick 300 in 5 d x 5 d (the
  // column width is the 1D model's averaging cross-section: more particles per layer, same bed).
  // In 8 d x 8 d (24 d tall) the 1D bed slugs: dp std 0.22 W at 6.4 Hz, the bed on the floor in 64 %
  // of the gas steps, floor 5.6 % of W, dp -5.4 % (-6.1 % over a 2.4 s hold; batch-means
  // uncertainty 2.3 %): the missing weight is the floor's impact load, not noise or the taps.
  d["width_over_d"] = 13.0;
  d["height_over_bed"] = 4.0;
  d["u_over_umf_heavy"] = 2.0;
  // hat over 3 cells of 1.5 d: support +-4.5 d (std 1.8 d), see the README (1D slugging)
  d["kernel"] = {{"type", "hat"}, {"half_width_cells", 3}};
  d["cell_over_d"] = 1.5;
  d["t_fluidise"] = 1.2;
  d["average_fraction"] = 0.7;
  d["min_rise"] = 0.1;
  d["max_dp_std_over_weight"] = 0.15;
  return {"cfd_dem_binary_bed",
          "two-way CFD-DEM binary-density bed (seed's light blue / heavy red) fluidised: segregation index over time",
          d, run_binary_bed};
}

}  // namespace ktgf::harness::run
