// Two-way coupled CFD-DEM (Euler-Lagrange): the DEM engine and the 1D gas column, exchanging
// momentum through the drag with conservative bookkeeping.
//
// One gas step = `substeps` DEM steps (dt_gas = substeps * dt_dem):
//   1. deposit (kernel K, cell fields): particle volume -> eps_s; (face fields) volume flux
//      V_a v_a,y -> q_s and V_a/d_a -> the local Sauter mean <d> = sum V / sum (V/d); optionally
//      the particle volume at faces -> the gas's face voidage (CouplingOptions);
//   2. gas continuity -> eps_g u_g, u_g at faces;
//   3. interpolate with the same stencils: phi, u_g, <d> at each particle (frozen for the step);
//   4. predicted drag F_a(v_a now) deposited -> f_p at faces; gas momentum -> dp/dy; dp/dy at
//      each particle;
//   5. DEM substeps: at every force evaluation each particle gets the drag with its live velocity,
//      F_a = (beta/phi) V_a (u_g - v_a) (drag.hpp), and -V_a dp/dy along the gas axis; the drag
//      impulse J_a is accumulated with the weights velocity Verlet applies it with (an evaluation
//      counts dt/2 in the step it is made and dt/2 in the next: the kicks);
//   6. the exact impulse the particles received is deposited back with their step stencils as the
//      gas's source S_p (force density on the gas, -sum_a w J_a / (V dt_gas)): the exchange books
//      (sum_f S_p V dt + sum_a J_a = 0) close to round-off every gas step.
// The gas pressure of step n uses the predicted drag of step 4 (no lag at steady state); the
// difference between the predicted and the exchanged impulse is reported (`splitting`).
// Grid-dimension generic parts (Grid<G>, stencils, DragLaw) live in kernel.hpp / drag.hpp; the
// 2D gas will reuse them with a Poisson pressure step in place of the column's integration.
#pragma once
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "ktgf/solver/coupling/drag.hpp"
#include "ktgf/solver/coupling/gas_column.hpp"
#include "ktgf/solver/coupling/kernel.hpp"
#include "ktgf/solver/dem/particles.hpp"

namespace ktgf::solver::coupling {

struct CouplingOptions {
  Kernel kernel{};  ///< stencils of the momentum exchange (solids flux, drag, u_g, dp/dy at faces)
  /// The kernel of the particle volume -> eps_s (cell fields: the gas voidage, the Sauter mean)
  /// and back to the particles' phi of the drag law, when `separate_voidage_kernel`; otherwise
  /// `kernel` (default: one kernel for everything). A voidage kernel wider than the exchange
  /// kernel smooths the solids fraction over several particle diameters (the drag closures are
  /// fits to averages over many particles) without widening the momentum stencils.
  Kernel voidage_kernel{};
  bool separate_voidage_kernel = false;
  [[nodiscard]] const Kernel& voidage() const noexcept { return separate_voidage_kernel ? voidage_kernel : kernel; }
  int substeps = 20;  ///< DEM steps per gas step
  /// true: eps_g at the faces from the particle volume deposited with the face stencils (the
  /// stencils the particles' -V dp/dy is interpolated with), so that the pressure force on
  /// particles and gas sums to the wall pressure force. Measured on the fluidised packed bed
  /// (300 particles, 1.25 U_mf): the particle momentum balance (dp + floor - lid - dP/dt)/weight
  /// closes to 0.997 instead of 0.985. false (default, the scenes' validated set-up): the mean of
  /// the two adjacent cells. Not yet the default: with it the small bed's fixed-bed dp moves
  /// from +0.8% to -5.6% of the Ergun sum taken at the (now face-deposited) voidage.
  bool face_voidage_from_faces = false;
};

/// The momentum exchanged along the gas axis [N s], cumulative, and per-step residuals.
struct ExchangeBooks {
  double particle_impulse = 0;    ///< drag impulse received by the particles
  double gas_impulse = 0;         ///< S_p V dt summed over cells and steps (received by the gas)
  double predicted_impulse = 0;   ///< f_p V dt the gas momentum used (predictor)
  double lateral_impulse_abs = 0; ///< |drag impulse| across the gas axis (no gas momentum there in 1D)
  double max_residual = 0;        ///< max over gas steps |gas + particle| / scale
  double last_residual = 0;
  double max_splitting = 0;       ///< max over steps |predicted - exchanged| / scale
  std::uint64_t gas_steps = 0;
  std::uint64_t clipped_cells = 0;  ///< cell-steps with eps_s above the gas's cap
};

template <class E>
class CfdDem {
 public:
  static constexpr int D = E::dim;
  static constexpr int up = D - 1;  ///< the gas axis (against gravity)

