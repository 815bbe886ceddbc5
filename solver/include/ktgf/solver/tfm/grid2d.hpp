// A 2D two-fluid bed on a Cartesian staggered (MAC) grid: finite-volume gas and solids continuity
// and momentum, algebraic (local-equilibrium) granular temperature, closed by the catalogue.
//
//   cells (i, j), i = 0..nx-1 across (x), j = 0..ny-1 up (y), gravity -g in y. Cell centres hold
//   alpha_s, theta, p; x-faces (i = 0..nx, j) hold u_g, u_s; y-faces (i, j = 0..ny) hold v_g, v_s.
//
// One step (backward Euler in the momentum inertia; explicit, frozen-upwind-direction fluxes):
//   1. closures per cell (visited once per slot, outside the loops): solids pressure P (kinetic +
//      frictional) and G = dP/dalpha_s (dual number), shear viscosity (kinetic theory + frictional),
//      drag beta at the cell slip (face beta = mean of its two cells).
//   2. face predictor of both phases: inertia, explicit upwind convection (u . grad u; the solids'
//      flux form explicit conservative with the predicted control-volume mass, solids_flux_explicit),
//      viscous Laplacian div(mu grad u) with its diagonal implicit and the neighbours explicit
//      (stable for any viscosity) plus, with solids_flux_convection, the lag correction
//      D (u^n - u^{n-1}) that makes its domain sum telescope (grid2d_momentum.cpp), or for the solids
//      the neighbours implicit too (solids_viscous_implicit: one 5-point solve per face grid,
//      grid2d_facesolve.cpp, and the projection incremental on the extrapolated pressure), with
//      closures.bulk_viscosity the solids normal stress lambda_s div u_s (grid2d_momentum.cpp), gravity,
//      explicit grad P; the drag implicit by partial elimination (2x2 per face), which leaves
//      u_g = u_g* - C_g dp/dn, u_s = u_s* - C_s dp/dn.
//   3. projection on the mixture volume flux F = alpha_g' u_g + alpha_s' u_s (alpha' the TVD
//      van Leer face fractions, upwind of the previous velocities): div F = 0 gives a symmetric
//      positive-definite pressure equation with variable coefficients, solved by MIC(0)-PCG
//      (warm-started). Bottom: gas inlet flux U, solids wall; top: p = 0 on the face (gas outlet),
//      solids wall; sides: walls.
//   4. solids fraction correction (implicit grad(G dalpha), as in the 1D column): at each face the
//      mixture flux is held fixed, u_s changes by -c_f grad(G dalpha) and u_g compensates; the
//      system (I + L G) dalpha = r (L the weighted Laplacian) is solved as the SPD system
//      (I + G^1/2 L G^1/2) z = G^1/2 r, dalpha = r - L G^1/2 z, by the same PCG.
//   5. packing limit (packing_limiter, grid2d_packing.cpp): where a cell would end above alpha_max,
//      its inflowing solids face fluxes are scaled down to fill it to alpha_max (the donors keep the
//      rest, the gas takes the difference at fixed mixture flux); no cell above it: untouched. The
//      mirror image bounds alpha_s >= 0 (positivity_limiter); BDF2 limits its total transfers, history incl.
//   6. alpha_s += dalpha (conservative: the face fluxes alpha_s' u_s telescope); theta from the
//      local balance of production and dissipation ("algebraic"), or from its transport equation
//      ("transport", theta_transport() below).
//
// Granular temperature transport (theta_mode = transport), per cell, after the step's continuity:
//   (3/2) rho_s [D_t(alpha_s theta) + div(m theta')] = mu_s Sigma + lambda_s (div u_s)^2 - p_s div u_s
//                                                       + div(kappa grad theta)
//                                                       - gamma_s + phi_gs + S
//   D_t the BE/BDF2 derivative (the continuity uses the same, so a uniform theta stays uniform),
//   m = alpha_s' u_s the solids volume flux of the step, theta' its van Leer face value (explicit);
//   Sigma = 2 D':D' (2D field, 3D deviator); p_s = pi1 theta (kinetic pressure, linear in theta);
//   -p_s div u_s implicit where div u_s > 0 (a sink), lagged where < 0 (a source); gamma_s and
//   phi_gs linearised about the iterate (Newton where convex: sink max(f', f/theta), source
//   sink theta* - f >= 0); conduction implicit with face kappa = mean of the cells' (PCG5 on the
//   SPD M-matrix), the walls adiabatic (or the Johnson-Jackson energy flux); a few Picard passes
//   on the lagged coefficients. The right side is clipped at 0 before the solve, so theta >= 0.
//   lambda_s (div u_s)^2 only with closures.bulk_viscosity (lagged like mu_s Sigma, at the iterate);
//   the frictional pressure is not in the energy balance (as MFiX's default).
#pragma once
#include <cstddef>
#include <functional>
#include <limits>
#include <variant>
#include <vector>

