// A 1D vertical two-fluid column (finite volume, staggered): gas and solids continuity and
// momentum, optional granular-temperature transport, closed by a ClosureSet.
//
//   cells k = 0..N-1 (centres: alpha_s, theta, p), faces f = 0..N (u_g, u_s); x upward, gravity -g.
//   Incompressible phases: the total volume flux j = alpha_g u_g + alpha_s u_s equals the inlet
//   superficial gas velocity at every face, so in 1D the pressure gradient at a face follows from
//   the face's own 3x3 system (gas momentum, solids momentum, flux constraint): an exact
//   projection, with the drag fully implicit (dt is never limited by the relaxation time).
//   The solids-pressure gradient (kinetic + frictional) is made implicit in a solids fraction
//   correction (tridiagonal, GSL), so packed regions stay stable; alpha_s is advected with a
//   TVD (van Leer) upwind flux. Bottom: gas inlet, solids wall; top: gas outlet at p = 0,
//   solids wall. The theta equation (when on) is implicit in its sinks and conduction
//   (Picard-iterated), by backward Euler or BDF2, which keeps theta >= 0.
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

#include "ktgf/solver/tfm/closure_set.hpp"

namespace ktgf::solver::tfm {

enum class TimeScheme { backward_euler, bdf2 };

class Column;

/// Source terms of one step (manufactured solutions, imposed production). An empty vector is
/// no source; a filled one has one entry per cell (N) or per face (N + 1).
///   solids_volume   [s^-1]    per cell, added to d alpha_s/dt + d(alpha_s u_s)/dx (the gas
///                             fraction receives the opposite, so the volume flux j is unchanged)
///   gas_momentum    [N m^-3]  per face, added to the right side of the gas momentum equation
///   solids_momentum [N m^-3]  per face, added to the right side of the solids momentum equation
///   granular_energy [W m^-3]  per cell, added to the right side of the theta equation
struct ColumnSources {
  std::vector<double> solids_volume, gas_momentum, solids_momentum, granular_energy;
};

/// Called once per step, before the step, with the column at the old level and the time of the
/// new level t_new = t_n + dt (backward Euler and BDF2 evaluate their sources there); it fills
/// `out` (kept between steps, so a hook may leave unchanged vectors alone). Absent (empty
/// std::function): one branch per step, no per-cell cost.
using SourceHook = std::function<void(const Column& column, double t_new, double dt, ColumnSources& out)>;

struct ColumnSetup {
  int cells = 100;               ///< number of cells [1]
  double height = 1.0;           ///< column height [m]
  double rho_g = 1.2;            ///< gas density [kg m^-3]
  double mu_g = 1.8e-5;          ///< gas viscosity [Pa s]
  double rho_s = 2500.0;         ///< particle density [kg m^-3]
  double d_p = 5e-4;             ///< particle diameter [m]
  double e = 0.9;                ///< restitution [1]
  double alpha_max = 0.63;       ///< maximum packing [1]
  double alpha_min_friction = 0.5;  ///< onset of frictional pressure [1]
  double u_inlet = 0.0;          ///< superficial gas velocity at the bottom [m s^-1] (0: closed)
  double g = 9.80665;            ///< gravity [m s^-2]
  double cfl = 0.4;              ///< Courant number on the advection of both phases [1]
  double dt_max = 1e-3;          ///< largest step [s]
  double alpha_floor = 1e-10;    ///< smallest alpha_s used in face coefficients [1]
  bool theta_equation = false;   ///< transport theta; otherwise theta stays at its initial field
  bool momentum = true;          ///< solve the momentum/continuity system (off: 0D theta only)
  TimeScheme scheme = TimeScheme::backward_euler;  ///< of the theta equation and the momentum terms
  ClosureSet closures{};
  SourceHook sources{};          ///< optional per-step source terms (see ColumnSources)
};

struct ColumnDiagnostics {
  double solids_mass = 0;        ///< rho_s sum alpha_s dx [kg m^-2]
  double gas_mass = 0;           ///< rho_g sum alpha_g dx [kg m^-2]
  double pressure_drop = 0;      ///< p(bottom cell) - p(top cell) [Pa]
  double bed_height = 0;         ///< height where alpha_s falls below half its maximum [m]
  double min_alpha = 0, max_alpha = 0;
  int theta_iterations = 0;      ///< Picard iterations of the last theta solve
};

class Column {
 public:
  explicit Column(ColumnSetup setup);

  /// Initial solids fraction per cell and uniform granular temperature [m^2 s^-2].
  void initialise(const std::vector<double>& alpha_s, double theta);
  /// Initial fields: alpha_s and theta per cell, u_s per face (N + 1, zero at the walls); u_g
  /// per face follows from the flux constraint alpha_g u_g + alpha_s u_s = u_inlet.
  void initialise(const std::vector<double>& alpha_s, const std::vector<double>& theta,
                  const std::vector<double>& u_s);

  /// Advance by one step of at most `dt_limit` seconds; returns the step taken [s].
  double step(double dt_limit);
  /// Advance to time t_end [s].
  void run_until(double t_end);
  /// The step the next call to step(dt_limit) would take from the current state [s] (CFL bound,
  /// dt_max and dt_limit).
  [[nodiscard]] double stable_dt(double dt_limit) const;

  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] std::size_t steps() const { return steps_; }
  [[nodiscard]] const ColumnSetup& setup() const { return s_; }
  [[nodiscard]] double dx() const { return dx_; }
  [[nodiscard]] const std::vector<double>& alpha_s() const { return alpha_; }
  [[nodiscard]] const std::vector<double>& theta() const { return theta_; }
  [[nodiscard]] const std::vector<double>& pressure() const { return p_; }
  [[nodiscard]] const std::vector<double>& u_s() const { return us_; }
  [[nodiscard]] const std::vector<double>& u_g() const { return ug_; }
  [[nodiscard]] ColumnDiagnostics diagnostics() const;
  /// Interface heights [m]: the highest face where alpha_s crosses `level` going up.
  [[nodiscard]] double interface_height(double level) const;
  /// Height below which alpha_s >= `level` continuously from the bottom [m].
  [[nodiscard]] double sediment_height(double level) const;

 private:
  struct Bdf {
    double c0, c1, c2;
  };
  Bdf bdf_coefficients(double dt) const;
  void momentum_step(double dt);
  void theta_step(double dt, const std::vector<double>& alpha_n, const std::vector<double>& theta_n);

  ColumnSetup s_;
  double dx_;
  double time_ = 0;
  std::size_t steps_ = 0;
  std::vector<double> alpha_, alpha_prev_, theta_, theta_prev_, p_;
  std::vector<double> us_, ug_, us_prev_, ug_prev_;
  std::vector<double> fs_;  ///< solids volume flux of the last momentum step per face [m s^-1] (continuity's)
  bool have_prev_ = false;
  double dt_prev_ = 0;
  int last_theta_iterations_ = 0;
  ColumnSources src_;
};

}  // namespace ktgf::solver::tfm