  CfdDem(E& engine, GasColumn& gas, DragLaw drag, CouplingOptions opt)
      : e_(engine), gas_(gas), grid_(gas.grid(up)), drag_(std::move(drag)), opt_(opt) {}

  ExchangeBooks books;
  double coupling_seconds = 0;  ///< process CPU time in deposition, gas, interpolation and particle forces
  // per-particle fields of the current gas step
  std::vector<double> phi_p, ug_p, dpdy_p, y_p, vol;
  std::vector<double> exchange;  ///< S_p at faces of the last step: force density on the gas [N m^-3]

  [[nodiscard]] double dt_gas() const noexcept { return opt_.substeps * e_.dt; }
  [[nodiscard]] const Grid<1>& grid() const noexcept { return grid_; }
  [[nodiscard]] const CouplingOptions& options() const noexcept { return opt_; }

  /// Hook the body force, build the first fields, initialise the engine (instead of e.init()).
  void init() {
    e_.body_force = [this](dem::Particles<D>& p, double) { return apply(p); };
    const std::size_t n = e_.p.size();
    jy_.assign(n, 0.0);
    last_.assign(n, 0.0);
    first_ = true;
    prepare();
    e_.init();
    first_ = false;
  }

  /// One gas step.
  void step() {
    prepare();
    for (int s = 0; s < opt_.substeps; ++s) e_.step();
    finish();
  }

 private:
  E& e_;
  GasColumn& gas_;
  Grid<1> grid_;
  DragLaw drag_;
  CouplingOptions opt_;
  std::vector<Stencil<1>> st_cell_, st_face_;  // voidage kernel at cells, exchange kernel at faces
  std::vector<double> jy_, last_;
  std::vector<double> work_, sauter_;
  bool first_ = true;
  bool prepared_once_ = false;

  /// Process CPU time [s] (wall time is meaningless on a shared machine; counts all threads).
  static double cpu_now() noexcept {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  }

  void prepare() {
    const double t0 = cpu_now();
    auto& p = e_.p;
    const std::size_t n = p.size();
    const auto& gs = gas_.setup();
    st_cell_.resize(n);
    st_face_.resize(n);
    vol.resize(n);
    phi_p.resize(n);
    ug_p.resize(n);
    dpdy_p.resize(n);
    y_p.resize(n);
    work_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<double, 1> y{p.x[std::size_t(up)][i]};
      stencil_into<1>(st_cell_[i], opt_.voidage(), grid_, GasColumn::cells_loc, y);
      stencil_into<1>(st_face_[i], opt_.kernel, grid_, GasColumn::faces_loc, y);
      vol[i] = dem::Particles<D>::measure(p.r[i]);
    }
    // 1. deposition
    deposit_density<1>(grid_, GasColumn::cells_loc, st_cell_, vol, gas_.eps_s);
    if (opt_.face_voidage_from_faces) deposit_density<1>(grid_, GasColumn::faces_loc, st_face_, vol, gas_.eps_s_face);
    else gas_.eps_s_face.clear();
    for (std::size_t i = 0; i < n; ++i) work_[i] = vol[i] * p.v[up][i];
    deposit_density<1>(grid_, GasColumn::faces_loc, st_face_, work_, gas_.q_s);
    for (std::size_t i = 0; i < n; ++i) work_[i] = vol[i] / (2 * p.r[i]);
    deposit_density<1>(grid_, GasColumn::cells_loc, st_cell_, work_, sauter_);
    // 2. continuity
    books.clipped_cells += std::uint64_t(gas_.update_flow());
    // 3. interpolation
    const double cap = gs.eps_s_cap;
    for (std::size_t i = 0; i < n; ++i) {
      const double es = st_cell_[i].interpolate(gas_.eps_s), sv = st_cell_[i].interpolate(sauter_);
      phi_p[i] = std::min(std::max(es, 1e-12), cap);
      y_p[i] = (sv > 0 && es > 0) ? 2 * p.r[i] * sv / es : 1.0;
      ug_p[i] = st_face_[i].interpolate(gas_.u_g);
    }
    // 4. predicted drag -> f_p -> dp/dy
    drag_.visit([&](const auto& law) {
      for (std::size_t i = 0; i < n; ++i) {
        const SlipVec s = slip(p, i);
        const double c = law(phi_p[i], gs.rho_g, gs.mu_g, 2 * p.r[i], s.mag, y_p[i]) / phi_p[i] * vol[i];
        work_[i] = c * s.v[up];
      }
    });
    deposit_density<1>(grid_, GasColumn::faces_loc, st_face_, work_, gas_.f_p);
    gas_.update_pressure(dt_gas());
    for (std::size_t i = 0; i < n; ++i) dpdy_p[i] = st_face_[i].interpolate(gas_.dpdy);
    prepared_once_ = true;
    coupling_seconds += cpu_now() - t0;
  }

