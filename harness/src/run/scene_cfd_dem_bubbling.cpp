// Scene cfd_dem_bubbling_bed (issue 6 scene 3): a pseudo-2D bubbling bed, two-way coupled CFD-DEM
// on the two-fluid solver's 2D MAC grid (solver/coupling/cfd_dem2d.hpp, gas_grid2d.hpp), mirroring
// tfm_bubbling_bed (Gidaspow drag, rho_s = 2500 kg/m^3, air at 300 K, uniform inflow through the
// bottom, outlet at the top) as far as ~1e4 particles allow.
//
// DEVIATION from tfm_bubbling_bed (stated; the TFM run for the same particles and box is
// harness/scenes/tfm_bubbling_bed_dem_match.json): d_p = 1 mm instead of 0.3 mm (U_mf ~ 0.5 m/s
// instead of 0.07 m/s), a box of 0.05 m x 0.2 m instead of 0.15 m x 1 m with a bed of ~0.06 m,
// 3D spheres in a slab of depth 3 d_p (periodic across the slab; the gas is 2D in x, y), the
// particles start from a loose lattice and fall into the fluidised state (the TFM starts from a
// uniform bed at alpha_s = 0.55), frictionless soft spheres (Hooke, e = 0.8) where the TFM has
// Johnson-Jackson friction, the lattice-filled bed starts at U directly (no settling phase).
//
// Reported after t_start_stats (samples every sample_dt), with the definitions shared with
// tfm_bubbling_bed (bubbling_common.hpp: one implementation, so the comparison measures the same
// thing): time-mean solids fraction per cell (deposited with the coupling kernel on the gas grid,
// the same grid as the TFM run), its RMS, vertical and lateral profiles, bed height (width-mean
// alpha_s crossing bed_level_alpha), the particle granular temperature from particle velocities
// binned on the gas cells, split into the within-cell part <|v - u_cell|^2>/3 (solids-weighted over
// the bed) and the streaming part (time variance of the cell-mean velocity, (var u + var v)/3),
// pressure drop between the bottom and top cell rows (mean, std, dominant frequency with its
// resolution, batch-means uncertainty) and its ratio to the weight per area between the taps; the
// exchange books, the gas books, the gas volume balance; particle-steps/s on/off, coupling share.
//
// Expansion check: the regime first (Stewart & Davidson 1967 excess-velocity criterion with
// H_mf > W): in the slugging regime the band is [1, H_max/H_mf] of the slug-flow expansion of
// Matsen, Hovmand & Davidson (1969), otherwise the bubbling band [expansion_min, expansion_max].
// Both beds here slug by that criterion (U - U_mf = 0.57 m/s >> 0.07 sqrt(g W) = 0.031 / 0.049 m/s,
// H_mf / W = 1.13 / 1.20).
//
// Measured (quick version of the validation section: 1500 spheres, 0.02 m x 0.1 m, 8 x 40 cells,
// k_n = 50 N/m, 10 steps per contact, 2 s, statistics after 0.7 s): dp / weight 0.960 (batch-means
// uncertainty 3.4 %), exchange residual 4e-15, gas books 1e-15, volume balance 7e-11, H / H_mf 1.67
// (slug band [1, 4.68]), 18.6 s CPU (25.1 s before the in-place stencils; A/B over 1 s of bed time
// side by side 10.1 -> 8.0 s, series bit-identical). The lattice start throws one large slug (bed top 84 mm at 0.3 s in
// the quick bed, the lid at 0.4 s in the full one) that has decayed by ~0.6 s: statistics start at
// 0.7 s. Full scene (1e4 spheres, 0.05 m x 0.2 m, 20 x 80, 3 s; run with statistics after 0.5 s,
// 32 min wall on a shared core): dp / weight 0.983 (+-1.5 %), H / H_mf 1.55, bed-height std 8 mm,
// dp std 109 Pa at 3.6 Hz, within-cell theta 1.95e-3, streaming 1.37e-2 m^2/s^2, 5.7e6 / 9.0e6
// particle-steps/s CPU on / off, coupling share 39 %; every check passes.
#include <fmt/format.h>

