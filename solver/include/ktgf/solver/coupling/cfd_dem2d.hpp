// Two-way coupled CFD-DEM on the 2D two-fluid grid: a 3D DEM slab (x across, y up, z the slab
// depth, periodic) under the 2D gas of gas_grid2d.hpp, exchanging momentum through the drag.
//
// One gas step = `substeps` DEM steps (dt_gas = substeps * dt_dem):
//   1. deposition with the kernel K (kernel.hpp, Grid<2>: cell-based or a hat spanning cells):
//      particle volume -> eps_s at cells; the particle-side drag coefficient c_a = beta/phi V_a
//      (drag.hpp: any catalogue `drag` closure, the polydisperse correction when sizes differ) at
//      the particle's interpolated phi and its slip against the gas of the previous step ->
//      K = sum w c_a / V_f and K u_p = sum w c_a v_a / V_f at x- and y-faces;
//   2. gas step with the drag implicit (stable for any K dt / rho_g eps_g), continuity with
//      d eps_g / dt, the MIC(0)-PCG pressure;
//   3. interpolation with the same stencils: u_g, v_g, dp/dx, dp/dy at each particle (frozen over
//      the DEM substeps, as c_a);
//   4. DEM substeps: each force evaluation gives particle a the drag F_a = c_a (u_g@a - v_a) with
//      its live velocity (z: -c_a v_z, no gas momentum across the slab) and -V_a grad p; the drag
//      impulse J_a is accumulated with the velocity-Verlet kick weights (an evaluation counts dt/2
//      in the step it is made and dt/2 in the next);
//   5. the impulse the particles received is deposited back with their step stencils as the
//      exchange source S_p at the faces (force density on the gas, -sum_a w J_a / (V dt_gas)): the
//      books sum_f S_p V dt + sum_a J_a = 0 close to round-off every gas step (max_residual).
//      The implicit gas drag of step 2 used v_a at the step start; the difference R = S_p - (K u_p
//      - K u) on the gas's faces (the particles' velocity change within the gas step) is applied
//      as an explicit source in the next gas step, so the gas momentum receives exactly the
//      exchanged impulse, one step late for the part R (cumulative books: gas_received).
//      Exchange deposited on wall / inlet faces goes into the walls (wall_impulse, reported).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <utility>
#include <vector>

#include "ktgf/solver/coupling/cfd_dem.hpp"
#include "ktgf/solver/coupling/drag.hpp"
#include "ktgf/solver/coupling/gas_grid2d.hpp"
#include "ktgf/solver/coupling/kernel.hpp"
#include "ktgf/solver/dem/particles.hpp"

namespace ktgf::solver::coupling {

/// Momentum exchanged in x and y [N s], cumulative, and the per-step residuals.
struct ExchangeBooks2D {
  std::array<double, 2> particle_impulse{};  ///< drag impulse received by the particles
  std::array<double, 2> deposited_impulse{}; ///< sum_f S_p V dt over all faces (walls included)
  std::array<double, 2> gas_received{};      ///< drag impulse the gas momentum equation applied (implicit + carry)
  std::array<double, 2> wall_impulse{};      ///< S_p V dt deposited on wall / inlet faces
  std::array<double, 2> carry{};             ///< outstanding carry-over R V dt (applied next step)
  double lateral_impulse_abs = 0;            ///< |drag impulse| across the slab (z)
  double max_residual = 0;                   ///< max over steps |deposited + particle| / sum |J_a|
  double last_residual = 0;
  double max_splitting = 0;                  ///< max over steps |carry| / sum |J_a|
  std::uint64_t gas_steps = 0;
  std::uint64_t clipped_cells = 0;
  double max_volume_residual = 0;            ///< gas volume balance, max over steps and cells [1]
  double max_courant = 0;
  int max_pressure_iterations = 0;
};

template <class E>
class CfdDem2D {
 public:
  static_assert(E::dim == 3, "the pseudo-2D bed: 3D spheres in a slab");
  static constexpr int ax = 0, ay = 1, az = 2;  ///< particle axes: across, up, slab depth