  struct SlipVec {
    std::array<double, D> v;
    double mag;
  };
  /// u_g - v_a (gas velocity along the gas axis only) and its magnitude.
  SlipVec slip(const dem::Particles<D>& p, std::size_t i) const noexcept {
    SlipVec s{};
    double m2 = 0;
    for (int k = 0; k < D; ++k) {
      s.v[std::size_t(k)] = (k == up ? ug_p[i] : 0.0) - p.v[std::size_t(k)][i];
      m2 += s.v[std::size_t(k)] * s.v[std::size_t(k)];
    }
    s.mag = std::sqrt(m2);
    return s;
  }

  /// The body force of one force evaluation; returns its power [W].
  double apply(dem::Particles<D>& p) {
    const double t0 = cpu_now();
    const auto& gs = gas_.setup();
    const std::size_t n = p.size();
    const double w = first_ ? 0.5 * e_.dt : e_.dt;  // the init evaluation is kicked for dt/2 only
    double power = 0, lateral = 0;
    drag_.visit([&](const auto& law) {
      for (std::size_t i = 0; i < n; ++i) {
        const SlipVec s = slip(p, i);
        const double c = law(phi_p[i], gs.rho_g, gs.mu_g, 2 * p.r[i], s.mag, y_p[i]) / phi_p[i] * vol[i];
        for (int k = 0; k < D; ++k) {
          const double f = c * s.v[std::size_t(k)];
          p.f[std::size_t(k)][i] += f;
          power += f * p.v[std::size_t(k)][i];
          if (k != up) lateral += std::fabs(f) * w;
        }
        const double fp = -vol[i] * dpdy_p[i];
        p.f[up][i] += fp;
        power += fp * p.v[up][i];
        jy_[i] += c * s.v[up] * w;
        last_[i] = c * s.v[up];
      }
    });
    books.lateral_impulse_abs += lateral;
    coupling_seconds += cpu_now() - t0;
    return power;
  }

  void finish() {
    const double t0 = cpu_now();
    const std::size_t n = e_.p.size();
    const double half = 0.5 * e_.dt, dtg = dt_gas();
    double jp = 0, scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double j = jy_[i] - half * last_[i];  // the last evaluation's second half is the next step's
      work_[i] = -j / dtg;                         // force on the gas
      jp += j;
      scale += std::fabs(j);
      jy_[i] = half * last_[i];
    }
    deposit_density<1>(grid_, GasColumn::faces_loc, st_face_, work_, exchange);
    double jg = 0, pred = 0;
    for (std::size_t f = 0; f < exchange.size(); ++f) {
      const double v = grid_.volume(GasColumn::faces_loc, int(f));
      jg += exchange[f] * v * dtg;
      pred += gas_.f_p[f] * v * dtg;
    }
    books.particle_impulse += jp;
    books.gas_impulse += jg;
    books.predicted_impulse += pred;
    const double sc = scale > 0 ? scale : 1.0;
    books.last_residual = std::fabs(jg + jp) / sc;
    books.max_residual = std::max(books.max_residual, books.last_residual);
    books.max_splitting = std::max(books.max_splitting, std::fabs(pred - jp) / sc);
    ++books.gas_steps;
    coupling_seconds += cpu_now() - t0;
  }
};

}  // namespace ktgf::solver::coupling
