// Scene dem_hcs_hard: homogeneous cooling of hard spheres by event-driven dynamics
// (solver/dem/hard_sphere.hpp, Walton operator of the catalogue), 3D periodic box, or hard discs
// in a 2D periodic box (dimension = 2, smooth only).
//
// References:
//  - smooth (mu = 0 or beta_0 = -1): Haff's law theta(t) = theta_0 / (1 + t/tau)^2 with the
//    catalogue's dissipation (dissipation/lun, Jenkins-Savage) at the catalogue's g0
//    (Carnahan-Starling by default): 1/tau = gamma_s(theta_0) / (3 rho_s alpha_s theta_0), as in
//    scene dem_hcs;
//  - rough with constant tangential restitution (mu so large that every contact sticks, so
//    beta = beta_0): the two-temperature theory of Huthmann & Zippelius (1997, Phys. Rev. E 56,
//    R6275) and Luding, Huthmann, McNamara & Zippelius (1998, Phys. Rev. E 58, 3416), Maxwellian
//    approximation with the Enskog frequency (no catalogue closure exists for it):
//       d theta_t/dt = -(4 omega/3) [A theta_t - B theta_r],  d theta_r/dt = (4 omega/3) [B theta_t - C theta_r],
//       A = (1 - e^2)/4 + eta (1 - eta),  B = eta^2 / kappa,  C = (eta/kappa)(1 - eta/kappa),
//       eta = kappa (1 + beta_0) / (2 (1 + kappa)),  kappa = 2/5,
//    theta_t = <m c^2>/(3m), theta_r = <I w^2>/(3m). (Derived for this code from the Walton impulse
//    J_t = -eta m g_t of equal spheres and Gaussian v, w: <dE_tr> per collision =
//    -(1 - e^2) m theta_t - 4 eta (1 - eta) m theta_t + 4 eta^2 m theta_r / kappa; it is the 3D form
//    of Luding et al. eq. (8) and reduces to Haff for beta_0 = -1.)
//  - collision frequency: Enskog, omega = 4 sqrt(pi) n sigma^2 g0 sqrt(theta) = 24 alpha_s g0
//    sqrt(theta/pi) / d per particle (Chapman & Cowling 1970, The Mathematical Theory of Non-uniform
//    Gases, 3rd ed., sec. 16.3 and 16.5 with Enskog's factor chi = g0), integrated over the run at
//    the measured theta_t.
//  - discs (2D): omega = n sigma g0 <|g|> int cos(phi) dphi = 2 n sigma g0 sqrt(pi theta)
//    = 8 alpha_s g0 sqrt(theta/pi) / d (alpha_s the area fraction, n = 4 alpha_s/(pi d^2), <|g|> =
//    sqrt(pi theta) for the 2D Maxwellian relative velocity), with the catalogue's disc g0
//    (radial_distribution/henderson_2d); Haff for discs from the same molecular-chaos loss per
//    collision, (1 - e^2) m theta (collision-weighted <g_n^2> = 4 theta in any dimension):
//    d theta/dt = -(1 - e^2) omega theta / D, so tau = 2 D / ((1 - e^2) omega_0) (D = 3: the same
//    tau as the catalogue's dissipation/lun; D = 2: tau = d sqrt(pi) / (2 (1 - e^2) alpha_s g0 sqrt(theta_0)),
//    the law of Haff 1983 for discs as in Luding, Huthmann, McNamara & Zippelius 1998, eq. 12 with beta = -1).
//    No catalogue dissipation closure exists for discs, so the scene derives it here.
//  - soft -> hard: the soft-sphere engine (hooke, same e, no friction) restarted from the same
//    equilibrated state for each stiffness in `soft_k_n`; its cooling time must approach the
//    hard-sphere one as the contact time t_c -> 0 (contact duration per free time omega t_c).
#include <fmt/format.h>

#include <chrono>
#include <random>

#include "ktgf/collision/collision.hpp"
#include "ktgf/registry/registry.hpp"
#include "ktgf/solver/dem/hard_sphere.hpp"
#include "ktgf/harness/velocity_distribution.hpp"
#include "hcs_common.hpp"
#include "scene.hpp"

