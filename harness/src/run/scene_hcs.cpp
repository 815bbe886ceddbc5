// Scene dem_hcs: homogeneous cooling of a granular gas in a periodic box (3D).
// Reference: Haff's law theta(t) = theta_0 / (1 + t/tau)^2 with the cooling rate of the
// catalogue's dissipation/lun (Jenkins-Savage) at the catalogue's radial_distribution g0
// (Carnahan-Starling by default): d theta/dt = -gamma_s / (3/2 rho_s alpha_s), so
// 1/tau = gamma_s(theta_0) / (3 rho_s alpha_s theta_0). Collision frequency against Enskog,
// omega = 24 alpha_s g0 sqrt(theta/pi) / d per particle.
#include <fmt/format.h>

#include <random>

#include "ktgf/harness/velocity_distribution.hpp"
#include "ktgf/registry/registry.hpp"
#include "hcs_common.hpp"
#include "scene.hpp"

namespace ktgf::harness::run {

namespace {

double g0_of(const std::string& id, double alpha) {
  return registry::evaluate_one(id, {{"alpha_s", alpha}, {"alpha_max", 0.64}});
}

}  // namespace

void sonine_checks(const json& vdf, double e, double k_sigma, json& checks) {
  // at least 10 pooled snapshots for a batch-means uncertainty (else the statistic is reported only)
  if (!vdf["a2"]["mean"].is_number() || vdf["a2"]["samples"].get<std::size_t>() < 10) return;
  const double a2 = vdf["a2"]["mean"], u = vdf["a2"]["uncertainty"];
  const double f = vdf["flatness"]["pooled"]["mean"], uf = vdf["flatness"]["pooled"]["uncertainty"];
  const double th = sonine_a2_hcs_van_noije_ernst(e), gs = sonine_a2_hcs_goldshtein_shapiro(e);
  const double bias = vdf["finite_n_bias"];
  const std::string why = fmt::format(
      "first-Sonine theory of the HCS (van Noije & Ernst 1998 eq. 26; Brilliantov & Poeschel 2004 eq. 7.21): a2({:g}) "
      "= {:.4f} (Maxwellian 0 in the elastic limit); the reference is shifted by the estimator's finite-N bias "
      "{:.2e} (-2/(3N), delta method, tested); tolerance = {:g} x the batch-means uncertainty {:.2e} of the measured "
      "a2 ({} snapshots after the relaxation to the scaling state) + the truncation ambiguity of the first-Sonine "
      "theory |a2_vNE - a2_Goldshtein-Shapiro| = {:.2e}",
      e, th, bias, k_sigma, u, vdf["a2"]["samples"].get<std::size_t>(), std::abs(th - gs));
  json c = check(fmt::format("Sonine a2 - a2_vanNoijeErnst(e = {:g}) (HCS scaling state)", e), a2 - (th + bias), 0.0,
                 k_sigma * u + std::abs(th - gs), why);
  c["a2_measured"] = a2;
  c["a2_uncertainty"] = u;
  c["a2_van_noije_ernst"] = th;
  c["a2_goldshtein_shapiro"] = gs;
  checks.push_back(c);
  json cf = check(fmt::format("flatness <c_k^4>/<c_k^2>^2 - 3 (1 + a2_vanNoijeErnst(e = {:g}))", e),
                  f - 3 * (1 + th + bias), 0.0, k_sigma * uf + 3 * std::abs(th - gs),
                  "isotropic first-Sonine state: flatness = 3 (1 + a2) (Gaussian: 3); bias -2/N; same tolerance "
                  "rule as a2 (3 x its truncation ambiguity)");
  cf["flatness_measured"] = f;
  cf["flatness_uncertainty"] = uf;
  checks.push_back(cf);
}

namespace {

bool run_hcs(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  const json& c = cfg.at("contact");
  if (cfg.at("dimension").get<int>() != 3) throw Error("dimension: dem_hcs is 3D (Haff's law with a 3D g0)");
  const auto n = cfg.at("n_particles").get<std::size_t>();
  const double alpha = cfg.at("alpha_s").get<double>(), d = cfg.at("diameter").get<double>();
  const double rho = cfg.at("density").get<double>(), theta0 = cfg.at("theta0").get<double>();
  const double e_in = c.at("e").get<double>();
  const std::string g0_id = cfg.at("radial_distribution").get<std::string>();
  const double g0 = g0_of(g0_id, alpha);
  const double gamma0 = registry::evaluate_one(
      cfg.at("dissipation").get<std::string>(),
      {{"alpha_s", alpha}, {"rho_s", rho}, {"d_p", d}, {"theta", theta0}, {"e", e_in}, {"g0", g0}});
  const double tau = 3 * rho * alpha * theta0 / gamma0;
  const double omega0 = 24 * alpha * g0 * std::sqrt(theta0 / ktgf::pi) / d;
  bool complete = true;
  json cfg_el = c;
  cfg_el["e"] = 1.0;
  with_engine_d<3>(c, [&](auto& e) {
    const double r = d / 2;
    // Simple cubic lattice (enough sites), random velocities; then an elastic equilibration.
    std::mt19937_64 rng(cfg.at("seed").get<std::uint64_t>());
    std::normal_distribution<double> gauss(0.0, std::sqrt(theta0));
    const double l = hcs_lattice_start<3>(n, alpha, d, e.dom, [&](const Vec<3>& x) {
      Vec<3> v{gauss(rng), gauss(rng), gauss(rng)};
      e.p.add(x, v, r, rho);
    });
    auto reset_velocities = [&] {
      const Vec<3> mom = e.momentum();
      double mt = 0;
      for (double m : e.p.m) mt += m;
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) e.p.v[k][i] -= mom[k] / mt;
      const double s = std::sqrt(theta0 / e.granular_temperature());
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) e.p.v[k][i] *= s;
    };
    reset_velocities();
    const double m_eff = e.p.m[0] / 2;
    const double v_char = std::sqrt(16 * theta0 / ktgf::pi);  // mean relative speed at contact
    const double tc = contact_time(c, m_eff, r / 2, v_char);
    const double nst = c.at("steps_per_contact").get<double>();
    if (nst < 10) ctx.warn(fmt::format("steps_per_contact = {} < 10 does not resolve the contact", nst));
    e.dt = tc / nst;
    e.nl.set_skin(c.at("skin").get<double>() * d);
    auto damp_cool = e.dashpot;
    set_models(e, cfg_el);  // elastic while equilibrating
    e.init();
    const double t_eq = cfg.at("equilibration_collisions").get<double>() / omega0;
    const auto max_steps = cfg.at("max_steps").get<std::uint64_t>();
    const double t_run = max_steps > 0 ? double(max_steps) * e.dt : cfg.at("t_end_over_tau").get<double>() * tau;
    complete = advance(e, ctx, t_eq, 0.0, t_eq / (t_eq + t_run), [] {});
    if (!complete) return;
    reset_velocities();
    for (auto& wk : e.p.w) std::fill(wk.begin(), wk.end(), 0.0);  // rotation starts from rest (frictional runs)
    e.dashpot = damp_cool;
    e.time = 0;
    // The stored forces (elastic equilibration: no dashpot) stay valid after the velocity rescale;
    // books.elastic is that of the current positions and stays in E_0 (it used to be reset with the
    // books: E_0 then lacked the springs of the contacts in progress, +0.46 % of E_0 at alpha_s = 0.1).
    const double elastic0 = e.books.elastic;
    e.books = Books{};
    e.books.elastic = elastic0;
    e.update_kinetic();
    const double tot0 = e.books.total();
    const double t0 = e.time;
    ctx.series.columns = {"t", "t_over_tau", "theta", "theta_haff", "collisions", "collisions_enskog", "books_total",
                          "theta_rot_over_theta", "a2"};
    // velocity distribution: one snapshot per sample; pooled once every particle has had
    // vdf_skip_collisions collisions on average (the relaxation to the scaling state of the HCS)
    VelocityDistribution vdf(3);
    const double vdf_skip = cfg.at("vdf_skip_collisions").get<double>();
    double expected = 0;
    // Dissipation per collision against molecular chaos: a binary spring-dashpot collision loses
    // (1 - e^2) m_eff v_n^2 / 2 exactly, and uncorrelated Maxwellian pairs meet with a
    // collision-weighted <v_n^2> = 4 theta, i.e. (1 - e^2) m theta per collision (equal masses).
    double diss_chaos = 0;
    std::uint64_t last_coll = e.pair_collisions;
    const std::uint64_t c_start = e.pair_collisions;
    const std::uint64_t every = std::max<std::uint64_t>(1, std::uint64_t(tau / 200 / e.dt));
    double last_t = t0, last_theta = e.granular_temperature();
    auto haff = [&](double t) { return theta0 / ((1 + t / tau) * (1 + t / tau)); };
    complete = advance(e, ctx, t0 + t_run, t_eq / (t_eq + t_run), 1.0, [&] {
      if (e.steps % every) return;
      const double th = e.granular_temperature();
      // Enskog collisions over the interval at the measured temperature (trapezoid on sqrt(theta)).
      expected += 0.5 * double(n) * 24 * alpha * g0 / (d * std::sqrt(ktgf::pi)) * 0.5 *
                  (std::sqrt(th) + std::sqrt(last_theta)) * (e.time - last_t);
      diss_chaos += (1 - e_in * e_in) * e.p.m[0] * 0.5 * (th + last_theta) * double(e.pair_collisions - last_coll);
      last_coll = e.pair_collisions;
      last_t = e.time;
      last_theta = th;
      e.update_kinetic();
      vdf.add({std::span<const double>(e.p.v[0]), std::span<const double>(e.p.v[1]), std::span<const double>(e.p.v[2])},
              2.0 * double(e.pair_collisions - c_start) / double(n) >= vdf_skip);
      ctx.series.row({e.time, e.time / tau, th, haff(e.time), double(e.pair_collisions - c_start), expected,
                      e.books.total(), e.books.ke_rot / std::max(e.books.ke_trans, 1e-300), vdf.a2_series().back()});
    });
    if (!complete) return;
    e.update_kinetic();
    const double th_end = e.granular_temperature(), t_end = e.time;
    const double tau_meas = t_end / (std::sqrt(theta0 / th_end) - 1);
    const Vec<3> mom = e.momentum();
    const double pscale = double(n) * e.p.m[0] * std::sqrt(theta0);
    const double pmax = std::max({std::abs(mom[0]), std::abs(mom[1]), std::abs(mom[2])}) / pscale;
    results["tau_haff"] = tau;
    results["tau_measured"] = tau_meas;
    results["g0"] = g0;
    results["t_c"] = tc;
    results["dt"] = e.dt;
    results["books_end"] = books_json(e.books);
    results["box_length"] = l;
    results["theta_end"] = th_end;
    results["theta_haff_end"] = haff(t_end);
    results["collisions"] = e.pair_collisions - c_start;
    results["collisions_enskog"] = expected;
    results["neighbour_builds"] = e.nl.builds;
    const double coll_ratio = double(e.pair_collisions - c_start) / expected;
    const double diss_ratio = e.books.diss_normal / diss_chaos;
    results["collisions_over_enskog"] = coll_ratio;
    results["dissipation_per_collision_over_molecular_chaos"] = diss_ratio;
    results["omega_t_c"] = omega0 * tc;
    results["theta_rot_over_theta_end"] = e.books.ke_rot / e.books.ke_trans;
    const bool frictional = c.at("tangential").get<std::string>() != "none";
    results["velocity_distribution"] = vdf.to_json();
    if (!frictional) sonine_checks(results["velocity_distribution"], e_in, cfg.at("tol_a2_sigma").get<double>(), checks);
    if (!frictional) {
      const std::string why = fmt::format(
          "Haff/Enskog (CS g0, molecular chaos): measured here, the collision rate is {:.3f} x Enskog and the "
          "dissipation per collision {:.3f} x its molecular-chaos value (1 - e^2) m theta (precollisional "
          "velocity correlations, Soto & Mareschal 2001). Soft contacts: the fraction of time a particle spends "
          "in contact is omega t_c = {:.3f}; at alpha_s = 0.3 with k_n = 1e5 N/m (omega t_c = 0.08) the cooling "
          "is 5.9 % slower than Haff and the books drift 1.3 % (multi-particle contacts), t_c/200 instead of "
          "t_c/50 does not change it (+8.9 %), k_n = 1e7 N/m brings it to +1.5 % (books 0.3 %): use a "
          "stiffness with omega t_c < 0.01 for dense HCS",
          coll_ratio, diss_ratio, omega0 * tc);
      checks.push_back(check(fmt::format("theta(t = {:g} tau) vs Haff", t_end / tau), th_end, haff(t_end),
                             cfg.at("tol_theta").get<double>(), why));
      checks.push_back(check("cooling time tau (fit of theta_0/theta = (1+t/tau)^2)", tau_meas, tau,
                             cfg.at("tol_theta").get<double>(), "same as theta"));
      // The decomposition closes: cooling = (collision rate) x (loss per collision), so the fitted tau
      // times both measured ratios is the Haff tau up to the theta weighting of the two averages.
      checks.push_back(check("tau x (collisions/Enskog) x (loss per collision/molecular chaos) vs Haff tau",
                             tau_meas * coll_ratio * diss_ratio, tau, cfg.at("tol_decomposition").get<double>(),
                             "the energy loss is counted collision by collision: the product of the two measured "
                             "ratios accounts for the whole deviation from Haff (time weighting, soft contacts "
                             "in progress at the ends: < 1 %)"));
    } else {
      // Rough (frictional) spheres: tangential dissipation and the exchange with rotation make the
      // translational temperature fall faster than the frictionless Haff law, towards a constant
      // theta_rot / theta ratio (Huthmann & Zippelius 1997; Luding et al. 1998).
      results["tau_frictionless_haff"] = tau;
      results["tau_measured_over_frictionless"] = tau_meas / tau;
      checks.push_back(check("frictional: excess of tau_measured / tau_frictionless over 1 (faster cooling)",
                             std::max(0.0, tau_meas / tau - 1.0), 0.0, 0.0,
                             "friction adds tangential and sliding dissipation: the fitted tau must be shorter "
                             "than the frictionless Haff tau (0 when it is)"));
      const double rot = e.books.ke_rot / e.books.ke_trans;
      checks.push_back(check("frictional: rotational / translational energy at the end within the "
                             "Huthmann-Zippelius bounds (0, 1)",
                             rot > 0 && rot < 1 ? 0.0 : 1.0, 0.0, 0.0,
                             "rotation is fed only by collisions from zero; for any tangential restitution "
                             "the HCS ratio T_rot/T_tr stays below 1 (equipartition is its rough, elastic limit)"));
      checks.push_back(check("frictional: sliding + tangential damping share of the dissipation",
                             (e.books.diss_sliding + e.books.diss_tangential) / e.books.dissipated() > 0.01 ? 0.0 : 1.0,
                             0.0, 0.0, "friction is active: more than 1 % of the loss is tangential"));
    }
    checks.push_back(check("collisions vs Enskog frequency at the measured theta", double(e.pair_collisions - c_start),
                           expected, cfg.at("tol_collisions").get<double>(),
                           "Enskog omega = 24 alpha g0 sqrt(theta/pi)/d; soft contacts of finite duration and "
                           "the CS g0 accuracy give a few %"));
    checks.push_back(check("momentum / (N m sqrt(theta_0))", pmax, 0.0, 1e-10,
                           "equal and opposite pair forces in a periodic box: round-off"));
    checks.push_back(check("energy books: drift / E_0", (e.books.total() - tot0) / tot0, 0.0,
                           cfg.at("tol_books").get<double>(),
                           "KE (translation + rotation) + elastic + dissipated (normal, tangential, sliding, rolling) "
                           "- stiffness work, each booked as the trapezoidal work of its force over its two half "
                           "kicks: what remains is velocity Verlet's O(dt^2) error (measured 5e-4 of E_0 at "
                           "t_c/50, alpha_s = 0.1, N = 512)"));
  });
  return complete;
}

}  // namespace