#include "ktgf/bulk_viscosity/garzo_dufty.hpp"
#include "ktgf/bulk_viscosity/lun.hpp"
#include "ktgf/conductivity/gidaspow.hpp"
#include "ktgf/conductivity/lun.hpp"
#include "ktgf/conductivity/syamlal_obrien.hpp"
#include "ktgf/fluctuation_exchange/gidaspow_beta_slip.hpp"
#include "ktgf/fluctuation_exchange/gidaspow_j2.hpp"
#include "ktgf/fluctuation_exchange/koch_sangani.hpp"
#include "ktgf/fluctuation_exchange/viscous_damping.hpp"
#include "ktgf/frictional/johnson_jackson.hpp"
#include "ktgf/frictional/schaeffer.hpp"
#include "ktgf/shear_viscosity/collisional.hpp"
#include "ktgf/shear_viscosity/gidaspow.hpp"
#include "ktgf/shear_viscosity/lun.hpp"
#include "ktgf/solver/tfm/closure_set.hpp"
#include "ktgf/solver/tfm/multigrid.hpp"
#include "ktgf/solver/tfm/column.hpp"  // TimeScheme
#include "ktgf/wall/johnson_jackson.hpp"

namespace ktgf::solver::tfm {

using ShearViscosityModel =
    std::variant<None, shear_viscosity::Gidaspow, shear_viscosity::Collisional, shear_viscosity::Lun>;
/// Solids bulk viscosity lambda_s: the coefficient of tr(D) I in the solids stress (no alpha_s factor).
/// Garzo-Dufty with its paper form (mfix_gas_switch = 0; the cell's drag is not passed). The GTSH
/// variant (bulk_viscosity/gtsh) reads the slip and mu_g and is not offered (as for the shear viscosity).
using BulkViscosityModel = std::variant<None, bulk_viscosity::Lun, bulk_viscosity::GarzoDufty>;
using ConductivityModel =
    std::variant<None, conductivity::Gidaspow, conductivity::Lun, conductivity::SyamlalOBrien>;
using ExchangeModel = std::variant<None, fluctuation_exchange::ViscousDamping, fluctuation_exchange::GidaspowJ2,
                                   fluctuation_exchange::KochSangani, fluctuation_exchange::GidaspowBetaSlip,
                                   fluctuation_exchange::VanWachemJs>;
using FrictionViscosityModel =
    std::variant<None, frictional::JohnsonJacksonViscosity, frictional::SchaefferViscosity>;

/// Closures of the 2D bed: the 1D column's set plus the viscosities.
struct ClosureSet2D {
  ClosureSet base{};
  ShearViscosityModel shear_viscosity{shear_viscosity::Gidaspow{}};
  FrictionViscosityModel friction_viscosity{frictional::JohnsonJacksonViscosity{}};
  ConductivityModel conductivity{conductivity::Gidaspow{}};           ///< theta transport only
  ExchangeModel exchange{fluctuation_exchange::ViscousDamping{}};     ///< theta transport only
  /// Solids bulk viscosity (None: no lambda_s tr(D) I in the solids stress, the former model).
  BulkViscosityModel bulk_viscosity{None{}};
};

/// Granular temperature: local equilibrium (algebraic) or its transport equation.
enum class ThetaMode { algebraic, transport };

/// How a step solves its (nonlinear) theta transport equation (grid2d_theta.cpp):
///   converged   Picard passes on the lagged coefficients until the max change is within theta_tol
///               (at most theta_max_iter), each conduction solve to a relative residual of 1e-12;
///   linearised  a fixed number theta_passes of those passes (1: one linear solve per step, the
///               sinks Newton-linearised about the start value, as twoPhaseEulerFoam solves its
///               Theta equation once per outer corrector), no convergence test. The start value is
///               theta^n (backward Euler) or the extrapolation max(2 theta^n - theta^(n-1), 0) (BDF2),
///               so the lagging error of a pass is O(dt^2) (BE) / O(dt^3) (BDF2) per step: the
///               schemes keep their orders (1, 2).
enum class ThetaIteration { converged, linearised };

class Grid2D;

/// Source terms of one step (manufactured solutions). Empty vector = no source; a filled one has one
/// entry per cell (nx ny) or per x-face ((nx+1) ny) / y-face (nx (ny+1)).
///   granular_energy [W m^-3]  per cell, added to the right side of the theta equation
///   gas_x, solids_x [N m^-3]  per x-face, added to the right sides of the x-momentum equations
///   gas_y, solids_y [N m^-3]  per y-face, added to the right sides of the y-momentum equations
///   solids_volume   [s^-1]    per cell, added to D_t alpha_s + div(alpha_s u_s) (the gas fraction
///                             receives the opposite, the mixture flux is unchanged)
struct Grid2DSources {
  std::vector<double> granular_energy, gas_x, solids_x, gas_y, solids_y, solids_volume;
};

/// Called once per step before it, with the grid at the old level, t_new = t_n + dt; fills `out`
/// (kept between steps). Absent: one branch per step.
using Grid2DSourceHook = std::function<void(const Grid2D& grid, double t_new, double dt, Grid2DSources& out)>;

struct Grid2DSetup {
  int nx = 30, ny = 200;            ///< cells across and up [1]
  double width = 0.15;              ///< [m]
  double height = 1.0;              ///< [m]
  double rho_g = 1.16;              ///< gas density [kg m^-3]
  double mu_g = 1.84e-5;            ///< gas viscosity [Pa s]
  double rho_s = 2500.0;            ///< particle density [kg m^-3]
  double d_p = 3e-4;                ///< particle diameter [m]
  double e = 0.8;                   ///< restitution [1]
  double alpha_max = 0.62;          ///< maximum packing [1]
  double alpha_min_friction = 0.5;  ///< onset of the frictional stress [1]
  double phi_friction = 0.4974;     ///< internal friction angle [rad] (28.5 deg)
  /// OpenFOAM compatibility: the radial distribution g0 evaluated at min(alpha_s, g0_alpha_limit) [1] in
  /// every kinetic-theory term (solids pressure and its slope - dg0/dalpha_s = 0 above the limit -,
  /// shear and bulk viscosity, conductivity, dissipation, exchange, Johnson-Jackson walls), as
  /// OpenFOAM's SinclairJackson g0 = 1/(1 - cbrt(min(alpha, alphaMinFriction)/alphaMax)) (its
  /// fluidisedBed tutorial: 0.5, g0 <= 14.5).
  /// Default +inf: no cap beyond alpha_max - 1e-6 (the physics default).
  double g0_alpha_limit = std::numeric_limits<double>::infinity();
  /// OpenFOAM compatibility: the solids-pressure face force as -p_s'(alpha)_f (alpha_N - alpha_P) / h,
  /// p_s'_f the mean of the two cells' slopes (twoPhaseEulerFoam's pPrimef snGrad(alpha)), instead of
  /// the face difference -(p_s,N - p_s,P) / h. Not conservative: over a jump in alpha_s the mean slope
  /// of a convex p_s overestimates the jump of p_s, so the force does not telescope and carries part of
  /// the bed weight by itself (benchmarks/openfoam/particle_pressure_budget.py). false: the difference.
  bool solids_pressure_slope_form = false;
  /// The solids shear stress as the divergence of the full Newtonian stress,
  /// div(mu_s (grad u + grad u^T - 2/3 div u I)) (true, the default since issue 5's comparison), or its
  /// Laplacian form div(mu_s grad u) (false: the former default, bit-identical to it). The difference, div(mu_s grad u^T) - 2/3 grad(mu_s div u),
  /// vanishes only for a uniform mu_s and a solenoidal u_s; in a bubbling bed mu_s jumps by orders of
  /// magnitude between emulsion and bubbles. The full form is the one whose mean-flow dissipation is
  /// the theta production 2 mu_s D':D' (which the theta equation already uses), and twoPhaseEulerFoam's
  /// (kineticTheoryModel::divDevRhoReff: laplacian(rho nut, U) + div(rho nut dev2(T(grad U)))).
  /// Discretisation: the normal part mu_s/3 joins the Laplacian's normal coefficients (as lambda_s
  /// does); the cross parts -2/3 d/dx(mu dv/dy) + d/dy(mu_c dv/dx) (x-faces; y-faces swapped) are
  /// explicit at the old level, cell and corner stresses differenced across the face (telescoping;
  /// u_s = 0 along a wall: no extra wall shear). The cross coupling C is symmetric with the same cell and
  /// corner viscosities as the implicit part A, and -(A + C), -(A - C) >= 0 (per corner
  /// |2 u_y v_x| <= u_y^2 + v_x^2; per cell |2 k u_x v_y| <= |k| (u_x^2 + v_y^2), k = lambda_s - 2/3 mu_s).
  /// - solids_viscous_implicit (A implicit): (M - dt A) u' = (M + dt C) u is then stable for any dt
  ///   (its generalised eigenvalues lie in [-1, 1]).
  /// - lagged neighbours (only A's diagonal D implicit): not so; the checkerboard mode of the explicit
  ///   neighbours plus C grows (measured: a 10 x 40 box, h = 5 mm, u_in 0.3 m/s, |v_s| > 10 m/s at step
  ///   72). Each face therefore gets the pseudo-mass S (u^n - u^{n+1}), S half the sum over the unknown
  ///   neighbours of |cross coefficient| (bulk, -2/3 mu_s and corner shear per neighbour): with it
  ///   2 (D + S) + L is diagonally dominant (Gershgorin), so the generalised eigenvalues again lie in
  ///   [-1, 1]; S is ~0.14 D for a uniform mu_s. The flux form's lag correction takes S with D.
  /// Verified by the manufactured solution (tfm_mms_2d_full, solids_stress = full: first order; with
  /// the Laplacian-form sources the orders fall to 0.3-0.5), the budget's telescoping, and the box.
  /// Why the default: on the OpenFOAM-form bubbling bed (30 x 200) the Laplacian form circulates in
  /// two cells per half (solids descending at the walls and in the centre, dense walls +10.5 %);
  /// the full form, like OpenFOAM, in one (descending at the walls, rising in the centre).
  bool solids_full_stress = true;
  double u_inlet = 0.0;             ///< superficial gas velocity through the bottom [m s^-1]
  double g = 9.80665;               ///< gravity [m s^-2]
  double cfl = 0.3;                 ///< Courant number of both phases [1]
  double dt_max = 5e-4;             ///< largest step [s]
  double alpha_floor = 1e-8;        ///< smallest alpha_s in face coefficients [1]
  double theta_max = 1.0;           ///< cap of the algebraic theta (dilute cells) [m^2 s^-2]
  bool gas_no_slip = true;          ///< gas wall condition on the side walls (else free slip)
  bool solids_no_slip = false;      ///< solids wall condition on the side walls (else free slip)
  /// Johnson-Jackson partial slip of the solids on the side walls (overrides solids_no_slip): wall
  /// shear tau_w = wall/johnson_jackson_shear_stress (implicit in the wall face's u_s) and, with theta
  /// transport, the wall energy flux wall/johnson_jackson_energy_flux into the wall cells.
  bool solids_johnson_jackson = false;
  double specularity = 0.5;         ///< specularity coefficient phi' of the JJ walls [1]
  double e_wall = 0.9;              ///< particle-wall restitution of the JJ walls [1]
  /// x-periodic (off: side walls): the faces i = 0 and i = nx are one face, every stencil, the TVD
  /// fluxes, the conduction and both pressure solvers wrap around in x.
  bool periodic_x = false;
  /// Tangential walls at the bottom and top (off: zero normal gradient of the x-velocities there, the
  /// inlet/outlet bed). On: the x-velocities of both phases meet walls moving in x at u_wall_bottom /
  /// u_wall_top: the gas no-slip (gas_no_slip) or free slip, the solids no-slip (solids_no_slip),
  /// Johnson-Jackson partial slip (solids_johnson_jackson; slip relative to the moving wall, and with
  /// theta transport its energy flux into the wall cells) or free slip. The normal velocities stay as
  /// they are: bottom closed for the solids (gas inlet u_inlet, 0 for a closed box), top the gas
  /// outlet (p = 0) and a wall for the solids.
  bool moving_walls = false;
  double u_wall_bottom = 0.0;       ///< x-velocity of the bottom wall (moving_walls) [m s^-1]
  double u_wall_top = 0.0;          ///< x-velocity of the top wall (moving_walls) [m s^-1]
  /// Interphase drag (false: beta = 0, the phases uncoupled; verification scenes such as granular
  /// Couette flow, whose reference is gas-free).
  bool drag = true;
  bool viscous = true;              ///< gas and solids viscous stresses
  bool convection = true;           ///< momentum convection of both phases
  /// Solids convection upwind in the continuity's solids fluxes (true; conservative: the domain sum
  /// telescopes, and momentum enters a face only with solids that move) or the plain alpha_s u.grad u
  /// (false; not conservative: +2.7 % of the weight in the bubbling bed's momentum budget). See
  /// grid2d_momentum.cpp. The scene tfm_bubbling_bed defaults to the flux form.
  bool solids_flux_convection = false;
  /// Time treatment of the flux-form solids convection (with solids_flux_convection): explicit
  /// conservative upwind with the predicted control-volume mass (true: consistent at any fixed
  /// Courant number; a face whose outflow exceeds its mass in one step falls back to the other form)
  /// or implicit in the face's own velocity and explicit in the upstream ones (false, the former
  /// form: a pseudo-inertia sigma = Q dt / (alpha_s d) of the order of the Courant number, so an
  /// unsteady run at fixed Courant does not converge). See grid2d_momentum.cpp.
  bool solids_flux_explicit = true;
  /// Flux-form solids convection with backward Euler: the old-level solids momentum of a face is the
  /// one the previous step conserved, M_pred^n u^n (M_pred = M + dt (in - out), the control volume's
  /// predicted mass, from the fluxes of the step's start velocities), instead of M(alpha_s^n) u^n
  /// (false). The continuity moves the mass with the step's end velocities, so the two masses differ
  /// by dt div(alpha' (u^{n+1} - u^n)) and without it that one-step lag is a momentum source,
  /// d(momentum)/dt - inertia in MomentumBudget2D: -0.21 % of the weight in tfm_bubbling_bed_openfoam
  /// (1-2 s; -0.12 % with dt_max halved, first order in dt), -0.19 % in tfm_bubbling_bed (1.5-2 s).
  /// With it the carried momentum telescopes in time: -0.002 % / -0.0005 %, dp / weight 0.9868 ->
  /// 0.9920 and 0.9826 -> 0.9778 (both within their batch-means errors, 1.5 % / 0.5 %). Only where
  /// alpha_s >= 0.01 and M_pred / M in [1/2, 2] (else M); ignored with BDF2. Off by default.
  bool solids_carried_mass = false;
  /// Solids viscous Laplacian div(mu_s grad u_s) fully implicit (true: one symmetric 5-point solve of
  /// the solids velocities per face grid with the drag elimination folded in, and an incremental
  /// projection: the predictor carries the old pressure gradient, the correction the increment) or
  /// own coefficient implicit and the neighbours explicit (false, the former form: a pseudo-mass
  /// D dt per face, D the sum of the neighbour coefficients, with the lag correction of the flux
  /// form). See grid2d_momentum.cpp and grid2d_facesolve.cpp. The gas viscous term stays lagged.
  bool solids_viscous_implicit = false;
  /// Packing limit of the continuity (issue 5; grid2d_packing.cpp): where a cell would end a step
  /// above alpha_max, its inflowing solids face fluxes are scaled down so that it ends at alpha_max
  /// (the donors keep the rest: conservative; MULES with psi_max = alpha_max, as twoPhaseEulerFoam
  /// bounds its phase fraction by alphaMax), the gas velocity of a limited face compensating at fixed
  /// mixture flux. A step in which no cell would exceed alpha_max is untouched. false: unbounded (the
  /// former continuity; alpha_s may exceed alpha_max where the solids-pressure slope is finite there,
  /// e.g. Johnson-Jackson with alpha_delta_min > 0).
  bool packing_limiter = true;
  /// With packing_limiter, also the lower bound alpha_s >= 0 (issue 5): where a cell would end below 0,
  /// its outflowing solids transfers are scaled down (the same MULES sweeps; grid2d_packing.cpp). Under
  /// BDF2 both bounds act on the step's total face transfers, history included (see there). false:
  /// only alpha_s <= alpha_max (a step's cells may end slightly below 0, e.g. -4e-9 measured).
  bool positivity_limiter = true;
  double pressure_tol = 1e-10;      ///< PCG: relative residual of the pressure equation [1]
  PressureSolver pressure_solver = PressureSolver::multigrid;  ///< pressure + correction: MG-PCG or MIC(0)-PCG
  ThetaMode theta_mode = ThetaMode::algebraic;  ///< granular temperature: algebraic or transport
  TimeScheme scheme = TimeScheme::backward_euler;  ///< inertia, continuity and theta: BE or BDF2
  /// theta transport: Picard stop on the max relative change [1]. 1e-6: 6 passes per step in the
  /// bubbling bed (1e-8: 8, 1e-4: 4); the verification tests use 1e-13.
  double theta_tol = 1e-6;
  int theta_max_iter = 20;          ///< theta transport: Picard passes per step [1]
  ThetaIteration theta_iteration = ThetaIteration::converged;  ///< theta transport: see ThetaIteration
  int theta_passes = 1;             ///< theta_iteration = linearised: passes per step (>= 1) [1]
  /// theta_iteration = linearised: relative residual of each pass's conduction solve (PCG,
  /// warm-started from the iterate) [1]; a single pass needs only to stay below its own lagging
  /// error (the bubbling scene uses 1e-6). The converged passes force their own tolerance (1e-4 of
  /// the previous pass's change, at most 1e-6, at least 1e-12), so that theta_tol keeps its meaning.
  double theta_solve_tol = 1e-12;
  ClosureSet2D closures{};
  Grid2DSourceHook sources{};       ///< optional per-step sources (see Grid2DSources)
};

struct Grid2DDiagnostics {
  double solids_mass = 0;      ///< rho_s sum alpha_s V per unit depth [kg m^-1]
  double min_alpha = 0, max_alpha = 0;
  double max_divergence = 0;   ///< max |div F| dt over cells (projection residual, volume fraction) [1]
  double mean_theta = 0;       ///< solids-mass weighted mean theta [m^2 s^-2]
  double max_speed = 0;        ///< largest face speed: gas, and solids next to cells holding solids [m s^-1]
  int pressure_iterations = 0, correction_iterations = 0;  ///< PCG iterations of the last step
  int theta_iterations = 0;    ///< Picard passes of the last theta transport solve
  int theta_linear_iterations = 0;  ///< conduction-solve (PCG) iterations of the last step, all passes
  int viscous_iterations = 0;  ///< PCG iterations of the last step's implicit solids viscous solves
  int packing_limited_faces = 0;  ///< solids face fluxes the packing limit scaled down in the last step
};

/// Vertical momentum budget of the mixture (gas + solids) over the control volumes of the internal
/// y-faces (j = 1..ny-1: from the centres of the bottom row to those of the top row), per unit depth
/// [N m^-1], each term as the step discretises it, summed over the faces (force on the mixture, > 0
/// upward). gas_pressure = -sum (p_t - p_b) dx = width x (bottom-row minus top-row mean pressure);
/// weight = -sum (rho_g alpha_g' + rho_s alpha_s') g V (alpha_s' the face mean); solids_pressure =
/// -sum (P_t - P_b) dx; convection and viscous the two phases' terms at the step's new velocities;
/// inertia = sum rho alpha' D_t v V (the discrete time-derivative term of both phases); with the
/// flux-form solids convection (solids_flux_convection) the solids part is the change of the control
/// volume's momentum with the mass the step predicts, (M^{n+1} v^{n+1} - M^n v^n) / dt (BE; M^{n+1} =
/// M^n + dt (in - out) of the convection's fluxes), and convection_solids the sum of the face fluxes
/// alone, which telescopes (the mass change (in - out) v^{n+1} is not a flux: booked with the
/// convection, as before, its domain sum was -1.6 % of the weight in the no-slip OpenFOAM-form bed,
/// -sum v dM/dt of the unsteady bed, not a boundary flux); drag cancels between the phases. correction = inertia - (all the forces): what the solids-fraction correction
/// (the implicit solids-pressure increment, at fixed mixture flux) adds; momentum = sum (rho_g alpha_g'
/// v_g + rho_s alpha_s' v_s) V at the end of the step [kg s^-1]. viscous_solids_bottom / _top: the
/// part of viscous_solids through the bottom / top boundary of the control volumes (the solids normal
/// viscous stress at the bottom / top row centres, the taps); the rest is the side walls' shear.
/// With closures.bulk_viscosity, viscous_solids holds the bulk stress too (d/dy (lambda_s div u_s), as
/// the step discretises it) and the taps its normal stress lambda_s div u_s at the row centres.
/// convection_solids_bottom / _top: the solids momentum flux the flux-form convection
/// (solids_flux_convection) carries through the bottom / top boundary of the control volumes (the
/// bottom / top row centres; > 0 upward momentum entering): its domain sum convection_solids
/// telescopes to their sum (to round-off; also along a wall, which the fluxes do not cross).
/// Grid2D keeps the last step's terms and their time integrals since initialise() (integral: each term
/// times dt; momentum: the value at the end).
struct MomentumBudget2D {
  double gas_pressure = 0, weight = 0, solids_pressure = 0, convection_gas = 0, convection_solids = 0,
         viscous_gas = 0, viscous_solids = 0, inertia = 0, correction = 0, momentum = 0,
         viscous_solids_bottom = 0, viscous_solids_top = 0, convection_solids_bottom = 0,
         convection_solids_top = 0;
  /// solids_full_stress: the explicit cross parts it adds to viscous_solids (the mu_s/3 normal part
  /// goes with the Laplacian's), and their flux through the bottom and top rows (part of
  /// viscous_solids_bottom + _top); equal to round-off (they telescope; the side walls add nothing). 0 when off.
  double full_stress_solids = 0, full_stress_solids_ends = 0;
};

/// The horizontal solids momentum convection of the last step (solids_flux_convection; else zeros)
/// per unit depth [N m^-1]: `domain` the sum of the flux-form convective force over the internal
/// x-faces (as MomentumBudget2D books convection_solids), `sides` the momentum flux through the
/// boundary of their control volumes (the centres of the first and last cell columns; 0 with
/// periodic_x). A conservative form has domain == sides to round-off.
struct SolidsConvectionX2D {
  double domain = 0, sides = 0;
};

/// Symmetric 5-point operator on an nx x ny grid: diag[c], east[c] couples c and c+1, north[c]
/// couples c and c+nx (the coupling enters with a minus sign: (A x)_c = diag x_c - east x_e - ...).
struct Stencil5 {
  int nx = 0, ny = 0;
  std::vector<double> diag, east, north;
  /// x-periodic: east[c] of the last cell of a row couples it with the row's first cell.
  bool periodic_x = false;
  void resize(int nx_, int ny_);
  void apply(const std::vector<double>& x, std::vector<double>& y) const;
};

/// Preconditioned CG with modified incomplete Cholesky MIC(0) (Gustafsson); x is the warm start.
/// Stops at ||r|| <= tol ||b||_scale (scale: ||b||, or `abs_floor` if larger). Returns iterations.
class Pcg5 {
 public:
  int solve(const Stencil5& a, const std::vector<double>& b, std::vector<double>& x, double tol,
            int max_iter = 2000, double abs_floor = 0.0);
  double last_residual = 0;

