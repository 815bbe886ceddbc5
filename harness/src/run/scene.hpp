// Private to harness/src/run: the scene context, time series, engine construction from a
// scene's "contact" block, and the table of scene kinds.
#pragma once
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "ktgf/contact_damping/contact_damping.hpp"
#include "ktgf/harness/io.hpp"
#include "ktgf/numerics/contact_damping.hpp"
#include "ktgf/solver/dem/engine.hpp"

namespace ktgf::harness::run {

using namespace ktgf::solver::dem;
using ktgf::solver::Spin;
using ktgf::solver::Vec;

/// Columns of doubles, written as CSV.
struct Series {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  void row(std::vector<double> r) { rows.push_back(std::move(r)); }
  [[nodiscard]] std::string csv() const;
};

/// What a scene sees: its configuration, a stop flag, progress reporting, warnings.
class Context {
 public:
  Context(const json& cfg, const std::atomic<bool>* stop, bool progress);
  const json& cfg;
  Series series;
  json warnings = json::array();
  std::uint64_t particle_steps = 0;
  [[nodiscard]] bool stopped() const noexcept { return stop_ != nullptr && stop_->load(std::memory_order_relaxed); }
  /// Report progress: fraction done in [0, 1]; also counts particle-steps.
  void tick(double fraction, std::uint64_t particle_steps_now);
  void warn(const std::string& w);
  void finish_progress();
  [[nodiscard]] double elapsed() const;