namespace ktgf::harness::run {

namespace {

/// Enskog collision frequency per particle [s^-1] (see the header comment): spheres or discs.
template <int D>
double enskog_frequency(double alpha, double g0, double theta, double d) {
  return (D == 3 ? 24 : 8) * alpha * g0 * std::sqrt(theta / ktgf::pi) / d;
}

/// Cooling time from theta_0 / theta = (1 + t/tau)^2 at the end of the run.
double fit_tau(double theta0, double theta, double t) { return t / (std::sqrt(theta0 / theta) - 1); }

/// Soft-sphere cooling from the given state: tau measured and the omega t_c it ran at.
struct SoftResult {
  double k_n, t_c, omega_tc, tau, theta_end;
  std::uint64_t collisions;
  double seconds;
};

template <int D>
SoftResult soft_run(Context& ctx, const solver::dem::HardSphere<D>& hs, double k_n, double e_n, double nst,
                    double t_run, double theta0, double omega0, double frac0, double frac1, bool& complete) {
  json c = contact_defaults();
  c["k_n"] = k_n;
  c["e"] = e_n;
  c["steps_per_contact"] = nst;
  SoftResult out{k_n, 0, 0, 0, 0, 0, 0};
  const auto t0 = std::chrono::steady_clock::now();
  with_engine_d<D>(c, [&](auto& e) {
    e.dom.lo = hs.dom.lo;
    e.dom.hi = hs.dom.hi;
    e.dom.periodic = hs.dom.periodic;
    for (std::size_t i = 0; i < hs.p.size(); ++i) e.p.add(hs.p.pos(i), hs.p.vel(i), hs.p.r[i], 1.0);
    for (std::size_t i = 0; i < hs.p.size(); ++i) {  // same masses as the hard spheres
      e.p.m[i] = hs.p.m[i];
      e.p.inv_m[i] = hs.p.inv_m[i];
      e.p.inv_i[i] = hs.p.inv_i[i];
    }
    const double m_eff = hs.p.m[0] / 2;
    out.t_c = contact_time(c, m_eff, hs.p.r[0] / 2, std::sqrt(16 * theta0 / ktgf::pi));
    out.omega_tc = omega0 * out.t_c;
    e.dt = out.t_c / nst;
    e.nl.set_skin(0.2 * 2 * hs.p.r[0]);
    e.init();
    complete = advance(e, ctx, t_run, frac0, frac1, [] {});
    out.theta_end = e.granular_temperature();
    out.tau = fit_tau(theta0, out.theta_end, e.time);
    out.collisions = e.pair_collisions;
  });
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

template <int D>
bool run_hcs_hard_d(Context& ctx, json& results, json& checks) {
  using solver::dem::HardSphere;
  constexpr int S = solver::spin_dim<D>;
  const json& cfg = ctx.cfg;
  const auto n = cfg.at("n_particles").get<std::size_t>();
  const double alpha = cfg.at("alpha_s").get<double>(), d = cfg.at("diameter").get<double>();
  const double rho = cfg.at("density").get<double>(), theta0 = cfg.at("theta0").get<double>();
  const double e_n = cfg.at("e").get<double>(), mu = cfg.at("mu").get<double>(), beta0 = cfg.at("beta_0").get<double>();
  if (!(e_n > 0 && e_n <= 1)) throw Error(fmt::format("e = {}: restitution must be in (0, 1]", e_n));
  if (!(mu >= 0)) throw Error(fmt::format("mu = {}: friction must be >= 0", mu));
  if (!(beta0 >= -1 && beta0 <= 1)) throw Error(fmt::format("beta_0 = {}: must be in [-1, 1]", beta0));
  if (!(alpha > 0 && alpha < 0.5)) throw Error(fmt::format("alpha_s = {}: must be in (0, 0.5) (a fluid)", alpha));
  if (n < 27) throw Error("n_particles: at least 27");
  if (D == 2 && !(mu == 0.0 || beta0 == -1.0))
    throw Error(fmt::format("mu = {}, beta_0 = {}: the 2D (disc) scene is smooth only (mu = 0 or beta_0 = -1); the "
                            "two-temperature theory here is the 3D sphere one", mu, beta0));
  for (const char* key : {"diameter", "density", "theta0", "t_end_over_tau", "equilibration_collisions"})
    if (!(cfg.at(key).get<double>() > 0)) throw Error(fmt::format("{}: must be positive", key));
  const double tc_frac = cfg.at("tc_fraction_of_free_time").get<double>();
  if (!(tc_frac >= 0 && tc_frac < 0.1)) throw Error(fmt::format("tc_fraction_of_free_time = {}: must be in [0, 0.1)", tc_frac));
  const std::string g0_id = cfg.at("radial_distribution").get<std::string>();
  if (D == 2 && g0_id.find("_2d") == std::string::npos)
    throw Error(fmt::format("radial_distribution = {}: discs need a 2D g0 (e.g. radial_distribution/henderson_2d)", g0_id));
  if (D == 3 && g0_id.find("_2d") != std::string::npos)
    throw Error(fmt::format("radial_distribution = {}: a disc g0 in a 3D scene", g0_id));
  const double g0 = registry::evaluate_one(g0_id, {{"alpha_s", alpha}, {"alpha_max", D == 3 ? 0.64 : 0.82}});
  const bool smooth = mu == 0.0 || beta0 == -1.0;
  const bool sticking = !smooth && mu >= cfg.at("mu_sticking").get<double>();
  const double omega0 = enskog_frequency<D>(alpha, g0, theta0, d);
  // Haff: 3D from the catalogue's dissipation; discs from the Enskog loss rate (header comment)
  const double tau_haff = D == 3 ? 3 * rho * alpha * theta0 /
                                       registry::evaluate_one(cfg.at("dissipation").get<std::string>(),
                                                              {{"alpha_s", alpha}, {"rho_s", rho}, {"d_p", d},
                                                               {"theta", theta0}, {"e", e_n}, {"g0", g0}})
                                 : 2.0 * D / ((1 - e_n * e_n) * omega0);

  // Two-temperature theory (constant beta = beta_0), RK4 on a fine grid; smooth: B = C = 0, A = (1-e^2)/4.
  const double kappa = collision::inertia_factor<3>();
  const double eta = sticking ? kappa * (1 + beta0) / (2 * (1 + kappa)) : 0.0;
  const double A = (1 - e_n * e_n) / 4 + eta * (1 - eta), B = eta * eta / kappa, C = eta / kappa * (1 - eta / kappa);
  auto rhs = [&](const std::array<double, 2>& y) {
    const double w = 4.0 / 3.0 * enskog_frequency<D>(alpha, g0, std::max(y[0], 0.0), d);
    return std::array<double, 2>{-w * (A * y[0] - B * y[1]), w * (B * y[0] - C * y[1])};
  };
  // tau of the reference for the run length: Haff's (smooth) or the initial translational rate (rough)
  const double tau = smooth ? tau_haff : 2.0 / ((4.0 / 3.0) * omega0 * A);
  const double t_run = cfg.at("t_end_over_tau").get<double>() * tau;

  HardSphere<D> hs;
  const double r = d / 2;
  std::mt19937_64 rng(cfg.at("seed").get<std::uint64_t>());
  std::normal_distribution<double> gauss(0.0, std::sqrt(theta0));
  const double l = hcs_lattice_start<D>(n, alpha, d, hs.dom, [&](const Vec<D>& x) {
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = gauss(rng);
    hs.p.add(x, v, r, rho);
  });
  auto reset_velocities = [&] {
    hs.synchronize();
    const Vec<D> mom = hs.momentum();
    const double mt = double(n) * hs.p.m[0];
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < D; ++k) hs.p.v[k][i] -= mom[k] / mt;
    const double s = std::sqrt(theta0 / hs.granular_temperature());
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < D; ++k) hs.p.v[k][i] *= s;
      for (int k = 0; k < S; ++k) hs.p.w[k][i] = 0;
    }
  };
  reset_velocities();
  hs.walton = {1.0, 0.0, -1.0};  // elastic, smooth equilibration from the lattice
  hs.init();
  const double t_eq = cfg.at("equilibration_collisions").get<double>() / omega0;
  const auto max_events = cfg.at("max_events").get<std::uint64_t>();
  if (!hs.advance_to(t_eq, max_events)) throw Error("max_events: reached during the equilibration");
  if (ctx.stopped()) return false;
  reset_velocities();
  hs.time = 0;
  hs.stats = {};
  hs.walton = {e_n, mu, beta0};
  hs.tc_duration = tc_frac / omega0;
  hs.init();
  const HardSphere<D> start = hs;  // the state the soft runs restart from
  const double e0 = hs.ke_trans() + hs.ke_rot();