 private:
  void factor(const Stencil5& a);
  void precondition(const Stencil5& a, const std::vector<double>& r, std::vector<double>& z);
  std::vector<double> inv_, ew_, nw_, r_, z_, p_, q_, ap_;
};

class Grid2D {
 public:
  explicit Grid2D(Grid2DSetup setup);

  /// Initial solids fraction per cell (index i + nx j), uniform theta [m^2 s^-2]; velocities at rest
  /// except the inlet gas flux; hydrostatic mixture pressure.
  void initialise(const std::vector<double>& alpha_s, double theta);
  /// Initial fields per cell (alpha_s, theta) and per face (solids and gas velocities; sizes as
  /// u_s()/v_s()); the wall faces are set to zero.
  void initialise(const std::vector<double>& alpha_s, const std::vector<double>& theta,
                  const std::vector<double>& u_s, const std::vector<double>& v_s, const std::vector<double>& u_g,
                  const std::vector<double>& v_g);

  /// Advance by one step of at most dt_limit [s]; returns the step taken.
  double step(double dt_limit);
  void run_until(double t_end);

  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] std::size_t steps() const { return steps_; }
  [[nodiscard]] const Grid2DSetup& setup() const { return s_; }
  [[nodiscard]] int nx() const { return s_.nx; }
  [[nodiscard]] int ny() const { return s_.ny; }
  [[nodiscard]] double dx() const { return dx_; }
  [[nodiscard]] double dy() const { return dy_; }
  [[nodiscard]] std::size_t cell(int i, int j) const { return std::size_t(i + s_.nx * j); }
  [[nodiscard]] const std::vector<double>& alpha_s() const { return alpha_; }
  [[nodiscard]] const std::vector<double>& theta() const { return theta_; }
  [[nodiscard]] const std::vector<double>& pressure() const { return p_; }
  /// x-face velocities, index i + (nx+1) j; y-face velocities, index i + nx j.
  [[nodiscard]] const std::vector<double>& u_g() const { return ug_; }
  [[nodiscard]] const std::vector<double>& u_s() const { return us_; }
  [[nodiscard]] const std::vector<double>& v_g() const { return vg_; }
  [[nodiscard]] const std::vector<double>& v_s() const { return vs_; }
  [[nodiscard]] Grid2DDiagnostics diagnostics() const;
  /// Mixture vertical momentum budget of the last step, and its time integral since initialise().
  [[nodiscard]] const MomentumBudget2D& momentum_budget() const { return budget_; }
  [[nodiscard]] const MomentumBudget2D& momentum_budget_integral() const { return budget_int_; }
  /// Horizontal solids convection of the last step and its boundary flux (SolidsConvectionX2D).
  [[nodiscard]] const SolidsConvectionX2D& solids_convection_x() const { return conv_x_; }
  /// Width-averaged pressure of cell row j [Pa].
  [[nodiscard]] double row_pressure(int j) const;
  /// Width-averaged solids fraction of row j [1].
  [[nodiscard]] double row_alpha(int j) const;
  /// Bed height: the highest y where the width-averaged alpha_s crosses `level` going up [m].
  [[nodiscard]] double bed_height(double level) const;
  /// Row-averaged shear stress tau_xy of the solids (solids = true) or the gas at the horizontal
  /// faces j = 0..ny (0 and ny: the bottom and top walls, with moving_walls), exactly as the last
  /// momentum step discretises the x-momentum flux (the step's viscosities, the new velocities) [Pa].
  /// Without moving_walls the wall entries are 0. At a steady x-uniform state (drag off) every entry
  /// of the solids profile is the same: the x-momentum balance.
  [[nodiscard]] std::vector<double> shear_stress_profile(bool solids) const;
  /// The last step's pressure and solids-fraction correction operators (benchmarks, tests).
  [[nodiscard]] const Stencil5& pressure_operator() const { return pa_; }
  [[nodiscard]] const Stencil5& correction_operator() const { return ca_; }

