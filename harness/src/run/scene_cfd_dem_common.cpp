// Shared parts of the 1D CFD-DEM scenes (see scene_cfd_dem_common.hpp).
#include "scene_cfd_dem_common.hpp"

#include <ctime>

#include "ktgf/registry/registry.hpp"

namespace ktgf::harness::run::cfd_dem {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double num(const json& cfg, const char* key) {
  const json& v = cfg.at(key);
  if (!v.is_number()) throw Error(fmt::format("{}: must be a number", key));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw Error(fmt::format("{} = {}: must be finite", key, x));
  return x;
}
double pos(const json& cfg, const char* key) {
  const double x = num(cfg, key);
  if (!(x > 0)) throw Error(fmt::format("{} = {}: must be > 0", key, x));
  return x;
}
int whole(const json& cfg, const char* key, int lo) {
  const double x = num(cfg, key);
  if (x != std::floor(x) || x < lo) throw Error(fmt::format("{} = {}: must be an integer >= {}", key, x, lo));
  return int(x);
}

namespace {
cp::Kernel kernel_at(const json& k, const char* key) {
  if (!k.is_object()) throw Error(fmt::format("{}: must be an object {{type, half_width_cells}}", key));
  try {
    return cp::Kernel::parse(k.at("type").get<std::string>(), whole(k, "half_width_cells", 1));
  } catch (const std::invalid_argument& e) {
    throw Error(key == std::string("kernel") ? std::string(e.what()) : fmt::format("{}: {}", key, e.what()));
  }
}
}  // namespace

cp::Kernel kernel_from(const json& cfg) { return kernel_at(cfg.at("kernel"), "kernel"); }

cp::DragLaw drag_from(const json& cfg, bool sizes_differ, Context& ctx) {
  const std::string id = cfg.at("drag").get<std::string>();
  const std::string poly = cfg.at("polydisperse").get<std::string>();
  if (poly != "auto" && poly != "on" && poly != "off")
    throw Error("polydisperse = '" + poly + "': not one of auto, on, off");
  const bool on = poly == "on" || (poly == "auto" && sizes_differ);
  if (!on && sizes_differ) ctx.warn("polydisperse = off with particles of different sizes: monodisperse drag per particle");
  const double c3 = num(cfg, "polydisperse_c3");
  if (c3 < 0 || c3 > 0.064) throw Error(fmt::format("polydisperse_c3 = {}: must be in [0, 0.064]", c3));
  try {
    return cp::DragLaw::from_id(id, on, c3);
  } catch (const registry::Error& e) {
    throw Error(e.what());
  }
}

cp::CouplingOptions options_from(const json& cfg) {
  cp::CouplingOptions o;
  o.kernel = kernel_from(cfg);
  const json& vk = cfg.at("voidage_kernel");
  if (!vk.is_object()) throw Error("voidage_kernel: must be an object {type, half_width_cells}");
  if (vk.at("type") != "same") {  // "same": the exchange kernel
    o.voidage_kernel = kernel_at(vk, "voidage_kernel");
    o.separate_voidage_kernel = true;
  }
  o.substeps = whole(cfg, "substeps", 1);
  const json& fv = cfg.at("face_voidage_from_faces");
  if (!fv.is_boolean()) throw Error("face_voidage_from_faces: must be true or false");
  o.face_voidage_from_faces = fv.get<bool>();
  return o;
}

cp::GasColumnSetup gas_from(const json& cfg, int cells, double height, double area) {
  const json& g = cfg.at("gas");
  cp::GasColumnSetup s;
  s.cells = cells;
  s.height = height;
  s.area = area;
  s.rho_g = pos(g, "rho_g");
  s.mu_g = pos(g, "mu_g");
  s.inertia = g.at("inertia").get<bool>();
  s.eps_s_cap = pos(g, "eps_s_cap");
  s.g = pos(cfg, "g");
  return s;
}

json books_out(const cp::ExchangeBooks& b) {
  return {{"particle_impulse_y", b.particle_impulse}, {"gas_impulse_y", b.gas_impulse},
          {"predicted_impulse_y", b.predicted_impulse}, {"lateral_impulse_abs", b.lateral_impulse_abs},
          {"max_step_residual", b.max_residual},      {"max_step_splitting", b.max_splitting},
          {"gas_steps", b.gas_steps},                 {"clipped_cell_steps", b.clipped_cells}};
}

json exchange_check(const cp::ExchangeBooks& b) {
  return check("momentum exchange: max over gas steps |gas + particle impulse| / sum |J_a|", b.max_residual, 0.0,
               1e-12,
               "the particles' drag impulse (with the Verlet kick weights) is deposited back with stencils whose "
               "weights sum to 1: round-off only");
}

json balance_check(const std::string& tag, double closure, double tol) {
  return check(tag + "(dp + floor - lid - dP_y/dt/A) / weight (particle momentum balance)", closure, 1.0, tol,
               "particles: gas force + walls - weight = momentum rate over the averaging window; the gas pressure "
               "drop stands for the gas force up to the gas inertia and the sampling of the wall loads at gas steps");
}

BedState bed_state(const cp::GasColumn& gas) {
  BedState s;
  double mx = 0;
  for (double x : gas.eps_s) mx = std::max(mx, x);
  int top = 0;
  while (top < gas.cells() && gas.eps_s[std::size_t(top)] > 0.5 * mx) ++top;
  s.lo = 1;
  s.hi = std::max(s.lo + 1, top - 1);
  double sum = 0;
  for (int k = s.lo; k < s.hi; ++k) sum += gas.eps_s[std::size_t(k)];
  s.phi = sum / (s.hi - s.lo);
  return s;
}

json common_defaults() {
  json c = contact_defaults();
  c["k_n"] = 100.0;
  c["e"] = 0.5;
  c["mu"] = 0.0;
  c["steps_per_contact"] = 20.0;
  return {{"dimension", 3},
          {"contact", c},
          {"g", 9.81},
          {"gas", {{"rho_g", 1.2}, {"mu_g", 1.8e-5}, {"inertia", true}, {"eps_s_cap", 0.9}}},
          {"drag", "drag/gidaspow"},
          {"polydisperse", "auto"},
          {"polydisperse_c3", 0.0},
          {"kernel", {{"type", "hat"}, {"half_width_cells", 1}}},
          {"voidage_kernel", {{"type", "same"}, {"half_width_cells", 1}}},
          {"face_voidage_from_faces", false},
          {"substeps", 20},
          {"throughput_gas_steps", 20}};
}

json bed_defaults() {
  json d = common_defaults();
  d["seed"] = 1;
  d["width_over_d"] = 10.0;
  d["cell_over_d"] = 2.0;
  d["height_over_bed"] = 3.0;
  d["t_settle"] = 0.3;
  d["average_fraction"] = 0.4;
  d["tol_weight"] = 0.05;
  d["tol_balance"] = 0.03;
  return d;
}

}  // namespace ktgf::harness::run::cfd_dem