  ctx.series.columns = {"t", "t_over_tau", "theta", "theta_reference", "theta_rot", "theta_rot_reference",
                        "collisions", "collisions_enskog", "books_drift", "a2"};
  VelocityDistribution vdf(D);  // pooled after vdf_skip_collisions per particle (scaling state)
  const double vdf_skip = cfg.at("vdf_skip_collisions").get<double>();
  const int samples = 200;
  double expected = 0, last_t = 0, last_theta = theta0;
  std::array<double, 2> y{theta0, 0.0};
  double ty = 0;
  auto theory_to = [&](double t) {  // RK4 with >= 200 steps per sample
    const int m = 200;
    const double h = (t - ty) / m;
    for (int s = 0; s < m; ++s) {
      const auto k1 = rhs(y);
      const auto k2 = rhs({y[0] + 0.5 * h * k1[0], y[1] + 0.5 * h * k1[1]});
      const auto k3 = rhs({y[0] + 0.5 * h * k2[0], y[1] + 0.5 * h * k2[1]});
      const auto k4 = rhs({y[0] + h * k3[0], y[1] + h * k3[1]});
      for (int q = 0; q < 2; ++q) y[q] += h / 6 * (k1[q] + 2 * k2[q] + 2 * k3[q] + k4[q]);
    }
    ty = t;
  };
  auto haff = [&](double t) { return theta0 / ((1 + t / tau_haff) * (1 + t / tau_haff)); };
  const auto wall0 = std::chrono::steady_clock::now();
  std::uint64_t events0 = 0;
  bool complete = true;
  const bool soft_wanted = !cfg.at("soft_k_n").empty();
  const double hard_frac = soft_wanted ? 0.3 : 1.0;
  double max_drift = 0;
  for (int s = 1; s <= samples; ++s) {
    const double t = t_run * s / samples;
    if (!hs.advance_to(t, max_events)) throw Error("max_events: reached (inelastic collapse? raise tc_fraction_of_free_time)");
    const double th = hs.granular_temperature();
    expected += 0.5 * double(n) * 0.5 *
                (enskog_frequency<D>(alpha, g0, th, d) + enskog_frequency<D>(alpha, g0, last_theta, d)) * (t - last_t);
    last_t = t;
    last_theta = th;
    theory_to(t);
    const double drift = (hs.ke_trans() + hs.ke_rot() + hs.stats.dissipated - e0) / e0;
    max_drift = std::max(max_drift, std::abs(drift));
    vdf.add({std::span<const double>(hs.p.v[0]), std::span<const double>(hs.p.v[1]),
             D == 3 ? std::span<const double>(hs.p.v[D - 1]) : std::span<const double>()},
            2.0 * double(hs.stats.collisions) / double(n) >= vdf_skip);
    ctx.series.row({t, t / tau, th, smooth ? haff(t) : y[0], hs.rotational_temperature(), y[1],
                    double(hs.stats.collisions), expected, drift, vdf.a2_series().back()});
    if (ctx.stopped()) return false;
    ctx.tick(hard_frac * s / samples, ctx.particle_steps);
  }
  (void)events0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double th_end = hs.granular_temperature();
  const double tau_meas = fit_tau(theta0, th_end, t_run);
  const Vec<D> mom = hs.momentum();
  const double pscale = double(n) * hs.p.m[0] * std::sqrt(theta0);
  double pmax = 0;
  for (int k = 0; k < D; ++k) pmax = std::max(pmax, std::abs(mom[k]) / pscale);
  hs.synchronize();
  const double overlap = n <= 4000 ? hs.max_overlap() : -1.0;