 private:
  const std::atomic<bool>* stop_;
  bool show_;
  std::chrono::steady_clock::time_point t0_, last_;
};

/// A scene: fills `results` and `checks` (each {name, measured, reference, rel_error, tolerance,
/// justification, pass}); returns false when interrupted before the end.
using SceneFn = std::function<bool(Context&, json& results, json& checks)>;

struct SceneKind {
  std::string name;
  std::string description;
  json defaults;
  SceneFn run;
};

SceneKind binary_collision_scene();
SceneKind wall_drop_scene();
SceneKind hcs_scene();
SceneKind hcs_hard_scene();
SceneKind sliding_roll_scene();
SceneKind settling_scene();
SceneKind packing_scene();
SceneKind shear_scene();
SceneKind segregation_scene();
SceneKind oblique_impact_scene();
SceneKind tfm_hcs_scene();
SceneKind tfm_sedimentation_scene();
SceneKind tfm_packed_bed_scene();
SceneKind tfm_mms_scene();
SceneKind tfm_fluidization_scene();
SceneKind tfm_homogeneous_shear_scene();
SceneKind tfm_bubbling_bed_scene();
SceneKind tfm_mms_2d_scene();
SceneKind tfm_mms_2d_full_scene();
SceneKind tfm_couette_scene();
SceneKind cfd_dem_settling_scene();
SceneKind cfd_dem_packed_bed_scene();
SceneKind cfd_dem_binary_bed_scene();
SceneKind cfd_dem_bubbling_bed_scene();
const std::vector<SceneKind>& kinds();

/// A check record; pass = |rel_error| <= tolerance.
json check(const std::string& name, double measured, double reference, double tolerance, const std::string& why);

/// Sonine a2 and flatness of a velocity_distribution JSON (velocity_distribution.hpp) against the
/// first-Sonine HCS theory at restitution e (scene_hcs.cpp; used by dem_hcs and dem_hcs_hard).
void sonine_checks(const json& vdf, double e, double k_sigma, json& checks);

/// The default "contact" block of every scene.
json contact_defaults();
/// Physical checks of a contact block (e in [0, 1], positive stiffness, ...): Error naming the key.
void check_contact(const json& contact);

/// Relative contact time reference for the scene's time step: t_c of a pair of effective mass
/// m_eff and radius r_eff at approach speed v (Hertz only), from the catalogue's maps.
double contact_time(const json& contact, double m_eff, double r_eff, double v_char);

/// Build the engine for the scene's dimension and contact block, then call f(engine).
/// Every (dimension, normal, tangential, rolling[, cohesion]) choice is one instantiation;
/// a scene that takes contact.cohesion instantiates with AllowCohesion = true (others reject it).
template <bool AllowCohesion = false, class F>
void with_engine(int dim, const json& c, F&& f);

/// After the scene has added its walls: per-wall dashpots and tangential laws from each wall's e, mu.
template <class E>
void configure_walls(E& e, const json& c);

// ---- implementation of the templates --------------------------------------------------------

template <class E>
void set_models(E& e, const json& c) {
  using N = typename E::normal_type;
  using T = typename E::tangential_type;
  using R = typename E::rolling_type;
  const double en = c.at("e").get<double>();
  e.threads = c.at("threads").get<int>();
  e.sort_every = c.value("sort_every", 0);
  if constexpr (std::is_same_v<N, contact::Hooke>) {
    e.normal.k_n = c.at("k_n").get<double>();
    e.dashpot = LinearDashpot(e.normal, en);
  } else {
    e.normal.e_star = c.at("e_star").get<double>();
    e.dashpot = TsujiDashpot(e.normal, en >= 1.0 ? 0.0 : numerics::hertz_tsuji_alpha_interp(en));
  }
  if constexpr (std::is_same_v<T, contact::LinearHistory>) e.tangential.k_t = c.at("k_t").get<double>();
  if constexpr (std::is_same_v<T, contact::Mindlin>) e.tangential.g_star = c.at("g_star").get<double>();
  if constexpr (has_tangential<T>) {
    e.tangential.eta_t = c.at("eta_t").get<double>();
    e.tangential.mu = c.at("mu").get<double>();
  }
  if constexpr (has_rolling<R>) e.rolling.mu_r = c.at("mu_r").get<double>();
  if constexpr (std::is_same_v<R, contact::Epsd>) {
    e.rolling.eta_r = c.at("eta_r").get<double>();
    e.rolling.k_r_factor = c.at("k_r_factor").get<double>();
  }
  if constexpr (has_cohesion<typename E::cohesion_type>)
    e.cohesion = contact::VanDerWaals{c.at("hamaker").get<double>(), c.at("s_min").get<double>(),
                                      c.at("s_cut").get<double>(), c.at("r_asp").get<double>()};
}

template <class E>
void configure_walls(E& e, const json& c) {
  using N = typename E::normal_type;
  using T = typename E::tangential_type;
  e.wall_dashpot.clear();
  e.wall_tangential.clear();
  for (const auto& w : e.dom.walls) {
    if constexpr (std::is_same_v<N, contact::Hooke>) e.wall_dashpot.emplace_back(e.normal, w.e);
    else e.wall_dashpot.emplace_back(e.normal, w.e >= 1.0 ? 0.0 : numerics::hertz_tsuji_alpha_interp(w.e));
    T t = e.tangential;
    if constexpr (has_tangential<T>) t.mu = w.mu;
    e.wall_tangential.push_back(t);
  }
  (void)c;
}

template <int D, bool AllowCohesion = false, class F>
void with_engine_d(const json& c, F&& f) {
  check_contact(c);
  const std::string nm = c.at("normal").get<std::string>(), tg = c.at("tangential").get<std::string>(),
                    rl = c.at("rolling").get<std::string>(),
                    ch = c.contains("cohesion") ? c.at("cohesion").get<std::string>() : std::string("none");
  auto go = [&](auto tag) {
    using E = typename decltype(tag)::type;
    E e;
    set_models(e, c);
    f(e);
  };
  if (nm != "hooke" && nm != "hertz") throw Error("contact.normal: '" + nm + "' is not one of hooke, hertz");
  if (tg != "none" && tg != "linear_history" && tg != "mindlin")
    throw Error("contact.tangential: '" + tg + "' is not one of none, linear_history, mindlin");
  if (tg == "mindlin" && nm != "hertz")
    throw Error("contact.tangential: mindlin needs contact.normal = hertz (k_t = 8 G* sqrt(R* delta) is the Hertz contact's)");
  if (rl != "none" && rl != "constant_torque" && rl != "epsd")
    throw Error("contact.rolling: '" + rl + "' is not one of none, constant_torque, epsd");
  if (rl != "none" && tg == "none") throw Error("contact.rolling: a rolling term needs a tangential term (contact.tangential)");
  if (ch != "none" && ch != "van_der_waals") throw Error("contact.cohesion: '" + ch + "' is not one of none, van_der_waals");
  if (ch != "none" && !AllowCohesion)
    throw Error("contact.cohesion: this scene takes no cohesion term (dem_oblique_impact does)");
  auto by_cohesion = [&]<class Nm, class Tn, class Rl>() {
    if constexpr (AllowCohesion)
      if (ch == "van_der_waals") return go(std::type_identity<Engine<D, Nm, Tn, Rl, contact::VanDerWaals>>{});
    go(std::type_identity<Engine<D, Nm, Tn, Rl>>{});
  };
  auto by_rolling = [&]<class Nm, class Tn>() {
    if (rl == "none") by_cohesion.template operator()<Nm, Tn, NoRolling>();
    else if (rl == "constant_torque") by_cohesion.template operator()<Nm, Tn, contact::ConstantTorque>();
    else by_cohesion.template operator()<Nm, Tn, contact::Epsd>();
  };
  auto by_tangential = [&]<class Nm>() {
    if (tg == "none") by_cohesion.template operator()<Nm, NoTangential, NoRolling>();
    else if (tg == "linear_history") by_rolling.template operator()<Nm, contact::LinearHistory>();
    else if constexpr (std::is_same_v<Nm, contact::Hertz>) by_rolling.template operator()<Nm, contact::Mindlin>();
  };
  if (nm == "hooke") by_tangential.template operator()<contact::Hooke>();
  else by_tangential.template operator()<contact::Hertz>();
}

template <bool AllowCohesion, class F>
void with_engine(int dim, const json& c, F&& f) {
  if (dim == 3) with_engine_d<3, AllowCohesion>(c, f);
  else if (dim == 2) with_engine_d<2, AllowCohesion>(c, f);
  else throw Error("dimension: must be 2 or 3");
}

/// The energy books as JSON.
inline json books_json(const Books& b) {
  return {{"ke_trans", b.ke_trans},           {"ke_rot", b.ke_rot},           {"elastic", b.elastic},
          {"potential", b.potential},         {"diss_normal", b.diss_normal}, {"diss_tangential", b.diss_tangential},
          {"diss_sliding", b.diss_sliding},   {"diss_rolling", b.diss_rolling}, {"work_external", b.work_external},
          {"cohesive", b.cohesive},           {"work_stiffness", b.work_stiffness}, {"total", b.total()}};
}

/// Step the engine until `t_end` (or stop); calls `each(step)` after every step. Returns false on stop.
template <class E, class Each>
bool advance(E& e, Context& ctx, double t_end, double frac0, double frac1, Each&& each) {
  const double t_start = e.time;
  const std::uint64_t n = e.p.size();
  while (e.time < t_end - 0.5 * e.dt) {
    e.step();
    ctx.particle_steps += n;
    each();
    if ((e.steps & 255) == 0) {
      if (ctx.stopped()) return false;
      ctx.tick(frac0 + (frac1 - frac0) * (e.time - t_start) / (t_end - t_start), ctx.particle_steps);
    }
  }
  return true;
}

}  // namespace ktgf::harness::run