#include <ctime>
#include <memory>
#include <random>

#include "ktgf/harness/stats.hpp"
#include "ktgf/registry/registry.hpp"
#include "ktgf/solver/coupling/cfd_dem2d.hpp"
#include "bubbling_common.hpp"
#include "scene.hpp"

namespace ktgf::harness::run {

namespace {

namespace cp = ktgf::solver::coupling;
using Eng = Engine<3, contact::Hooke>;

double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double number(const json& cfg, const char* key) { return bubbling::number(cfg, key, -1e300, 1e300); }
double positive(const json& cfg, const char* key) { return bubbling::number(cfg, key, 0, 1e300); }
using bubbling::integer;

bool run_bubbling(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  const json& c = cfg.at("contact");
  check_contact(c);
  if (c.at("normal").get<std::string>() != "hooke" || c.at("tangential").get<std::string>() != "none" ||
      c.at("rolling").get<std::string>() != "none")
    throw Error("contact: cfd_dem_bubbling_bed takes normal = hooke, tangential = none, rolling = none");
  const auto n = std::size_t(integer(cfg, "n_particles", 10));
  const double d = positive(cfg, "diameter"), rho_s = positive(cfg, "density"), g = positive(cfg, "g");
  const double width = positive(cfg, "width"), height = positive(cfg, "height");
  const double depth = positive(cfg, "depth_over_d") * d;
  if (depth < 2 * d) throw Error("depth_over_d: the slab must be at least 2 diameters deep (periodic images)");
  const json& gj = cfg.at("gas");
  cp::GasGrid2DSetup gs;
  gs.nx = integer(cfg, "nx", 2);
  gs.ny = integer(cfg, "ny", 2);
  gs.width = width;
  gs.height = height;
  gs.depth = depth;
  gs.rho_g = positive(gj, "rho_g");
  gs.mu_g = positive(gj, "mu_g");
  gs.eps_s_cap = positive(gj, "eps_s_cap");
  gs.convection = gj.at("convection").get<bool>();
  gs.viscous = gj.at("viscous").get<bool>();
  gs.no_slip = gj.at("no_slip").get<bool>();
  gs.g = g;
  gs.u_inlet = positive(cfg, "u_inlet");
  if (!(rho_s > gs.rho_g)) throw Error("density: must exceed gas.rho_g");
  if (gs.eps_s_cap >= 1) throw Error("gas.eps_s_cap: must be < 1");
  const double t_end = positive(cfg, "t_end"), t_stats = number(cfg, "t_start_stats");
  if (!(t_stats >= 0 && t_stats < t_end)) throw Error("t_start_stats: must be in [0, t_end)");
  const double every = positive(cfg, "sample_dt"), level = positive(cfg, "bed_level_alpha");
  std::vector<double> probes;
  for (const auto& p : cfg.at("probe_heights")) {
    const double y = p.get<double>();
    if (!(y > 0 && y < height)) throw Error(fmt::format("probe_heights: {} is outside (0, height)", y));
    probes.push_back(y);
  }
  cp::CouplingOptions opt;
  try {
    opt.kernel = cp::Kernel::parse(cfg.at("kernel").at("type").get<std::string>(),
                                   integer(cfg.at("kernel"), "half_width_cells", 1));
  } catch (const std::invalid_argument& e) {
    throw Error(e.what());
  }
  cp::DragLaw drag;
  try {
    drag = cp::DragLaw::from_id(cfg.at("drag").get<std::string>());
  } catch (const registry::Error& e) {
    throw Error(e.what());
  }

  // ---- the DEM: walls at x = 0, W, floor and lid, periodic slab in z ----
  Eng e;
  set_models(e, c);
  e.dom.lo = {0.0, 0.0, 0.0};
  e.dom.hi = {width, height, depth};
  e.dom.periodic = {false, false, true};
  for (int k = 0; k < 2; ++k)
    for (int side = 0; side < 2; ++side) {
      Wall<3> w;
      w.normal[std::size_t(k)] = side ? -1.0 : 1.0;
      w.point[std::size_t(k)] = side ? (k ? height : width) : 0.0;
      w.e = c.at("e").get<double>();
      w.mu = c.at("mu").get<double>();
      e.dom.walls.push_back(w);
    }
  configure_walls(e, c);
  e.gravity[1] = -g;
  // loose lattice (spacing lattice_over_d x d), small random velocities
  const double a = positive(cfg, "lattice_over_d") * d;
  if (a < d) throw Error("lattice_over_d: must be >= 1 (no initial overlaps)");
  const auto nxl = std::size_t(width / a), nzl = std::max<std::size_t>(1, std::size_t(depth / a));
  const double ax = width / double(nxl), az = depth / double(nzl);
  std::mt19937_64 rng(cfg.at("seed").get<std::uint64_t>());
  std::uniform_real_distribution<double> u01(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t layer = i / (nxl * nzl), in = i % (nxl * nzl);
    Vec<3> x{(double(in % nxl) + 0.5) * ax, 0.6 * d + double(layer) * a, (double(in / nxl) + 0.5) * az};
    if (x[1] + d > height) throw Error("n_particles: the initial lattice does not fit in the box; raise height");
    Vec<3> v{};
    for (int k = 0; k < 3; ++k) v[k] = 0.05 * std::sqrt(g * d) * (2 * u01(rng) - 1);
    e.p.add(x, v, d / 2, rho_s);
  }
  const double mp = Particles<3>::measure(d / 2) * rho_s;
  const double tc = contact_time(c, mp / 2, d / 4, std::sqrt(2 * g * d));
  e.dt = tc / c.at("steps_per_contact").get<double>();
  e.nl.set_skin(c.at("skin").get<double>() * d);
  opt.substeps = std::max(1, int(std::ceil(positive(cfg, "gas_dt") / e.dt)));
  const double vp = Particles<3>::measure(d / 2), vs = double(n) * vp;

  cp::GasGrid2D gas(gs);
  auto cpl = std::make_unique<cp::CfdDem2D<Eng>>(e, gas, drag, opt);
  cpl->init();
  const int nx = gs.nx, ny = gs.ny;
  const auto nc = std::size_t(nx) * std::size_t(ny);
  const double dx = gas.dx(), dy = gas.dy();

  // U_mf of the same drag law at the reference packing (catalogue)
  double u_mf = 0;
  {
    const registry::Entry& ue = registry::get("fluidization/u_mf_force_balance");
    const registry::ResolvedParams up =
        registry::resolve(ue, {{"drag", std::string(drag.id())}, {"alpha_s_mf", number(cfg, "alpha_s_mf")}});
    const registry::NamedPoint pt{{"d_p", d}, {"rho_s", rho_s}, {"rho_g", gs.rho_g}, {"mu_g", gs.mu_g}, {"g", g}};
    u_mf = registry::evaluate(ue, up, std::span<const registry::NamedPoint>(&pt, 1)).values[0];
  }

  std::vector<double> rows(static_cast<std::size_t>(ny));
  // weight per area between the centres of the bottom and top rows (as tfm_bubbling_bed)
  auto weight = [&] {
    for (int j = 0; j < ny; ++j) {
      double a = 0;
      for (int i = 0; i < nx; ++i) a += gas.eps_s[gas.cell(i, j)];
      rows[std::size_t(j)] = a / nx;
    }
    return bubbling::weight_between_taps(rows, dy, rho_s, gs.rho_g, g);
  };
  auto dp = [&] { return gas.row_pressure(0) - gas.row_pressure(ny - 1); };
  // exact buoyant weight of all particles per area, and the inlet-to-outlet drop
  const double w_all = (rho_s - gs.rho_g) * g * vs / (width * depth) + gs.rho_g * g * height;

  // particle velocities binned on the gas cells (each particle in its own cell): cell solids
  // fraction (the weight w), cell-mean velocity, within-cell theta (n >= 2 particles)
  std::vector<double> cm(nc), cu(nc), cv(nc), cw(nc), c2(nc), cn(nc), wk(nc), thk(nc), uk(nc), vk(nc);
  const double cell_volume = dx * dy * depth;
  auto bin = [&] {
    for (auto* x : {&cm, &cu, &cv, &cw, &c2, &cn}) std::fill(x->begin(), x->end(), 0.0);
    for (std::size_t i = 0; i < e.p.size(); ++i) {
      const int ci = std::clamp(int(e.p.x[0][i] / dx), 0, nx - 1), cj = std::clamp(int(e.p.x[1][i] / dy), 0, ny - 1);
      const std::size_t k = gas.cell(ci, cj);
      const double m = e.p.m[i], vx = e.p.v[0][i], vy = e.p.v[1][i], vz = e.p.v[2][i];
      cm[k] += m, cu[k] += m * vx, cv[k] += m * vy, cw[k] += m * vz, c2[k] += m * (vx * vx + vy * vy + vz * vz);
      cn[k] += 1;
    }
    for (std::size_t k = 0; k < nc; ++k) {
      wk[k] = thk[k] = uk[k] = vk[k] = 0;
      if (cn[k] < 2) continue;
      const double U = cu[k] / cm[k], V = cv[k] / cm[k], W = cw[k] / cm[k];
      // mass-weighted variance about the cell mean, with the small-sample correction n / (n - 1)
      const double var = std::max(c2[k] / cm[k] - U * U - V * V - W * W, 0.0) * cn[k] / (cn[k] - 1);
      wk[k] = cm[k] / (rho_s * cell_volume);
      thk[k] = var / 3, uk[k] = U, vk[k] = V;
    }
  };
  bubbling::BedStatistics stats(nx, ny, dx, dy, level, probes);
  auto sample = [&] {
    bubbling::BedSample smp;
    smp.alpha = gas.eps_s;
    smp.w = wk;
    smp.theta = thk;
    smp.u = uk;
    smp.v = vk;
    smp.dp = dp();
    smp.weight = weight();
    return smp;
  };

  ctx.series.columns = {"t", "pressure_drop", "weight_per_area", "bed_height", "theta_particle", "max_residual",
                        "volume_residual", "courant", "clipped_cells"};
  std::size_t nsamp = 0;
  bool complete = true;
  double non_finite_t = -1;  // the time the gas became non-finite (< 0: it did not)
  std::string stop_reason;   // the solver's message, when a step threw
  double max_cfl = 0;
  const double t0 = cpu_s();
  const double c0 = cpl->coupling_seconds;
  double next = every;
  while (e.time < t_end - 0.5 * cpl->dt_gas()) {
    // a gas that becomes non-finite (or whose pressure solve fails on it) stops the run; the series
    // and the statistics taken so far are kept
    try {
      cpl->step();
    } catch (const std::runtime_error& ex) {
      stop_reason = ex.what();
    }
    ctx.particle_steps += std::uint64_t(n) * std::uint64_t(opt.substeps);
    if (!stop_reason.empty() || !std::isfinite(gas.p[0])) {
      non_finite_t = e.time;
      complete = false;
      break;
    }
    max_cfl = std::max(max_cfl, gas.courant());
    if (e.time + 1e-12 < next) continue;
    next += every;
    bin();
    const bubbling::BedSample smp = sample();
    ctx.series.row({e.time, smp.dp, smp.weight, stats.height_of(gas.eps_s), bubbling::BedStatistics::theta_of(smp),
                    cpl->books.last_residual, gas.volume_residual(), gas.courant(), double(gas.clipped())});
    if (e.time >= t_stats - 1e-12) {
      stats.add(e.time, smp);
      ++nsamp;
    }
    ctx.tick(e.time / t_end, ctx.particle_steps);
    if (ctx.stopped()) {
      complete = false;
      break;
    }
  }
  const double cpu = cpu_s() - t0;
  const double share_main = (cpl->coupling_seconds - c0) / cpu;
  results["n_particles"] = n;
  results["diameter"] = d;
  results["slab_depth"] = depth;
  results["slab_depth_over_d"] = depth / d;
  results["cells"] = {{"nx", nx}, {"ny", ny}, {"dx", dx}, {"dy", dy}, {"cell_over_d", dx / d}};
  results["kernel"] = opt.kernel.name();
  results["kernel_support_over_d"] = opt.kernel.support(dx) / d;
  results["dem_dt"] = e.dt;
  results["contact_time"] = tc;
  results["gas_dt"] = cpl->dt_gas();
  results["substeps"] = opt.substeps;
  results["u_inlet"] = gs.u_inlet;
  results["u_mf_force_balance"] = u_mf;
  results["u_over_u_mf"] = gs.u_inlet / u_mf;
  results["max_gas_courant"] = max_cfl;
  results["physical_time_s"] = e.time;
  results["cpu_s_main_run"] = cpu;
  results["coupling_time_share_main_run"] = share_main;
  const double alpha_equiv = vs / (width * depth);  // solids volume per bed area [m]
  results["solids_volume_per_area"] = alpha_equiv;
  if (non_finite_t >= 0) {
    results["non_finite_at_s"] = non_finite_t;
    results["stopped_reason"] = fmt::format("the gas became non-finite at t = {:.4g} s (lower gas_dt){}", non_finite_t,
                                            stop_reason.empty() ? "" : ": " + stop_reason);
  }
  if (nsamp < 8) return false;  // statistics need samples; an interrupted run keeps the ones it took

  // ---- statistics (bubbling_common.hpp: the same definitions as tfm_bubbling_bed) ----
  stats.write(results, every);
  results["t_start_stats_s"] = t_stats;
  const SeriesStats sdp = stats.dp_stats(), sh = stats.height_stats(), sw = stats.weight_stats();
  results["weight_per_area_all_particles"] = w_all;
  results["theta_particle_in_bed"] = results["theta_mean_in_bed"];
  const auto& b = cpl->books;
  results["exchange"] = {
      {"particle_impulse", b.particle_impulse},     {"deposited_impulse", b.deposited_impulse},
      {"gas_received", b.gas_received},             {"wall_impulse", b.wall_impulse},
      {"outstanding_carry", b.carry},               {"lateral_impulse_abs", b.lateral_impulse_abs},
      {"max_step_residual", b.max_residual},        {"max_step_splitting", b.max_splitting},
      {"gas_steps", b.gas_steps},                   {"clipped_cell_steps", b.clipped_cells},
      {"max_gas_volume_residual", b.max_volume_residual}, {"max_pressure_iterations", b.max_pressure_iterations}};
  double gas_book = 0, scale = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    gas_book = std::max(gas_book, std::abs(b.gas_received[k] + b.wall_impulse[k] + b.carry[k] + b.particle_impulse[k]));
    scale = std::max(scale, std::abs(b.particle_impulse[k]));
  }
  results["exchange"]["cumulative_gas_book_residual"] = gas_book / std::max(scale, 1e-300);

