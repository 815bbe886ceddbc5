// Scene context (progress, warnings), the time-series CSV, shared scene helpers.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "scene.hpp"

namespace ktgf::harness::run {

std::string Series::csv() const {
  std::string s;
  for (std::size_t k = 0; k < columns.size(); ++k) s += (k ? "," : "") + columns[k];
  s += "\n";
  for (const auto& r : rows) {
    for (std::size_t k = 0; k < r.size(); ++k) s += fmt::format("{}{:.10g}", k ? "," : "", r[k]);
    s += "\n";
  }
  return s;
}

Context::Context(const json& c, const std::atomic<bool>* stop, bool progress)
    : cfg(c), stop_(stop), show_(progress && isatty(STDERR_FILENO)), t0_(std::chrono::steady_clock::now()), last_(t0_) {}

double Context::elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

void Context::tick(double fraction, std::uint64_t ps) {
  if (!show_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < 0.5) return;
  last_ = now;
  const double el = elapsed();
  const double rate = el > 0 ? double(ps) / el : 0.0;
  const double eta = fraction > 1e-6 ? el * (1 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r  %5.1f%%  %.3g particle-steps/s  ETA %.0f s   ", 100 * fraction, rate, eta);
  std::fflush(stderr);
}

void Context::finish_progress() {
  if (show_) std::fprintf(stderr, "\r%60s\r", "");
}

void Context::warn(const std::string& w) {
  warnings.push_back(w);
  std::fprintf(stderr, "warning: %s\n", w.c_str());
}

json check(const std::string& name, double measured, double reference, double tolerance, const std::string& why) {
  const double rel = reference != 0 ? (measured - reference) / std::abs(reference) : measured;
  return {{"name", name},           {"measured", measured}, {"reference", reference}, {"rel_error", rel},
          {"tolerance", tolerance}, {"justification", why}, {"pass", std::abs(rel) <= tolerance}};
}

json contact_defaults() {
  return {{"normal", "hooke"},   {"k_n", 1.0e4},  {"e_star", 1.0e8}, {"e", 0.9},   {"tangential", "none"},
          {"k_t", 2.857e3},      {"eta_t", 0.0},  {"mu", 0.5},       {"rolling", "none"}, {"mu_r", 0.0},
          {"steps_per_contact", 50.0}, {"skin", 0.2}, {"threads", 1},
          // mindlin, epsd, van_der_waals (catalogue defaults of contact/{tangential,rolling,cohesion}.hpp)
          {"g_star", 4.0e7}, {"eta_r", 0.3}, {"k_r_factor", 2.25}, {"cohesion", "none"}, {"hamaker", 1.0e-19},
          {"s_min", 4.0e-10}, {"s_cut", 1.0e-7}, {"r_asp", 0.0}};
}

void check_contact(const json& c) {
  auto need = [&](const char* key, double lo, double hi, bool lo_open, const char* what) {
    const double v = c.at(key).get<double>();
    if (!(lo_open ? v > lo : v >= lo) || !(v <= hi))
      throw Error(fmt::format("contact.{} = {}: {}", key, v, what));
  };
  need("e", 0.0, 1.0, true, "restitution must be in (0, 1] (e = 0 is overdamped: the contact never ends)");
  need("k_n", 0.0, inf, true, "stiffness must be positive");
  need("e_star", 0.0, inf, true, "modulus must be positive");
  need("k_t", 0.0, inf, false, "must be >= 0");
  need("eta_t", 0.0, inf, false, "must be >= 0");
  need("mu", 0.0, inf, false, "must be >= 0");
  need("mu_r", 0.0, inf, false, "must be >= 0");
  need("steps_per_contact", 0.0, inf, true, "must be positive");
  need("skin", 0.0, inf, true, "must be positive (a fraction of the diameter)");
  // OpenMP team of the engine (1: serial, bit-reproducible; 0: all cores; it pays from ~1e4 particles
  // with many contacts, ~1e5 dilute: README "OpenMP")
  if (!c.at("threads").is_number_integer() || c.at("threads").get<int>() < 0 || c.at("threads").get<int>() > 256)
    throw Error(fmt::format("contact.threads = {}: expected an integer in [0, 256] (0 = all cores)", c.at("threads").dump()));
  // spatial sort every sort_every-th neighbour rebuild (Engine::sort_every): a key only of the
  // scenes that never address a particle by its index (dem_hcs); elsewhere it is an unknown key
  if (c.contains("sort_every") &&
      (!c.at("sort_every").is_number_integer() || c.at("sort_every").get<long long>() < 0 ||
       c.at("sort_every").get<long long>() > 1000000))
    throw Error(fmt::format("contact.sort_every = {}: expected an integer in [0, 1000000] (neighbour rebuilds "
                            "between spatial sorts, 0 = never)",
                            c.at("sort_every").dump()));
  auto opt = [&](const char* key, double lo, bool lo_open, const char* what) {
    if (c.contains(key)) need(key, lo, inf, lo_open, what);
  };
  opt("g_star", 0.0, true, "shear modulus must be positive");
  opt("eta_r", 0.0, false, "must be >= 0");
  opt("k_r_factor", 0.0, false, "must be >= 0");
  opt("hamaker", 0.0, false, "must be >= 0");
  opt("s_min", 0.0, true, "inner cut-off must be positive");
  opt("r_asp", 0.0, false, "must be >= 0");
  if (c.contains("s_cut") && c.contains("s_min") && !(c.at("s_cut").get<double>() > c.at("s_min").get<double>()))
    throw Error(fmt::format("contact.s_cut = {}: the outer cut-off must exceed contact.s_min = {}",
                            c.at("s_cut").get<double>(), c.at("s_min").get<double>()));
}

double contact_time(const json& c, double m_eff, double r_eff, double v_char) {
  const double e = c.at("e").get<double>();
  if (c.at("normal").get<std::string>() == "hooke") {
    const double k = c.at("k_n").get<double>();
    return contact_damping::linear_contact_time(k, contact_damping::linear_damping_from_e(e, k, m_eff), m_eff);
  }
  const double kh = 4.0 / 3.0 * c.at("e_star").get<double>() * std::sqrt(r_eff);
  const double alpha = e >= 1.0 ? 0.0 : numerics::hertz_tsuji_alpha_interp(e);
  return numerics::hertz_tsuji_contact_time_scaled(alpha) * std::pow(m_eff * m_eff / (kh * kh * v_char), 0.2);
}

const std::vector<SceneKind>& kinds() {
  static const std::vector<SceneKind> k = {binary_collision_scene(), wall_drop_scene(), hcs_scene(), hcs_hard_scene(),
                                           sliding_roll_scene(), settling_scene(), packing_scene(), oblique_impact_scene(), shear_scene(),
                                           segregation_scene(),
                                           tfm_hcs_scene(), tfm_sedimentation_scene(), tfm_packed_bed_scene(), tfm_mms_scene(),
                                           tfm_fluidization_scene(), tfm_homogeneous_shear_scene(),
                                           cfd_dem_settling_scene(), cfd_dem_packed_bed_scene(), cfd_dem_binary_bed_scene(), cfd_dem_bubbling_bed_scene(),
                                           tfm_bubbling_bed_scene(), tfm_mms_2d_scene(), tfm_mms_2d_full_scene(), tfm_couette_scene()};
  return k;
}

}  // namespace ktgf::harness::run
