// Shared parts of the 1D CFD-DEM scenes (issue 6; scene_cfd_dem_settling.cpp, scene_cfd_dem_beds.cpp):
// JSON readers with clear errors, the engine / box / gas / coupling set-up from a scene, the bed
// construction (loose lattice, settling), the particle momentum balance over an averaging window
// (gas pressure drop + floor - lid - momentum rate = buoyant weight), throughput with the coupling
// on and off, the exchange-book records, and the scene defaults (common_defaults, bed_defaults).
// Private to harness/src/run.
#pragma once
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ktgf/solver/coupling/cfd_dem.hpp"
#include "scene.hpp"

namespace ktgf::harness::run::cfd_dem {

namespace cp = ktgf::solver::coupling;

/// Process CPU time [s]: throughput and time shares in CPU seconds (wall time is meaningless on
/// a shared machine).
double cpu_seconds();

double num(const json& cfg, const char* key);   ///< a finite number
double pos(const json& cfg, const char* key);   ///< a number > 0
int whole(const json& cfg, const char* key, int lo);  ///< an integer >= lo

cp::Kernel kernel_from(const json& cfg);  ///< cfg.kernel {type, half_width_cells}
cp::DragLaw drag_from(const json& cfg, bool sizes_differ, Context& ctx);
/// kernel, voidage_kernel ({type: same | cell | hat, half_width_cells}; same: the kernel), substeps,
/// face_voidage_from_faces
cp::CouplingOptions options_from(const json& cfg);
cp::GasColumnSetup gas_from(const json& cfg, int cells, double height, double area);

json books_out(const cp::ExchangeBooks& b);
json exchange_check(const cp::ExchangeBooks& b);

/// Defaults every CFD-DEM scene shares (contact, gas, drag, kernel, substeps, throughput).
json common_defaults();
/// common_defaults plus those of the two bed scenes (particle count, box, settling, averaging).
json bed_defaults();

/// The engines of the CFD-DEM scenes: 3D, normal hooke | hertz, tangential none | linear_history,
/// no rolling (four instantiations; the 2D slab waits for the 2D gas).
template <class F>
void with_cfd_engine(const json& cfg, F&& f) {
  if (whole(cfg, "dimension", 1) != 3) throw Error("dimension: the CFD-DEM scenes run in 3D (the 2D slab needs the 2D gas)");
  const json& c = cfg.at("contact");
  check_contact(c);
  const std::string nm = c.at("normal").get<std::string>(), tg = c.at("tangential").get<std::string>();
  if (c.at("rolling").get<std::string>() != "none") throw Error("contact.rolling: the CFD-DEM scenes take none");
  auto go = [&](auto tag) {
    using E = typename decltype(tag)::type;
    E e;
    set_models(e, c);
    f(e);
  };
  auto by_normal = [&]<class Tn>() {
    if (nm == "hooke") go(std::type_identity<Engine<3, contact::Hooke, Tn>>{});
    else if (nm == "hertz") go(std::type_identity<Engine<3, contact::Hertz, Tn>>{});
    else throw Error("contact.normal: '" + nm + "' is not one of hooke, hertz");
  };
  if (tg == "none") by_normal.template operator()<NoTangential>();
  else if (tg == "linear_history") by_normal.template operator()<contact::LinearHistory>();
  else throw Error("contact.tangential: '" + tg + "' is not one of none, linear_history");
}

/// The box: periodic across the gas axis (width), walls at y = 0 (floor, wall 0) and y = height (lid, wall 1).
template <class E>
void make_box(E& e, const json& c, double width, double height) {
  constexpr int D = E::dim, up = D - 1;
  for (int k = 0; k < up; ++k) {
    e.dom.lo[k] = 0;
    e.dom.hi[k] = width;
    e.dom.periodic[k] = true;
  }
  e.dom.lo[up] = 0;
  e.dom.hi[up] = height;
  Wall<D> floor, lid;
  floor.normal[up] = 1.0;
  lid.normal[up] = -1.0;
  lid.point[up] = height;
  for (Wall<D>* w : {&floor, &lid}) {
    w->e = c.at("e").get<double>();
    w->mu = c.at("mu").get<double>();
  }
  e.dom.walls.push_back(floor);
  e.dom.walls.push_back(lid);
  configure_walls(e, c);
}

template <int D>
double cross_section(double width) {
  return D == 3 ? width * width : width;  // 2D discs: unit depth
}

/// Particle-steps per second with the coupling on and off from the same state, same steps.
template <class E>
json throughput(const E& e, const cp::GasColumn& gas, const cp::DragLaw& drag, const cp::CouplingOptions& opt,
                int gas_steps, Context& ctx) {
  const double n = double(e.p.size()) * gas_steps * opt.substeps;
  E a = e;
  cp::GasColumn ga = gas;
  cp::CfdDem<E> ca(a, ga, drag, opt);
  ca.init();
  const double c0 = ca.coupling_seconds;
  double t0 = cpu_seconds();
  for (int s = 0; s < gas_steps; ++s) ca.step();
  const double on = cpu_seconds() - t0;
  const double share = (ca.coupling_seconds - c0) / on;
  E b = e;
  b.body_force = {};
  b.init();
  t0 = cpu_seconds();
  for (int s = 0; s < gas_steps * opt.substeps; ++s) b.step();
  const double off = cpu_seconds() - t0;
  ctx.particle_steps += std::uint64_t(2 * n);
  return {{"particle_steps", n},
          {"coupling_on_particle_steps_per_s", n / on},
          {"coupling_off_particle_steps_per_s", n / off},
          {"slowdown_on_over_off", on / off},
          {"coupling_time_share", share},
          {"note", "process CPU time; same initial state copied twice; off = DEM with gravity and contacts only"}};
}

// ---- shared bed construction --------------------------------------------------------------------

struct BedSpec {
  std::size_t n = 0;
  double d = 0, rho = 0;    // species 0 (heavy / only)
  double d2 = 0, rho2 = 0;  // species 1 (light), fraction by number `frac2`
  double frac2 = 0;
  double spread = 0;
  std::uint64_t seed = 1;
  /// Particle volume of the bed (mean sizes) [m^3]
  [[nodiscard]] double volume_estimate() const {
    const double nl = double(n) * frac2;
    auto v = [](double di) { return 3.14159265358979323846 / 6 * di * di * di; };
    return (double(n) - nl) * v(d) + (nl > 0 ? nl * v(d2) : 0.0);
  }
};

/// Loose random lattice above the floor, then the particles fall and settle (engine dt set here).
template <class E>
double fill_bed(E& e, const BedSpec& b, double width, const json& c, double g, Context& ctx) {
  constexpr int D = E::dim, up = D - 1;
  std::mt19937_64 rng(b.seed);
  std::uniform_real_distribution<double> ur(1 - b.spread, 1 + b.spread), u01(0, 1);
  const double dmax = std::max(b.d, b.d2) * (1 + b.spread);
  const double a = 1.25 * dmax;
  const auto per_row = std::max<std::size_t>(1, std::size_t(width / a));
  const double a_lat = width / double(per_row);
  const std::size_t per_layer = (D == 3) ? per_row * per_row : per_row;
  std::vector<int> kind(b.n, 0);
  for (std::size_t i = 0; i < std::size_t(double(b.n) * b.frac2 + 0.5) && i < b.n; ++i) kind[i] = 1;
  std::shuffle(kind.begin(), kind.end(), rng);
  double top = 0;
  for (std::size_t i = 0; i < b.n; ++i) {
    const std::size_t layer = i / per_layer, in = i % per_layer;
    Vec<D> x{}, v{};
    x[0] = (double(in % per_row) + 0.5) * a_lat;
    if constexpr (D == 3) x[1] = (double(in / per_row) + 0.5) * a_lat;
    x[up] = 0.6 * dmax + double(layer) * a;
    for (int k = 0; k < D; ++k) v[k] = 0.02 * std::sqrt(g * b.d) * (2 * u01(rng) - 1);
    const double di = (kind[i] ? b.d2 : b.d) * ur(rng);
    e.p.add(x, v, di / 2, kind[i] ? b.rho2 : b.rho, kind[i]);
    top = std::max(top, x[up] + di);
  }
  // time step from the smallest contact time among the species
  double tc = inf;
  for (int s = 0; s < 2; ++s) {
    const double di = (s ? b.d2 : b.d), ri = s ? b.rho2 : b.rho;
    if (!(di > 0)) continue;
    const double m = Particles<D>::measure(di / 2) * ri;
    tc = std::min(tc, contact_time(c, m / 2, di / 4, std::sqrt(2 * g * di)));
  }
  const double nst = c.at("steps_per_contact").get<double>();
  if (nst < 10) ctx.warn(fmt::format("steps_per_contact = {} < 10 does not resolve the contact", nst));
  e.dt = tc / nst;
  e.nl.set_skin(c.at("skin").get<double>() * std::min(b.d, b.d2 > 0 ? b.d2 : b.d));
  return top;
}

/// A bed scene's box: cross-section, gas cells (the settled bed at phi ~ 0.6 times
/// height_over_bed, in cells of cell_over_d x the larger diameter), the filled loose lattice and the
/// buoyant bed weight per area.
struct BedBox {
  double width = 0, area = 0, dy = 0, height = 0;
  int cells = 0;
  double solids_volume = 0;  ///< [m^3]
  double weight = 0;         ///< buoyant bed weight per area [Pa]
};

template <class E>
BedBox build_bed(E& e, const json& cfg, const BedSpec& b, Context& ctx) {
  constexpr int D = E::dim, up = D - 1;
  const json& c = cfg.at("contact");
  const double g = pos(cfg, "g"), rho_g = pos(cfg.at("gas"), "rho_g");
  const double dref = std::max(b.d, b.d2);
  BedBox x;
  x.width = pos(cfg, "width_over_d") * dref;
  x.dy = pos(cfg, "cell_over_d") * dref;
  x.area = cross_section<D>(x.width);
  const double h_bed_est = b.volume_estimate() / (0.6 * x.area);
  x.cells = std::max(4, int(std::ceil(pos(cfg, "height_over_bed") * h_bed_est / x.dy)));
  x.height = x.cells * x.dy;
  make_box(e, c, x.width, x.height);
  e.gravity[up] = -g;
  const double top = fill_bed(e, b, x.width, c, g, ctx);
  if (top > x.height) throw Error("height_over_bed: the initial loose lattice does not fit; raise it");
  double ms = 0;
  for (std::size_t i = 0; i < e.p.size(); ++i) {
    x.solids_volume += Particles<D>::measure(e.p.r[i]);
    ms += e.p.m[i];
  }
  x.weight = (ms - rho_g * x.solids_volume) * g / x.area;
  return x;
}

/// Run gas steps until time t_end, calling each() after every gas step; false on stop.
template <class E, class Each>
bool run_until(cp::CfdDem<E>& cpl, E& e, Context& ctx, double t_end, double f0, double f1, Each&& each) {
  const double ts = e.time;
  while (e.time < t_end - 0.5 * cpl.dt_gas()) {
    cpl.step();
    ctx.particle_steps += std::uint64_t(e.p.size()) * std::uint64_t(cpl.options().substeps);
    each();
    if ((cpl.books.gas_steps & 31) == 0) {
      if (ctx.stopped()) return false;
      ctx.tick(f0 + (f1 - f0) * (e.time - ts) / std::max(t_end - ts, 1e-300), ctx.particle_steps);
    }
  }
  return true;
}

/// The particles' vertical momentum balance over an averaging window, per unit area:
///   <dp> + <floor> - <lid> - (P_y(end) - P_y(start)) / (t_end - t_start) / A = weight,
/// dp the gas pressure drop minus the gas head (the gas force on the particles in steady state),
/// floor / lid the wall contact loads (engine wall_load, walls 0 and 1), P_y the particles'
/// momentum. Sampled after every gas step.
template <class E>
struct MomentumBalance {
  static constexpr int up = E::dim - 1;
  double area = 1, head = 0;  ///< cross-section [m^2], rho_g g H [Pa]
  double s_dp = 0, s_floor = 0, s_lid = 0, p0 = 0, t0 = -1, p1 = 0, t1 = 0;
  int n = 0;
  static double momentum(const E& e) {
    double m = 0;
    for (std::size_t i = 0; i < e.p.size(); ++i) m += e.p.m[i] * e.p.v[up][i];
    return m;
  }
  void sample(const E& e, const cp::GasColumn& gas) {
    if (t0 < 0) {
      t0 = e.time;
      p0 = momentum(e);
    }
    s_dp += gas.pressure_drop() - head;
    s_floor += -e.wall_load[0][up] / area;
    s_lid += e.wall_load[1][up] / area;
    t1 = e.time;
    p1 = momentum(e);
    ++n;
  }
  [[nodiscard]] double dp() const { return n ? s_dp / n : 0.0; }
  [[nodiscard]] double floor() const { return n ? s_floor / n : 0.0; }
  [[nodiscard]] double lid() const { return n ? s_lid / n : 0.0; }
  [[nodiscard]] double rate() const { return t1 > t0 ? (p1 - p0) / (t1 - t0) / area : 0.0; }
  [[nodiscard]] double closure(double weight) const { return (dp() + floor() - lid() - rate()) / weight; }
  [[nodiscard]] json out(double weight) const {
    return {{"pressure_drop_minus_head", dp()},     {"floor_load_per_area", floor()},
            {"lid_load_per_area", lid()},           {"momentum_rate_per_area", rate()},
            {"bed_weight_per_area", weight},        {"momentum_balance_over_weight", closure(weight)},
            {"floor_load_over_weight", floor() / weight}, {"samples", n}};
  }
};

/// The balance as a check record (tolerance from the scene's tol_balance).
json balance_check(const std::string& tag, double closure, double tol);

/// Bed solids fraction from the deposited field: mean eps_s over the cells fully inside the bed
/// (cell 1 up to the last cell whose eps_s stays above half the bed's maximum, minus one).
struct BedState {
  double phi = 0;
  int lo = 1, hi = 1;  // probe cells [lo, hi)
};
BedState bed_state(const cp::GasColumn& gas);

}  // namespace ktgf::harness::run::cfd_dem