  CfdDem2D(E& engine, GasGrid2D& gas, DragLaw drag, CouplingOptions opt)
      : e_(engine), gas_(gas), grid_(gas.grid(ax, ay)), drag_(std::move(drag)), opt_(opt) {}

  ExchangeBooks2D books;
  double coupling_seconds = 0;  ///< process CPU time in deposition, gas, interpolation and particle forces
  std::vector<double> phi_p, c_p, ugx_p, ugy_p, dpx_p, dpy_p, vol;  ///< per particle, current gas step
  std::vector<double> sx, sy;  ///< exchange S_p at x-/y-faces of the last step [N m^-3]

  [[nodiscard]] double dt_gas() const noexcept { return opt_.substeps * e_.dt; }
  [[nodiscard]] const Grid<2>& grid() const noexcept { return grid_; }
  [[nodiscard]] const CouplingOptions& options() const noexcept { return opt_; }

  /// Hook the body force, build the first fields, initialise the engine (instead of e.init()).
  void init() {
    e_.body_force = [this](dem::Particles<3>& p, double) { return apply(p); };
    const std::size_t n = e_.p.size();
    jx_.assign(n, 0.0);
    jy_.assign(n, 0.0);
    lx_.assign(n, 0.0);
    ly_.assign(n, 0.0);
    std::fill(gas_.rx.begin(), gas_.rx.end(), 0.0);
    std::fill(gas_.ry.begin(), gas_.ry.end(), 0.0);
    first_ = true;
    prepare(false);
    e_.init();
    first_ = false;
  }

  /// One gas step.
  void step() {
    prepare(true);
    for (int s = 0; s < opt_.substeps; ++s) e_.step();
    finish();
  }

 private:
  E& e_;
  GasGrid2D& gas_;
  Grid<2> grid_;
  DragLaw drag_;
  CouplingOptions opt_;
  std::vector<Stencil<2>> sc_, sxf_, syf_;
  std::vector<double> jx_, jy_, lx_, ly_, work_, work2_, sauter_, y_p_;
  std::array<double, 2> implicit_{};
  bool first_ = true;
  bool gas_started_ = false;

  static double cpu_now() noexcept {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  }