 private:
  double stable_dt(double dt_limit) const;
  double max_speed() const;
  void closures_step();
  void momentum_step(double dt);
  void theta_algebraic();
  struct Bdf {
    double c0, c1, c2;
  };
  Bdf bdf_coefficients(double dt) const;
  double jj_wall_coefficient(std::size_t cb, std::size_t ct) const;
  /// Cell column index wrapped into [0, nx) (periodic_x).
  [[nodiscard]] int wrap_i(int i) const { return (i % s_.nx + s_.nx) % s_.nx; }
  /// Wall factor of the x-velocity at the bottom/top walls (moving_walls): 2 no-slip, 0 free slip or JJ.
  [[nodiscard]] double y_wall_factor(bool solids) const;
  void theta_transport(double dt);
  /// The packing limit of the step's continuity (Grid2DSetup::packing_limiter, grid2d_packing.cpp):
  /// scales the inflows of cells that would exceed alpha_max, updates dal and the face velocities;
  /// returns the number of faces limited (0: untouched).
  int limit_packing(double dte, const std::vector<double>& asx, const std::vector<double>& agx,
                    const std::vector<double>& asy, const std::vector<double>& agy, std::vector<double>& dal);

  Grid2DSetup s_;
  double dx_, dy_;
  double time_ = 0;
  std::size_t steps_ = 0;
  std::vector<double> alpha_, theta_, p_;
  std::vector<double> ug_, us_, vg_, vs_;
  // per-cell closures of the current step
  std::vector<double> P_, G_, mus_, beta_;
  std::vector<double> lam_;  // solids bulk viscosity per cell (empty: closures.bulk_viscosity = None)
  std::vector<double> fs_bottom_, fs_top_, fs_face_;  // solids_full_stress: its flux through the bottom / top row per column [N m^-1]
  std::vector<double> lam1_;  // algebraic theta: lambda_s(theta = 1) per cell (bulk viscosity only)
  Stencil5 pa_, ca_;
  Pcg5 pcg_;
  MultigridPcg5 mg_;  // pressure_solver = multigrid (multigrid.hpp)
  std::vector<double> zc_;  // warm start of the correction solve
  std::vector<std::vector<double>> work_;  // per-step scratch
  double last_div_ = 0;
  int last_p_iter_ = 0, last_c_iter_ = 0, last_t_iter_ = 0, last_tl_iter_ = 0;
  // time levels of BDF2 (n-1) and the step's old level (n), kept only when used
  std::vector<double> alpha_n_, alpha_prev_, theta_n_, theta_prev_, ug_prev_, us_prev_, vg_prev_, vs_prev_;
  std::vector<double> ugn_, usn_, vgn_, vsn_;
  bool have_prev_ = false;
  double dt_prev_ = 0;
  std::vector<double> fsx_, fsy_;  // solids volume fluxes of the step (theta transport)
  Stencil5 ta_;                     // theta conduction operator
  Pcg5 tpcg_;                       // its solver (own instance: the pressure solver may change)
  MultigridPcg5 tmg_;               // its MG-PCG (pressure_solver = multigrid: the same choice as the pressure)
  std::vector<std::vector<double>> twork_;  // theta scratch
  std::vector<double> tsink_, tsrc_, tkap_;  // per-cell theta coefficients
  Grid2DSources src_;
  MomentumBudget2D budget_, budget_int_;
  SolidsConvectionX2D conv_x_;
  std::vector<double> ug_m1_, us_m1_, vg_m1_, vs_m1_;  // velocities at the start of the previous step
  Stencil5 vx_, vy_;     // solids_viscous_implicit: the x- and y-face solids systems
  Pcg5 vpcg_;            // their solver
  std::vector<std::size_t> vfx_, vfy_;  // unknown index -> face index
  std::vector<double> vrhs_, vsol_, vax_;  // their scratch
  std::vector<double> mcx_, mcy_;  // solids_carried_mass: the last step's predicted face masses (per rho_s)
  std::vector<double> p_m1_;  // incremental projection: the pressure at the start of the previous step
  int last_v_iter_ = 0;  // PCG iterations of the last step's face solves (x + y)
  int last_pk_faces_ = 0;  // faces the packing limit scaled in the last step
  std::vector<double> pkfx_, pkfy_, pklx_, pkly_, pkan_, pkdd_;  // packing-limit scratch (grid2d_packing.cpp)
  // BDF2 under the packing limit (grid2d_packing.cpp): the history weight c2/c0 of the step (set in
  // step(); 0: BE or first step), the last step's total solids face transfers (cell fractions) and
  // the step count they belong to
  double pk_hist_ = 0;
  std::vector<double> pkhx_, pkhy_;
  std::size_t pkh_step_ = 0;
};

}  // namespace ktgf::solver::tfm