  // throughput: collisions per wall second, and the soft-sphere particle-steps that would cover the
  // same physical time at dt = t_c / 50 for the reference stiffness (reference_k_n, hooke, same e).
  json cref = contact_defaults();
  cref["k_n"] = cfg.at("reference_k_n").get<double>();
  cref["e"] = e_n;
  const double tc_ref = contact_time(cref, hs.p.m[0] / 2, r / 2, std::sqrt(16 * theta0 / ktgf::pi));
  const double ps_equiv = double(n) * t_run / (tc_ref / 50.0);
  results["g0"] = g0;
  results["tau_haff"] = tau_haff;
  results["tau_reference"] = tau;
  results["tau_measured"] = tau_meas;
  results["theta_end"] = th_end;
  results["theta_reference_end"] = smooth ? haff(t_run) : y[0];
  results["theta_rot_end"] = hs.rotational_temperature();
  results["theta_rot_reference_end"] = y[1];
  results["box_length"] = l;
  results["cells_per_axis"] = hs.cells()[0];
  results["collisions"] = hs.stats.collisions;
  results["collisions_enskog"] = expected;
  results["tc_elastic_collisions"] = hs.stats.tc_elastic;
  results["crossings"] = hs.stats.crossings;
  results["stale_events"] = hs.stats.stale;
  results["dissipated"] = hs.stats.dissipated;
  results["books_max_drift"] = max_drift;
  results["max_overlap"] = overlap;
  results["hard_wall_time_s"] = wall;
  results["collisions_per_s"] = double(hs.stats.collisions) / wall;
  results["events_per_s"] = double(hs.stats.collisions + hs.stats.crossings + hs.stats.stale) / wall;
  results["reference_t_c"] = tc_ref;
  results["particle_steps_equivalent"] = ps_equiv;
  results["particle_steps_equivalent_per_s"] = ps_equiv / wall;
  results["velocity_distribution"] = vdf.to_json();
  results["dimension"] = D;
  results["omega0_enskog"] = omega0;
  // the first-Sonine a2 references are the 3D ones: discs report a2 only
  if (smooth && D == 3) sonine_checks(results["velocity_distribution"], e_n, cfg.at("tol_a2_sigma").get<double>(), checks);
  const std::string what = !smooth ? "two-temperature theory (constant beta_0)"
                           : D == 3 ? "Haff (catalogue dissipation and g0)"
                                    : "Haff for discs (Enskog frequency, catalogue henderson_2d g0)";
  if (smooth || sticking) {
    checks.push_back(check(fmt::format("theta(t = {:g} tau) vs {}", t_run / tau, what), th_end,
                           smooth ? haff(t_run) : y[0], cfg.at("tol_theta").get<double>(),
                           smooth && D == 2
                               ? "Enskog-level theory with the Henderson disc g0 (Z within 0.1% of the disc virial "
                                 "series at nu = 0.1), Maxwellian closure (the 2D HCS a2 = -0.027 at e = 0.9 changes the "
                                 "rate by 3 a2/16 = -0.5%), finite-N noise, and the growth of shear modes (velocity "
                                 "correlations) in a 2D box much longer than the mean free path: theta ends above Haff, "
                                 "measured +0.0, +2.0, +2.1, +1.0% (seeds 1-4, N = 2000, t = tau), +1.0 .. +4.2% at "
                                 "N = 4000 and +2.8 .. +5.5% at t = 2 tau (N = 2000); 3% at N = 2000, t = tau"
                           : smooth ? "Enskog-level theory with CS g0 (accurate to ~1% at alpha_s = 0.1), Maxwellian closure "
                                    "(the a2 cumulant changes the cooling rate by 3 a2/16 < 0.5% for e >= 0.8), plus the "
                                    "finite-N noise of the dissipated energy (~1/sqrt(collisions)); 3% at alpha_s = 0.1"
                                  : "two-temperature Maxwellian theory neglects v-w correlations and non-Gaussian "
                                    "cumulants, which are larger for rough spheres (a few %), plus finite-N noise "
                                    "(~2% for 2500 collisions); 5%"));
    checks.push_back(check("cooling time tau (fit of theta_0/theta = (1+t/tau)^2)", tau_meas,
                           smooth ? tau_haff : fit_tau(theta0, y[0], t_run), cfg.at("tol_theta").get<double>(),
                           "same as theta"));
  }
  if (sticking)
    checks.push_back(check("theta_rot(t_end) vs two-temperature theory", hs.rotational_temperature(), y[1],
                           cfg.at("tol_theta_rot").get<double>(),
                           "rotational temperature starts at 0 and follows the exchange term; Maxwellian and "
                           "uncorrelated-v-w closure of the theory, a few %"));
  checks.push_back(check("collisions vs Enskog frequency at the measured theta", double(hs.stats.collisions), expected,
                         cfg.at("tol_collisions").get<double>(),
                         D == 3 ? "Enskog omega with the CS g0: the CS contact value is accurate to < 1% at alpha_s = 0.1, "
                                  "velocity correlations and finite N add ~1%"
                                : "Enskog omega of discs 8 alpha g0 sqrt(theta/pi)/d with the Henderson g0 (< 0.1% at "
                                  "nu = 0.1); velocity correlations and finite N add ~1%"));
  checks.push_back(check("momentum / (N m sqrt(theta_0))", pmax, 0.0, 1e-12,
                         "every collision conserves momentum exactly up to round-off"));
  checks.push_back(check("energy books: max |KE + dissipated - E_0| / E_0", max_drift, 0.0, 1e-10,
                         "instantaneous collisions: the books close to round-off"));
  if (overlap > -1.0)
    checks.push_back(check("max overlap / contact distance at the end", std::max(overlap, 0.0), 0.0, 1e-9,
                           "event-driven: no pair ever overlaps (round-off only)"));