  // ---- checks ----
  const double tol_dp = number(cfg, "tol_dp");
  checks.push_back(check("time-mean pressure drop (bottom to top row) vs weight per area of the contents", sdp.mean,
                         sw.mean, tol_dp,
                         fmt::format("mixture momentum balance over a time mean: accelerations average out, the "
                                     "walls are frictionless for the particles (mu = 0), so the gas carries the "
                                     "buoyant weight between the probe rows; left: the particles resting on the "
                                     "floor below the bottom row centre (excluded from the weight, within the "
                                     "deposited rows), the gas wall shear (no-slip), the statistical error of the "
                                     "mean ({:.2g} % of the weight from batch means), and the non-conservative gas "
                                     "momentum form; {:g} % admits these", 100 * sdp.uncertainty() / sw.mean,
                                     100 * tol_dp)));
  checks.push_back(check("momentum exchange: max over gas steps |deposited S_p V dt + particle drag impulse| / sum |J_a|",
                         b.max_residual, 0.0, 1e-12,
                         "the particles' drag impulse with the Verlet kick weights deposited back with stencils "
                         "whose weights sum to 1: round-off only"));
  checks.push_back(check("cumulative gas books: |gas received + walls + outstanding carry + particle impulse| / "
                         "|particle impulse|",
                         gas_book / std::max(scale, 1e-300), 0.0, 1e-10,
                         "the implicit gas drag plus the carried-over difference equals the exchanged impulse "
                         "(round-off of sums over ~1e3 steps)"));
  checks.push_back(check("gas volume balance: max over steps and cells |d eps_g/dt V + net outflow| dt / V",
                         b.max_volume_residual, 0.0, number(cfg, "tol_volume"),
                         "continuity solved by the PCG to a relative 1e-10 of the inlet flux scale"));
  // Bed expansion. Regime first: a bed slugs when the excess gas velocity exceeds Stewart &
  // Davidson's 0.07 sqrt(g D) (Powder Technol. 1, 61, 1967) and the bed is deep enough for a bubble
  // to grow to the column width, H_mf > D (bubbles reach ~D within about one column width; Kunii &
  // Levenspiel 1991, ch. 6, slug flow; here D = the width W). A slugging bed rises to H_max with
  // (H_max - H_mf) / H_mf = (U - U_mf) / (0.35 sqrt(g D)) (Matsen, Hovmand & Davidson 1969, Chem.
  // Eng. Sci. 24, 1743; K&L 1991 ch. 6) and falls back to ~H_mf as each slug erupts: its time-mean
  // height lies in [H_mf, H_max], not in the bubbling band [1, 1.8] (10-60 % expansion at U/U_mf ~ 2,
  // K&L ch. 6), which applies when the criterion says bubbling.
  const double h_packed = alpha_equiv / number(cfg, "alpha_s_mf");
  const double excess = gs.u_inlet - u_mf, sd = 0.07 * std::sqrt(g * width);
  const bool slugging = excess > sd && h_packed > width;
  const double h_max_ratio = 1 + std::max(excess, 0.0) / (0.35 * std::sqrt(g * width));
  results["regime"] = {{"excess_velocity", excess},
                       {"stewart_davidson_0p07_sqrt_gD", sd},
                       {"h_mf_over_width", h_packed / width},
                       {"slugging", slugging},
                       {"slug_bed_h_max_over_h_mf_matsen", h_max_ratio}};
  const double lo = number(cfg, "expansion_min"), hi = slugging ? h_max_ratio : number(cfg, "expansion_max");
  results["bed_height_packed_at_alpha_s_mf"] = h_packed;
  results["bed_expansion_ratio"] = sh.mean / h_packed;
  checks.push_back(check(fmt::format("bed expansion H / H_mf within [{}, {:.3g}] ({} regime)", lo, hi,
                                     slugging ? "slugging" : "bubbling"),
                         sh.mean / h_packed, 0.5 * (lo + hi), 0.5 * (hi - lo) / (0.5 * (lo + hi)),
                         slugging ? fmt::format("U - U_mf = {:.3g} m/s > 0.07 sqrt(g W) = {:.3g} m/s (Stewart & "
                                                "Davidson 1967) and H_mf / W = {:.3g} > 1: a slugging bed; its mean "
                                                "height lies between H_mf and the slug-flow H_max = {:.3g} H_mf of "
                                                "Matsen, Hovmand & Davidson (1969)",
                                                excess, sd, h_packed / width, h_max_ratio)
                                  : std::string("a bubbling bed at U / U_mf ~ 2 expands by 10-60 % over its packed "
                                                "height (Kunii & Levenspiel 1991, ch. 6; the range)")));