  /// Deposition, drag coefficients, the gas step (unless `gas_step` is false: init), interpolation.
  void prepare(bool gas_step) {
    const double t0 = cpu_now();
    auto& p = e_.p;
    const std::size_t n = p.size();
    const auto& gs = gas_.setup();
    sc_.resize(n);
    sxf_.resize(n);
    syf_.resize(n);
    for (auto* v : {&vol, &phi_p, &c_p, &ugx_p, &ugy_p, &dpx_p, &dpy_p, &work_, &work2_, &y_p_}) v->resize(n);
    // the three 2D stencils of a particle from its four 1D ones (x and y at cells and at faces),
    // built in place in the kept vectors (no per-step temporaries or copies)
    const Axis& gx = grid_.axis[0];
    const Axis& gy = grid_.axis[1];
    for (std::size_t i = 0; i < n; ++i) {
      const Stencil1 xc = stencil1(opt_.kernel, gx, Location::cell, p.x[ax][i]);
      const Stencil1 xf = stencil1(opt_.kernel, gx, Location::face, p.x[ax][i]);
      const Stencil1 yc = stencil1(opt_.kernel, gy, Location::cell, p.x[ay][i]);
      const Stencil1 yf = stencil1(opt_.kernel, gy, Location::face, p.x[ay][i]);
      tensor_into<2>(sc_[i], {&xc, &yc}, grid_, GasGrid2D::cells_loc);
      tensor_into<2>(sxf_[i], {&xf, &yc}, grid_, GasGrid2D::xfaces_loc);
      tensor_into<2>(syf_[i], {&xc, &yf}, grid_, GasGrid2D::yfaces_loc);
      vol[i] = dem::Particles<3>::measure(p.r[i]);
    }
    // 1. deposition: solids fraction and the Sauter mean diameter
    deposit_density<2>(grid_, GasGrid2D::cells_loc, sc_, vol, gas_.eps_s);
    for (std::size_t i = 0; i < n; ++i) work_[i] = vol[i] / (2 * p.r[i]);
    deposit_density<2>(grid_, GasGrid2D::cells_loc, sc_, work_, sauter_);
    if (!gas_started_) {
      gas_.reset_history();
      gas_started_ = true;
    }
    const double cap = gs.eps_s_cap;
    for (std::size_t i = 0; i < n; ++i) {
      const double es = sc_[i].interpolate(gas_.eps_s), sv = sc_[i].interpolate(sauter_);
      phi_p[i] = std::min(std::max(es, 1e-12), cap);
      y_p_[i] = (sv > 0 && es > 0) ? 2 * p.r[i] * sv / es : 1.0;
      ugx_p[i] = sxf_[i].interpolate(gas_.u);
      ugy_p[i] = syf_[i].interpolate(gas_.v);
    }
    // drag coefficient per particle at its slip against the previous gas
    drag_.visit([&](const auto& law) {
      for (std::size_t i = 0; i < n; ++i) {
        const double wx = ugx_p[i] - p.v[ax][i], wy = ugy_p[i] - p.v[ay][i], wz = -p.v[az][i];
        const double s = std::sqrt(wx * wx + wy * wy + wz * wz);
        c_p[i] = law(phi_p[i], gs.rho_g, gs.mu_g, 2 * p.r[i], s, y_p_[i]) / phi_p[i] * vol[i];
      }
    });
    deposit_density<2>(grid_, GasGrid2D::xfaces_loc, sxf_, c_p, gas_.kx);
    deposit_density<2>(grid_, GasGrid2D::yfaces_loc, syf_, c_p, gas_.ky);
    for (std::size_t i = 0; i < n; ++i) {
      work_[i] = c_p[i] * p.v[ax][i];
      work2_[i] = c_p[i] * p.v[ay][i];
    }
    deposit_density<2>(grid_, GasGrid2D::xfaces_loc, sxf_, work_, gas_.px);
    deposit_density<2>(grid_, GasGrid2D::yfaces_loc, syf_, work2_, gas_.py);
    if (!gas_step) {
      for (std::size_t i = 0; i < n; ++i) {
        dpx_p[i] = sxf_[i].interpolate(gas_.dpdx);
        dpy_p[i] = syf_[i].interpolate(gas_.dpdy);
      }
      coupling_seconds += cpu_now() - t0;
      return;
    }
    // 2. gas
    gas_.step(dt_gas());
    implicit_ = gas_.implicit_drag_on_gas();
    books.clipped_cells += std::uint64_t(gas_.clipped());
    books.max_volume_residual = std::max(books.max_volume_residual, gas_.volume_residual());
    books.max_courant = std::max(books.max_courant, gas_.courant());
    books.max_pressure_iterations = std::max(books.max_pressure_iterations, gas_.pressure_iterations());
    // the carry applied in this step
    const double dtg = dt_gas();
    for (int k = 0; k < 2; ++k) books.gas_received[std::size_t(k)] += implicit_[std::size_t(k)] * dtg;
    for (int k = 0; k < 2; ++k) {
      const auto& r = k == 0 ? gas_.rx : gas_.ry;
      const auto& loc = k == 0 ? GasGrid2D::xfaces_loc : GasGrid2D::yfaces_loc;
      double s = 0;
      for (std::size_t f = 0; f < r.size(); ++f) s += r[f] * grid_.volume(loc, int(f));
      books.gas_received[std::size_t(k)] += s * dtg;
    }
    // 3. interpolation of the new gas
    for (std::size_t i = 0; i < n; ++i) {
      ugx_p[i] = sxf_[i].interpolate(gas_.u);
      ugy_p[i] = syf_[i].interpolate(gas_.v);
      dpx_p[i] = sxf_[i].interpolate(gas_.dpdx);
      dpy_p[i] = syf_[i].interpolate(gas_.dpdy);
    }
    coupling_seconds += cpu_now() - t0;
  }