  // soft -> hard
  const auto& ks = cfg.at("soft_k_n");
  if (soft_wanted) {
    if (!smooth) throw Error("soft_k_n: the soft comparison is frictionless (set mu = 0)");
    json soft = json::array();
    std::vector<SoftResult> sr;
    for (std::size_t q = 0; q < ks.size(); ++q) {
      const double k = ks[q].get<double>();
      if (!(k > 0)) throw Error(fmt::format("soft_k_n[{}] = {}: stiffness must be positive", q, k));
      const double f0 = hard_frac + (1 - hard_frac) * double(q) / double(ks.size());
      const double f1 = hard_frac + (1 - hard_frac) * double(q + 1) / double(ks.size());
      sr.push_back(soft_run<D>(ctx, start, k, e_n, cfg.at("soft_steps_per_contact").get<double>(), t_run, theta0, omega0,
                            f0, f1, complete));
      if (!complete) return false;
      const auto& s = sr.back();
      soft.push_back({{"k_n", s.k_n},
                      {"t_c", s.t_c},
                      {"omega0_t_c", s.omega_tc},
                      {"tau_measured", s.tau},
                      {"theta_end", s.theta_end},
                      {"collisions", s.collisions},
                      {"tau_rel_diff_vs_hard", (s.tau - tau_meas) / tau_meas},
                      {"tau_rel_diff_vs_haff", (s.tau - tau_haff) / tau_haff},
                      {"run_time_s", s.seconds}});
    }
    results["soft"] = soft;
    const auto& stiff = sr.back();
    checks.push_back(check(fmt::format("soft tau at k_n = {:g} vs hard tau", stiff.k_n), stiff.tau, tau_meas,
                           cfg.at("tol_soft").get<double>(),
                           "same initial state; the soft cooling rate differs from the hard one by O(omega t_c) "
                           "(collisions of finite duration) plus decorrelation noise"));
    if (sr.size() >= 2) {
      const double d_soft = std::abs(sr.front().tau - tau_meas), d_stiff = std::abs(sr.back().tau - tau_meas);
      checks.push_back(check("soft->hard: |tau_soft - tau_hard| at the stiffest over the softest (< 1: converges)",
                             d_stiff / std::max(d_soft, 1e-300), 0.0, 1.0,
                             "convergence toward the hard-sphere limit as the contact time shrinks; pass = ratio <= 1"));
    }
  }
  return complete;
}