  if (non_finite_t >= 0)
    checks.push_back(check("solution finite up to t_end (fraction of t_end reached)", non_finite_t / t_end, 1.0, 1e-12,
                           "a run that becomes non-finite fails; its statistics above cover only the finite part"));
  if (!complete) return false;  // no throughput runs from an unfinished (or non-finite) state
  // ---- throughput: coupling on and off from the final state, same number of steps ----
  {
    const int k = integer(cfg, "throughput_gas_steps", 1);
    Eng a2 = e;
    cp::GasGrid2D g2 = gas;
    cp::CfdDem2D<Eng> c2(a2, g2, drag, opt);
    c2.init();
    const double cc0 = c2.coupling_seconds;
    double t1 = cpu_s();
    for (int s = 0; s < k; ++s) c2.step();
    const double on = cpu_s() - t1;
    const double share = (c2.coupling_seconds - cc0) / on;
    Eng b2 = e;
    b2.body_force = {};
    b2.init();
    t1 = cpu_s();
    for (int s = 0; s < k * opt.substeps; ++s) b2.step();
    const double off = cpu_s() - t1;
    const double ps = double(n) * k * opt.substeps;
    ctx.particle_steps += std::uint64_t(2 * ps);
    results["throughput"] = {{"particle_steps", ps},
                             {"coupling_on_particle_steps_per_s", ps / on},
                             {"coupling_off_particle_steps_per_s", ps / off},
                             {"slowdown_on_over_off", on / off},
                             {"coupling_time_share", share},
                             {"note", "process CPU time; the final state copied twice; off = DEM with gravity and "
                                      "contacts only (the particles fall without the gas)"}};
  }
  return true;
}

}  // namespace

