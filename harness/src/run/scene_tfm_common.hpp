// Private to harness/src/run: the helpers shared by the two-fluid scenes (scene_tfm*.cpp):
// closures by catalogue id, the material keys, solver-time metering, chunked advancing.
#pragma once
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "ktgf/solver/tfm/column.hpp"
#include "scene.hpp"

namespace ktgf::harness::run::tfm_common {

namespace tfm = ktgf::solver::tfm;

inline json closure_defaults(const char* drag, const char* radial, const char* kinetic, const char* friction,
                      const char* diss) {
  return {{"drag", drag},
          {"radial_distribution", radial},
          {"solids_pressure", kinetic},
          {"frictional_pressure", friction},
          {"dissipation", diss}};
}

inline tfm::ClosureSet closures_from(const json& c) {
  tfm::ClosureSet s;
  s.drag = tfm::select<tfm::DragModel>("drag", c.at("drag").get<std::string>());
  s.radial = tfm::select<tfm::RadialModel>("radial_distribution", c.at("radial_distribution").get<std::string>());
  s.kinetic_pressure = tfm::select<tfm::KineticPressureModel>("solids_pressure", c.at("solids_pressure").get<std::string>());
  s.friction_pressure =
      tfm::select<tfm::FrictionPressureModel>("frictional_pressure", c.at("frictional_pressure").get<std::string>());
  s.dissipation = tfm::select<tfm::DissipationModel>("dissipation", c.at("dissipation").get<std::string>());
  return s;
}

/// A positive finite number at cfg[key] (the schema already checked it is a number).
inline double positive(const json& cfg, const std::string& key) {
  const double v = cfg.at(key).get<double>();
  if (!(v > 0)) throw Error(fmt::format("{}: must be > 0, got {}", key, v));
  return v;
}

/// An integer >= lo at cfg[key].
inline int integer(const json& cfg, const std::string& key, int lo) {
  const double v = cfg.at(key).get<double>();
  if (v != std::floor(v) || v < lo || v > 1e7) throw Error(fmt::format("{}: must be an integer >= {}, got {}", key, lo, v));
  return int(v);
}

/// The material/column keys shared by every tfm scene.
inline json material_defaults(json d) {
  d["rho_g"] = 1.2;
  d["mu_g"] = 1.8e-5;
  d["rho_s"] = 2500.0;
  d["alpha_max"] = 0.63;
  d["alpha_min_friction"] = 0.5;
  d["g"] = 9.80665;
  return d;
}

inline tfm::ColumnSetup setup_from(const json& cfg) {
  tfm::ColumnSetup s;
  s.rho_g = positive(cfg, "rho_g");
  s.mu_g = positive(cfg, "mu_g");
  s.rho_s = positive(cfg, "rho_s");
  s.d_p = positive(cfg, "d_p");
  s.alpha_max = positive(cfg, "alpha_max");
  s.alpha_min_friction = positive(cfg, "alpha_min_friction");
  s.g = cfg.at("g").get<double>();
  if (s.alpha_max >= 1) throw Error("alpha_max: must be < 1");
  if (s.alpha_min_friction >= s.alpha_max) throw Error("alpha_min_friction: must be < alpha_max");
  if (!(s.rho_s > s.rho_g)) throw Error("rho_s: must exceed rho_g");
  s.closures = closures_from(cfg.at("closures"));
  return s;
}

/// setup_from plus the column keys of the 1D bed scenes: cells, height, dt_max, cfl, e.
inline tfm::ColumnSetup column_setup_from(const json& cfg) {
  tfm::ColumnSetup s = setup_from(cfg);
  s.cells = integer(cfg, "cells", 10);
  s.height = positive(cfg, "height");
  s.dt_max = positive(cfg, "dt_max");
  s.cfl = positive(cfg, "cfl");
  s.e = cfg.at("e").get<double>();
  return s;
}

/// alpha0 in the cells whose centre lies below h0, empty above [1].
inline std::vector<double> bed_profile(int cells, double dx, double h0, double alpha0) {
  std::vector<double> a(static_cast<std::size_t>(cells));
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = (double(k) + 0.5) * dx < h0 ? alpha0 : 0.0;
  return a;
}

/// Solver wall time and cell-steps, summed over a scene's runs.
struct Meter {
  double seconds = 0;
  std::uint64_t cell_steps = 0;
  void add(const tfm::Column& c, double secs) {
    seconds += secs;
    cell_steps += std::uint64_t(c.setup().cells) * c.steps();
  }
  void report(Context& ctx, json& results) const {
    ctx.particle_steps = cell_steps;
    results["cell_steps"] = cell_steps;
    results["solver_time_s"] = seconds;
    results["cell_steps_per_s"] = seconds > 0 ? double(cell_steps) / seconds : 0.0;
  }
};

/// The 2D scenes' key solids_viscous: implicit (true: Grid2DSetup::solids_viscous_implicit) or lagged.
inline bool solids_viscous_implicit_from(const json& cfg) {
  const auto v = cfg.at("solids_viscous").get<std::string>();
  if (v == "implicit") return true;
  if (v != "lagged")
    throw Error(fmt::format("solids_viscous: '{}' is not one of implicit (neighbours implicit, one face solve per "
                            "face grid, incremental projection), lagged (neighbours explicit)", v));
  return false;
}

/// The 2D scenes' key solids_stress: full (true: Grid2DSetup::solids_full_stress) or laplacian.
inline bool solids_full_stress_from(const json& cfg) {
  const auto v = cfg.at("solids_stress").get<std::string>();
  if (v == "full") return true;
  if (v != "laplacian")
    throw Error(fmt::format("solids_stress: '{}' is not one of laplacian (div(mu_s grad u_s)), "
                            "full (div(mu_s (grad u_s + grad u_s^T - 2/3 div u_s I)), OpenFOAM's form)", v));
  return false;
}

inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Advance `c` to t_end in chunks of `every` seconds, calling sample() after each chunk;
/// false when stopped.
template <class Sample>
inline bool advance_column(tfm::Column& c, Context& ctx, Meter& m, double t_end, double every, double frac0, double frac1,
                    Sample&& sample) {
  const double t0 = now_s();
  const std::size_t steps0 = c.steps();
  bool ok = true;
  int k = 0;
  while (c.time() < t_end) {
    ++k;
    c.run_until(std::min(t_end, every * k));
    sample();
    ctx.tick(frac0 + (frac1 - frac0) * c.time() / t_end,
             m.cell_steps + std::uint64_t(c.setup().cells) * (c.steps() - steps0));
    if (ctx.stopped()) {
      ok = false;
      break;
    }
  }
  m.add(c, now_s() - t0);
  return ok;
}

/// Hindered settling velocity u_s < 0 of a uniform suspension at alpha in a closed column (see
/// scene_tfm.cpp, tfm_sedimentation); the same force balance gives the superficial gas velocity
/// U = -u_s that keeps a uniform bed at alpha fluidised.
inline double hindered_velocity(const tfm::ColumnSetup& s, double alpha) {
  const double ag = 1 - alpha;
  return std::visit(
      [&](const auto& drag) {
        auto residual = [&](double w) {
          const double beta = drag(drag::Args<double>{alpha, s.rho_g, s.mu_g, s.d_p, w / ag});
          return w * beta - alpha * ag * ag * (s.rho_s - s.rho_g) * s.g;
        };
        double lo = 0, hi = 1;
        while (residual(hi) < 0 && hi < 1e4) hi *= 2;
        if (residual(hi) < 0) throw Error("closures.drag: no hindered settling velocity below 1e4 m/s");
        for (int i = 0; i < 200; ++i) {
          const double mid = 0.5 * (lo + hi);
          (residual(mid) > 0 ? hi : lo) = mid;
        }
        return -0.5 * (lo + hi);
      },
      s.closures.drag);
}

}  // namespace ktgf::harness::run::tfm_common