bool run_hcs_hard(Context& ctx, json& results, json& checks) {
  const int dim = ctx.cfg.at("dimension").get<int>();
  if (dim == 3) return run_hcs_hard_d<3>(ctx, results, checks);
  if (dim == 2) return run_hcs_hard_d<2>(ctx, results, checks);
  throw Error(fmt::format("dimension = {}: dem_hcs_hard is 2 (discs) or 3 (spheres)", dim));
}

}  // namespace

SceneKind hcs_hard_scene() {
  json d = {{"dimension", 3},
            {"n_particles", 1000},
            {"alpha_s", 0.1},
            {"diameter", 1e-3},
            {"density", 2500.0},
            {"theta0", 1.0},
            {"seed", 1},
            {"e", 0.9},
            {"mu", 0.0},
            {"beta_0", -1.0},
            {"mu_sticking", 1e3},
            {"tc_fraction_of_free_time", 1e-6},
            {"equilibration_collisions", 5.0},
            {"t_end_over_tau", 2.0},
            {"max_events", 2000000000},
            {"radial_distribution", "radial_distribution/carnahan_starling"},
            {"dissipation", "dissipation/lun"},
            {"reference_k_n", 1.0e5},
            {"soft_k_n", json::array()},
            {"soft_steps_per_contact", 50.0},
            {"tol_theta", 0.03},
            {"tol_theta_rot", 0.05},
            {"tol_collisions", 0.03},
            {"tol_soft", 0.05},
            {"vdf_skip_collisions", 4.0},
            {"tol_a2_sigma", 3.0}};
  return {"dem_hcs_hard",
          "hard-sphere / hard-disc (event-driven) homogeneous cooling: theta(t) vs Haff or the rough two-temperature "
          "theory, collisions vs Enskog, soft -> hard as stiffness grows",
          d, run_hcs_hard};
}

}  // namespace ktgf::harness::run