SceneKind cfd_dem_bubbling_bed_scene() {
  json d;
  d["dimension"] = 3;
  json c = contact_defaults();
  c["normal"] = "hooke";
  c["k_n"] = 100.0;
  c["e"] = 0.8;
  c["mu"] = 0.0;
  c["steps_per_contact"] = 15.0;
  c["skin"] = 0.3;
  d["contact"] = c;
  d["n_particles"] = 10000;
  d["diameter"] = 1e-3;
  d["density"] = 2500.0;
  bubbling::add_shared_defaults(d);  // g, bed_level_alpha
  d["seed"] = 1;
  d["width"] = 0.05;
  d["height"] = 0.2;
  d["depth_over_d"] = 3.0;
  d["lattice_over_d"] = 1.1;
  d["nx"] = 20;
  d["ny"] = 80;
  d["gas"] = {{"rho_g", 1.16}, {"mu_g", 1.84e-5}, {"eps_s_cap", 0.9}, {"convection", true}, {"viscous", true},
              {"no_slip", true}};
  d["drag"] = "drag/gidaspow";
  d["kernel"] = {{"type", "hat"}, {"half_width_cells", 1}};
  d["u_inlet"] = 1.2;
  d["alpha_s_mf"] = 0.58;
  d["gas_dt"] = 2e-4;
  d["t_end"] = 3.0;
  d["t_start_stats"] = 0.5;
  d["sample_dt"] = 2e-3;
  d["probe_heights"] = {0.01, 0.02, 0.03, 0.04};
  d["tol_dp"] = 0.05;
  d["tol_volume"] = 1e-8;
  d["expansion_min"] = 1.0;
  d["expansion_max"] = 1.8;
  d["throughput_gas_steps"] = 20;
  return {"cfd_dem_bubbling_bed",
          "pseudo-2D bubbling bed, two-way coupled CFD-DEM on the 2D two-fluid grid (3D spheres in a periodic slab): "
          "alpha_s profiles and RMS, bed height, particle theta (within-cell and streaming), dp statistics vs the bed "
          "weight, exchange books, particle-steps/s on/off",
          d, run_bubbling};
}

}  // namespace ktgf::harness::run