  /// The body force of one force evaluation; returns its power [W].
  double apply(dem::Particles<3>& p) {
    const double t0 = cpu_now();
    const std::size_t n = p.size();
    const double w = first_ ? 0.5 * e_.dt : e_.dt;
    double power = 0, lateral = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double c = c_p[i];
      const double fx = c * (ugx_p[i] - p.v[ax][i]), fy = c * (ugy_p[i] - p.v[ay][i]), fz = -c * p.v[az][i];
      const double gx = -vol[i] * dpx_p[i], gy = -vol[i] * dpy_p[i];
      p.f[ax][i] += fx + gx;
      p.f[ay][i] += fy + gy;
      p.f[az][i] += fz;
      power += (fx + gx) * p.v[ax][i] + (fy + gy) * p.v[ay][i] + fz * p.v[az][i];
      jx_[i] += fx * w;
      jy_[i] += fy * w;
      lx_[i] = fx;
      ly_[i] = fy;
      lateral += std::fabs(fz) * w;
    }
    books.lateral_impulse_abs += lateral;
    coupling_seconds += cpu_now() - t0;
    return power;
  }

  void finish() {
    const double t0 = cpu_now();
    const std::size_t n = e_.p.size();
    const double half = 0.5 * e_.dt, dtg = dt_gas();
    std::array<double, 2> jp{0.0, 0.0};
    double scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = jx_[i] - half * lx_[i], b = jy_[i] - half * ly_[i];
      work_[i] = -a / dtg;
      work2_[i] = -b / dtg;
      jp[0] += a;
      jp[1] += b;
      scale += std::fabs(a) + std::fabs(b);
      jx_[i] = half * lx_[i];
      jy_[i] = half * ly_[i];
    }
    deposit_density<2>(grid_, GasGrid2D::xfaces_loc, sxf_, work_, sx);
    deposit_density<2>(grid_, GasGrid2D::yfaces_loc, syf_, work2_, sy);
    // books and the carry R = S_p - (K u_p - K u) on the gas's faces
    const int nx = gas_.nx(), ny = gas_.ny();
    std::array<double, 2> dep{0.0, 0.0}, wall{0.0, 0.0}, carry{0.0, 0.0};
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const std::size_t F = gas_.xface(i, j);
        const double V = grid_.volume(GasGrid2D::xfaces_loc, int(F));
        dep[0] += sx[F] * V * dtg;
        if (i == 0 || i == nx) {
          wall[0] += sx[F] * V * dtg;
          gas_.rx[F] = 0;
        } else {
          gas_.rx[F] = sx[F] - (gas_.px[F] - gas_.kx[F] * gas_.u[F]);
          carry[0] += gas_.rx[F] * V * dtg;
        }
      }
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t F = gas_.yface(i, j);
        const double V = grid_.volume(GasGrid2D::yfaces_loc, int(F));
        dep[1] += sy[F] * V * dtg;
        if (j == 0) {
          wall[1] += sy[F] * V * dtg;
          gas_.ry[F] = 0;
        } else {
          gas_.ry[F] = sy[F] - (gas_.py[F] - gas_.ky[F] * gas_.v[F]);
          carry[1] += gas_.ry[F] * V * dtg;
        }
      }
    const double sc = scale > 0 ? scale : 1.0;
    for (std::size_t k = 0; k < 2; ++k) {
      books.particle_impulse[k] += jp[k];
      books.deposited_impulse[k] += dep[k];
      books.wall_impulse[k] += wall[k];
      books.carry[k] = carry[k];
    }
    books.last_residual = (std::fabs(dep[0] + jp[0]) + std::fabs(dep[1] + jp[1])) / sc;
    books.max_residual = std::max(books.max_residual, books.last_residual);
    books.max_splitting = std::max(books.max_splitting, (std::fabs(carry[0]) + std::fabs(carry[1])) / sc);
    ++books.gas_steps;
    coupling_seconds += cpu_now() - t0;
  }
};

}  // namespace ktgf::solver::coupling