SceneKind hcs_scene() {
  json c = contact_defaults();
  c["k_n"] = 1.0e5;
  // spatial sort every 10th neighbour rebuild (every ~2000 steps at alpha_s = 0.3): the lattice
  // start is in cell order, the sort keeps it so as the gas mixes (README "Performance"). Safe
  // here: the scene reads the particles only as whole sets (velocities, the common mass); the
  // key exists only in the scenes that do so (others reject it as unknown)
  c["sort_every"] = 10;
  json d = {{"dimension", 3},
            {"contact", c},
            {"n_particles", 1000},
            {"alpha_s", 0.1},
            {"diameter", 1e-3},
            {"density", 2500.0},
            {"theta0", 1.0},
            {"seed", 1},
            {"equilibration_collisions", 5.0},
            {"t_end_over_tau", 2.0},
            {"max_steps", 0},
            {"radial_distribution", "radial_distribution/carnahan_starling"},
            {"dissipation", "dissipation/lun"},
            {"tol_theta", 0.05},
            {"tol_collisions", 0.05},
            {"tol_decomposition", 0.02},
            {"tol_books", 0.01},
            {"vdf_skip_collisions", 4.0},
            // 4 sigma: at N = 512 the a2 of single seeds scatters by 0.018 (seeds 1-3: -0.036, -0.001,
            // -0.015; N = 2000: -0.011; their mean -0.016 vs van Noije-Ernst -0.0146), up to 2x the
            // single-run batch-means estimate (slow collective modes of the soft gas)
            {"tol_a2_sigma", 4.0}};
  return {"dem_hcs", "homogeneous cooling: theta(t) vs Haff (catalogue g0 and dissipation), collisions vs Enskog",
          d, run_hcs};
}

}  // namespace ktgf::harness::run
