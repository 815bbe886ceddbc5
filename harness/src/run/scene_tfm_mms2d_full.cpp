// Scene tfm_mms_2d_full: method of manufactured solutions for the FULL 2D two-fluid system of
// solver/tfm/grid2d.hpp (theta_mode = transport): solids fraction, both phases' velocities, the gas
// pressure and the granular temperature all manufactured, in a closed box (issue #5, 2D part).
//
// Box 0 <= x <= W, 0 <= y <= H, walls on all four sides (no inlet, U = 0; the top face is the gas
// outlet at p = 0, where the manufactured gas velocity vanishes). X = pi x / W, Y = pi y / H,
// s = sin w t, c = cos w t (steady = true, the default: w = 0, s = 0, c = 1):
//   alpha_s = a0 + a1 cos X cos Y (0.6 + 0.4 s)
//   u_s     = U_s sin X cos Y c            v_s = V_s cos X sin Y c
//   F       = F0 (1 + 0.3 s) (sin X cos Y, -(H/W) cos X sin Y)      mixture volume flux, div F = 0
//   u_g     = (F_x - alpha_s u_s) / alpha_g                         v_g = (F_y - alpha_s v_s) / alpha_g
//   p       = Pg (H - y)(1 + 0.2 s) + P1 cos X sin Y c              (p = 0 on the top face)
//   theta   = th0 (1 + th1 cos X cos Y s + 0.5 th1 cos 2X cos Y)
// The fields meet every boundary condition of the discrete system: x-velocities vanish on the side
// walls and have zero normal gradient at the bottom and top (the solver's x-velocity condition there
// without moving walls); y-velocities vanish at the bottom and top and have zero normal gradient on
// the side walls (free slip of both phases: gas_no_slip = solids_no_slip = false); alpha_s and theta
// have zero normal gradient on all walls (adiabatic walls); div F = 0 (the projection enforces
// div(alpha_g' u_g + alpha_s' u_s) = 0; the solids volume source enters only the solids
// continuity, the gas fraction takes the opposite, so the mixture flux stays solenoidal). Not
// matched: the top outlet face's gas Laplacian drops its north neighbour (zero gradient) while
// dv_g/dy != 0 there; its error mu_g a_g dv_g/dy / dy is ~0.1 N m^-3 at n = 64 against 1e2-1e4
// N m^-3 of the other terms, on one row of faces (negligible on these grids).
//
// The continuous equations the solver discretises (read off grid2d_momentum.cpp / grid2d_theta.cpp;
// per unit volume; a = alpha_s, a_g = 1 - a; each source S is the left side on the manufactured
// fields):
//   d_t a + div(a u_s)                                                             = S_a
//   rho_g a_g (d_t u_g + u_g . grad u_g) + a_g grad p + a_g rho_g g e_y
//        - mu_g a_g lap u_g - beta (u_s - u_g)                                      = S_g
//        (the gas Laplacian takes its face's mu_g a_g for every neighbour: mu_g a_g lap u, not
//         div(mu_g a_g grad u))
//   rho_s a (d_t u_s + u_s . grad u_s) + a grad p + grad P + a rho_s g e_y
//        - div(mu_s grad u_s) - beta (u_g - u_s)                                    = S_s
//        - d/dx_k (lambda_s div u_s)   (closures.bulk_viscosity; absent with none)
//        - d/dx_m (mu_s du_m/dx_k) + 2/3 d/dx_k (mu_s div u_s)   (solids_stress = full; absent with laplacian)
//        (conservative Laplacian form, no transpose, by default; solids_stress = full adds the rest; the bulk stress
//         lambda_s tr(D) I whole)
//   (3/2) rho_s [d_t(a theta) + div(a u_s theta)] - mu_s Sigma - lambda_s (div u_s)^2 + p_kin div u_s
//        - div(kappa grad theta) + gamma_s - phi_gs                                 = S_theta
//        Sigma = 2 D':D' (3D deviator of the 2D strain rate), phi_gs the fluctuation exchange
// with beta = drag(a, |u_g - u_s|), P = p_kin(a, theta) + p_fric(a), mu_s = shear_viscosity(a,
// theta) (kinetic, gas-free; frictional viscosity off: a0 + a1 < alpha_min_friction is required),
// kappa, gamma_s, phi_gs the scene's catalogue closures (default: Gidaspow drag, Lun g0, Lun
// pressure and dissipation, Gidaspow viscosity and conductivity, viscous damping). First derivatives
// are exact: forward-mode dual numbers through the fields and through the closures (grad P carries
// dP/da grad a + dP/dtheta grad theta via g0). The outer derivative of the flux terms
// (div(mu grad u), div(kappa grad theta), lap u_g) is a fourth-order central difference of the
// exactly differentiated flux with h = 1e-4 min(W, H) (relative truncation ~ (pi h / W)^4 ~ 1e-15,
// round-off ~ 1e-13: far below the discretisation errors). The sources sit where the solver stores
// each equation (cell centres, x-faces, y-faces; gas_y also on the top outlet face), at t_{n+1}.
//
// Steady (default): the fields are time-independent, the sources computed once; the solver marches
// from the exact fields to its discrete steady state (stop: no error norm changes by more than
// steady_tol over steady_interval; t_end the cap; checked). This measures the spatial discretisation
// alone. Grid ladder nx = ny = n. Errors: RMS over cells (alpha_s, theta, p up to its mean) and over
// the internal faces (velocities), scaled by each field's amplitude (a1, th0 th1, the range of p,
// max |exact| of each velocity). Expected order 1 for every field: the momentum convection is
// first-order upwind, the phase fractions of the fluxes are van Leer TVD values (first order at the
// extrema of the cosine fields), the strain rate Sigma is one-sided on the wall rows, the top
// pressure condition a half-cell one-sided gradient. The checks ask >= 1 - tol_order (0.8) on the
// finest pair (orders above 1 capped at 1). Also checked: the solids volume budget (content change =
// integrated S_a to round-off, closed box).
// Measured, 16 -> 32 -> 64 (errors at 64: alpha_s, u_s, v_s, u_g, v_g, p, theta):
//   solids_stress = full (default): 2.6e-3, 1.5e-2, 1.7e-2, 1.7e-2, 7.1e-3, 6.1e-5, 6.1e-3; orders
//     1.12 / 1.06, 1.08 / 1.03, 1.08 / 1.03, 1.04 / 1.02, 1.06 / 1.01, 1.09 / 1.03, 1.13 / 1.07;
//     64 -> 128 1.03, 1.02, 1.01, 1.01, 1.00, 1.02, 1.03 (128: 5036 steps, 148 s). The figures
//     below are the Laplacian form's (solids_stress = laplacian):
//   solids_convection = flux (default; the tfm_bubbling_bed default): 2.7e-3, 1.6e-2, 1.8e-2,
//     1.8e-2, 7.6e-3, 6.4e-5, 6.4e-3; orders 1.12 / 1.07, 1.08 / 1.04, 1.09 / 1.03, 1.05 / 1.02,
//     1.07 / 1.02, 1.10 / 1.04, 1.13 / 1.07; 5 s (64: 879 steps to t = 4 s). With 128 (errors
//     1.3e-3, 8.0e-3, 9.0e-3, 8.8e-3, 3.8e-3, 3.2e-5, 3.1e-3) the 64 -> 128 orders are 1.03, 1.02,
//     1.01, 1.01, 1.00, 1.02, 1.04 (128: 5036 steps to t = 11.5 s, 106 s).
//   solids_convection = plain: 2.9e-3, 1.7e-2, 1.9e-2, 1.9e-2, 8.2e-3, 6.7e-5, 6.7e-3; orders
//     1.10 / 1.05, 1.08 / 1.04, 1.06 / 1.02, 1.05 / 1.03, 1.02 / 1.00, 1.08 / 1.03, 1.11 / 1.05;
//     43 s (64: 4396 steps to t = 20 s: the lagged viscous inertia below slows the march).
//   The test's 8 / 16 / 32 ladder: < 1 s.
//
// Unsteady (steady = false, period, t_end = time of comparison, dt = courant min(dx, dy) / u_ref;
// measured with t_end = 0.3 s, u_ref = 0.1): the errors do NOT converge with dt ~ h. Two lags of
// the face predictor (grid2d_momentum.cpp), both implicit in the face's own velocity and explicit in
// its neighbours, so each adds a pseudo-inertia that stays O(1) at a fixed Courant number:
//  - viscous: mu lap u is evaluated as mu lap u^n - D (u^{n+1} - u^n), D = 2 mu (1/dx^2 + 1/dy^2):
//    the inertia rho_s alpha_s d_t u becomes (rho_s alpha_s + D dt) d_t u, D dt / (rho_s alpha_s) =
//    0.25 / 0.49 / 0.98 on 16 / 32 / 64 here (mu_s ~ 0.04 Pa s). Plain form, courant 0.4, 8 / 16 / 32:
//    u_s 0.43 / 0.083 / 0.42, alpha_s 0.023 / 0.030 / 0.084 (growing); viscous = false, 16 / 32 / 64:
//    orders 0.68 / 0.75 (alpha_s), 0.73 / 0.82 (u_s), 0.93 / 1.00 (v_s): converging. With the flux
//    form the lag correction + D (u^n - u^{n-1}) leaves D dt^2 d_tt u (bounded at fixed dt / h).
//  - flux convection (solids_convection = flux): rho_s sum_in Q (u_f^{n+1} - u_up^n) / d has
//    u_up^n - u_up^{n+1} ~ -dt d_t u, i.e. it solves (1 + sigma) d_t u + u . grad u (sigma = Q dt /
//    (alpha_s d), the solids Courant number): the waves travel at u / (1 + sigma). Flux form,
//    viscous = false, courant 0.4, 16 / 32 / 64: alpha_s 0.016 / 0.010 / 0.012, u_s 0.30 / 0.089 /
//    0.085, u_g 0.047 / 0.014 / 0.023 (orders -0.24 / 0.07 / -0.77 on 32 -> 64); the plain form (fully
//    explicit convection) converges in the same test (above). Viscous on, flux, courant 0.1 (4x
//    smaller dt): errors 2-5x smaller but the 32 -> 64 orders still 0.44 (alpha_s), -0.17 (u_g).
// Both vanish at a steady state (u^{n+1} = u^n), which is why the steady MMS converges, and both are
// small where sigma and D dt / (rho_s alpha_s) are small (dt = cfl h / u in the beds).
// The figures above are of the former forms: solids_convection = flux_implicit (the flux form
// implicit in the face's own velocity) and solids_viscous = lagged. Since issue 5's fix,
// solids_convection = flux is the explicit conservative upwind with the predicted control-volume
// mass (grid2d_momentum.cpp), consistent at any fixed Courant number; solids_viscous = implicit
// solves the solids viscous neighbours at the new level (grid2d_facesolve.cpp). Measured, courant
// 0.4, t_end 0.3 s, errors (alpha_s, u_s, v_s, u_g, v_g, p, theta) and orders:
//  - viscous = false, 16 / 32 / 64: flux_implicit at 64 0.012, 0.085, 0.10, 0.023, 0.017, 1.3e-4,
//    0.028, orders 32 -> 64 -0.24, 0.07, -0.29, -0.77, -0.31, 0.41, -0.32 (stalls); flux at 64
//    0.0083, 0.15, 0.092, 0.023, 0.013, 1.1e-4, 0.020, orders 0.74, 0.84, 1.02, 0.91, 1.00, 0.82,
//    0.79 (converges; larger errors on the coarse grids, where the former form's extra inertia
//    happened to help).
//  - viscous on, 16 / 32 / 64: flux_implicit + lagged orders 32 -> 64 -0.40, -0.76, -0.55, -1.0,
//    -0.48, 0.27, -0.49; flux + lagged (the default) 0.85, 1.14, 1.27, 1.20, 1.20, 0.90, 0.89.
//  - viscous on, flux, 32 / 64 / 128: lagged 0.0134 / 0.0074 / 0.0036 (alpha_s), 0.20 / 0.093 /
//    0.032 (u_s), orders 64 -> 128 1.06, 1.52, 1.40, 1.44, 1.36, 1.09, 1.08 (128: 240 steps, 54 s);
//    implicit 0.0168 / 0.0117 / 0.0073, 0.30 / 0.18 / 0.11, orders 0.67, 0.74, 0.83, 0.78, 0.83,
//    0.75, 0.66 (converging, larger errors: see grid2d_facesolve.cpp).
// The test UnsteadyAtFixedCourant* (test_tfm_mms2d_full.cpp) runs the viscous = false ladder.
//
// Not covered here (open): moving walls, no-slip and Johnson-Jackson walls, the inlet, BDF2,
// x-periodic boundaries, frictional viscosity.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <functional>

#include "ktgf/solver/tfm/grid2d.hpp"
#include "scene_tfm_common.hpp"

namespace ktgf::harness::run {

namespace tfm = ktgf::solver::tfm;
using namespace tfm_common;

namespace {

using D = Dual<double>;

struct Fields {
  double W = 0.04, H = 0.06, w = 2 * pi;
  double a0 = 0.3, a1 = 0.1, Us = 0.05, Vs = 0.05, F0 = 0.05, Pg = 7000, P1 = 50, th0 = 1e-2, th1 = 0.3;

  D X(const D& x) const { return (pi / W) * x; }
  D Y(const D& y) const { return (pi / H) * y; }
  D alpha(const D& x, const D& y, const D& t) const {
    return a0 + a1 * cos(X(x)) * cos(Y(y)) * (0.6 + 0.4 * sin(w * t));
  }
  D us(const D& x, const D& y, const D& t) const { return Us * sin(X(x)) * cos(Y(y)) * cos(w * t); }
  D vs(const D& x, const D& y, const D& t) const { return Vs * cos(X(x)) * sin(Y(y)) * cos(w * t); }
  D fx(const D& x, const D& y, const D& t) const { return F0 * (1 + 0.3 * sin(w * t)) * sin(X(x)) * cos(Y(y)); }
  D fy(const D& x, const D& y, const D& t) const {
    return -F0 * (H / W) * (1 + 0.3 * sin(w * t)) * cos(X(x)) * sin(Y(y));
  }
  D ug(const D& x, const D& y, const D& t) const {
    const D a = alpha(x, y, t);
    return (fx(x, y, t) - a * us(x, y, t)) / (1 - a);
  }
  D vg(const D& x, const D& y, const D& t) const {
    const D a = alpha(x, y, t);
    return (fy(x, y, t) - a * vs(x, y, t)) / (1 - a);
  }
  D p(const D& x, const D& y, const D& t) const {
    return Pg * (H - y) * (1 + 0.2 * sin(w * t)) + P1 * cos(X(x)) * sin(Y(y)) * cos(w * t);
  }
  D theta(const D& x, const D& y, const D& t) const {
    return th0 * (1 + th1 * cos(X(x)) * cos(Y(y)) * sin(w * t) + 0.5 * th1 * cos(2.0 * X(x)) * cos(Y(y)));
  }
};

/// A field f(x, y, t) on duals: value and the exact derivative along x (0), y (1) or t (2).
template <class F> double val(F&& f, double x, double y, double t) { return f(D{x}, D{y}, D{t}).v; }
template <class F> double der(F&& f, int k, double x, double y, double t) {
  return f(D{x, k == 0 ? 1.0 : 0.0}, D{y, k == 1 ? 1.0 : 0.0}, D{t, k == 2 ? 1.0 : 0.0}).d;
}
/// Fourth-order central difference of a plain function g(x, y) along x (0) or y (1).
template <class G> double fd4(G&& g, int k, double x, double y, double h) {
  auto at = [&](double s) { return k == 0 ? g(x + s * h, y) : g(x, y + s * h); };
  return (at(-2) - 8 * at(-1) + 8 * at(1) - at(2)) / (12 * h);
}

/// The scene's closures as functions of dual numbers (one std::visit per slot, at set-up).
struct Closures {
  std::function<D(const D&)> g0, p_fric;
  std::function<D(const kinetic::State<D>&)> p_kin, mu, kappa, gamma, exchange, lambda;
  std::function<double(double, double)> beta;  // (alpha_s, |slip|)
};

Closures closures_of(const tfm::Grid2DSetup& s) {
  Closures c;
  const double amax = s.alpha_max, amin = s.alpha_min_friction, rg = s.rho_g, mg = s.mu_g, dp = s.d_p;
  const bool drag_on = s.drag;
  std::visit([&](auto m) { c.g0 = [m, amax](const D& a) { return m(radial_distribution::Args<D>{a, D{amax}}); }; },
             s.closures.base.radial);
  auto slot = [](auto m) -> std::function<D(const kinetic::State<D>&)> {
    if constexpr (std::is_same_v<decltype(m), tfm::None>) return [](const kinetic::State<D>&) { return D{0.0}; };
    else return [m](const kinetic::State<D>& st) { return m(st); };
  };
  std::visit([&](auto m) { c.p_kin = slot(m); }, s.closures.base.kinetic_pressure);
  std::visit([&](auto m) { c.gamma = slot(m); }, s.closures.base.dissipation);
  std::visit([&](auto m) { c.mu = slot(m); }, s.closures.shear_viscosity);
  std::visit([&](auto m) { c.lambda = slot(m); }, s.closures.bulk_viscosity);
  std::visit([&](auto m) { c.kappa = slot(m); }, s.closures.conductivity);
  std::visit([&](auto m) { c.exchange = slot(m); }, s.closures.exchange);
  std::visit(
      [&](auto m) {
        if constexpr (std::is_same_v<decltype(m), tfm::None>) c.p_fric = [](const D&) { return D{0.0}; };
        else
          c.p_fric = [m, amin, amax](const D& a) {
            frictional::Args<D> fa;
            fa.alpha_s = a;
            fa.alpha_min = amin;
            fa.alpha_max = amax;
            return m(fa);
          };
      },
      s.closures.base.friction_pressure);
  std::visit(
      [&](auto m) {
        c.beta = [m, rg, mg, dp, drag_on](double a, double slip) {
          return drag_on ? m(drag::Args<double>{a, rg, mg, dp, slip}) : 0.0;
        };
      },
      s.closures.base.drag);
  return c;
}

/// Fills the step's sources at t for the manufactured fields (see the header for the equations).
class Sources {
 public:
  Sources(const Fields& m, const tfm::Grid2DSetup& s)
      : m_(m), s_(s), c_(closures_of(s)), has_bulk_(!std::holds_alternative<tfm::None>(s.closures.bulk_viscosity)) {}

  void fill(const tfm::Grid2D& g, double t, tfm::Grid2DSources& o) const {
    const int nx = g.nx(), ny = g.ny();
    const double dx = g.dx(), dy = g.dy();
    const auto NX = std::size_t(nx), NY = std::size_t(ny);
    o.solids_volume.assign(NX * NY, 0.0);
    o.granular_energy.assign(NX * NY, 0.0);
    o.gas_x.assign((NX + 1) * NY, 0.0);
    o.solids_x.assign((NX + 1) * NY, 0.0);
    o.gas_y.assign(NX * (NY + 1), 0.0);
    o.solids_y.assign(NX * (NY + 1), 0.0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t k = std::size_t(i) + NX * std::size_t(j);
        const double x = (i + 0.5) * dx, y = (j + 0.5) * dy;
        o.solids_volume[k] = solids_volume(x, y, t);
        o.granular_energy[k] = energy(x, y, t);
      }
    for (int j = 0; j < ny; ++j)
      for (int i = 1; i < nx; ++i) {
        const std::size_t f = std::size_t(i) + (NX + 1) * std::size_t(j);
        const auto [sg, ss] = momentum(0, i * dx, (j + 0.5) * dy, t);
        o.gas_x[f] = sg, o.solids_x[f] = ss;
      }
    for (int j = 1; j <= ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t f = std::size_t(i) + NX * std::size_t(j);
        const auto [sg, ss] = momentum(1, (i + 0.5) * dx, j * dy, t);
        o.gas_y[f] = sg, o.solids_y[f] = j < ny ? ss : 0.0;
      }
  }

  /// kinetic state at (x, y, t) (duals carry the derivative of the field arguments)
  kinetic::State<D> state(const D& x, const D& y, const D& t) const {
    kinetic::State<D> st;
    st.alpha_s = m_.alpha(x, y, t);
    st.rho_s = s_.rho_s;
    st.d_p = s_.d_p;
    st.theta = m_.theta(x, y, t);
    st.e = s_.e;
    st.alpha_max = s_.alpha_max;
    st.g0 = c_.g0(st.alpha_s);
    return st;
  }

 private:
  double h() const { return 1e-4 * std::min(m_.W, m_.H); }

  double solids_volume(double x, double y, double t) const {
    auto a = [&](const D& X, const D& Y, const D& T) { return m_.alpha(X, Y, T); };
    auto qx = [&](const D& X, const D& Y, const D& T) { return m_.alpha(X, Y, T) * m_.us(X, Y, T); };
    auto qy = [&](const D& X, const D& Y, const D& T) { return m_.alpha(X, Y, T) * m_.vs(X, Y, T); };
    return der(a, 2, x, y, t) + der(qx, 0, x, y, t) + der(qy, 1, x, y, t);
  }

  double energy(double x, double y, double t) const {
    auto at = [&](const D& X, const D& Y, const D& T) { return m_.alpha(X, Y, T) * m_.theta(X, Y, T); };
    auto fx = [&](const D& X, const D& Y, const D& T) {
      return m_.alpha(X, Y, T) * m_.us(X, Y, T) * m_.theta(X, Y, T);
    };
    auto fy = [&](const D& X, const D& Y, const D& T) {
      return m_.alpha(X, Y, T) * m_.vs(X, Y, T) * m_.theta(X, Y, T);
    };
    auto us = [&](const D& X, const D& Y, const D& T) { return m_.us(X, Y, T); };
    auto vs = [&](const D& X, const D& Y, const D& T) { return m_.vs(X, Y, T); };
    auto th = [&](const D& X, const D& Y, const D& T) { return m_.theta(X, Y, T); };
    const double ux = der(us, 0, x, y, t), uy = der(us, 1, x, y, t), vx = der(vs, 0, x, y, t), vy = der(vs, 1, x, y, t);
    const double b = 0.5 * (uy + vx), tr = ux + vy;
    const double sigma = 2 * (ux * ux + vy * vy + 2 * b * b - tr * tr / 3);
    const kinetic::State<D> st = state(D{x}, D{y}, D{t});
    // conduction: d/dx (kappa dtheta/dx) + d/dy (kappa dtheta/dy), outer derivative by fd4
    auto qx = [&](double X, double Y) { return c_.kappa(state(D{X}, D{Y}, D{t})).v * der(th, 0, X, Y, t); };
    auto qy = [&](double X, double Y) { return c_.kappa(state(D{X}, D{Y}, D{t})).v * der(th, 1, X, Y, t); };
    const double cond = fd4(qx, 0, x, y, h()) + fd4(qy, 1, x, y, h());
    // fluctuation exchange at the manufactured slip and drag
    kinetic::State<D> se = st;
    const double slip = std::hypot(val([&](auto... a) { return m_.ug(a...) - m_.us(a...); }, x, y, t),
                                   val([&](auto... a) { return m_.vg(a...) - m_.vs(a...); }, x, y, t));
    se.beta = c_.beta(st.alpha_s.v, slip);
    se.rho_g = s_.rho_g;
    se.mu_g = s_.mu_g;
    se.slip = slip;
    return 1.5 * s_.rho_s * (der(at, 2, x, y, t) + der(fx, 0, x, y, t) + der(fy, 1, x, y, t)) -
           c_.mu(st).v * sigma - c_.lambda(st).v * tr * tr + c_.p_kin(st).v * tr - cond + c_.gamma(st).v -
           c_.exchange(se).v;
  }

  /// gas and solids momentum sources of direction k (0: x, 1: y) at (x, y)
  std::array<double, 2> momentum(int k, double x, double y, double t) const {
    auto ug = [&](const D& X, const D& Y, const D& T) { return m_.ug(X, Y, T); };
    auto vg = [&](const D& X, const D& Y, const D& T) { return m_.vg(X, Y, T); };
    auto us = [&](const D& X, const D& Y, const D& T) { return m_.us(X, Y, T); };
    auto vs = [&](const D& X, const D& Y, const D& T) { return m_.vs(X, Y, T); };
    auto pp = [&](const D& X, const D& Y, const D& T) { return m_.p(X, Y, T); };
    auto P = [&](const D& X, const D& Y, const D& T) {
      const auto st = state(X, Y, T);
      return c_.p_kin(st) + c_.p_fric(st.alpha_s);
    };
    const double a = val([&](auto... q) { return m_.alpha(q...); }, x, y, t), ag = 1 - a;
    const double Ug = val(ug, x, y, t), Vg = val(vg, x, y, t), Us = val(us, x, y, t), Vs = val(vs, x, y, t);
    // the velocity component of this direction, both phases (generic on the field lambdas)
    auto mom = [&](auto&& fg, auto&& fs, double cg, double cs) {
      const double cv = s_.convection ? 1.0 : 0.0, vi = s_.viscous ? 1.0 : 0.0;
      const double g_in = der(fg, 2, x, y, t) + cv * (Ug * der(fg, 0, x, y, t) + Vg * der(fg, 1, x, y, t));
      const double s_in = der(fs, 2, x, y, t) + cv * (Us * der(fs, 0, x, y, t) + Vs * der(fs, 1, x, y, t));
      // gas: mu_g a_g lap u (face coefficient); solids: div(mu_s grad u)
      auto gx = [&](double X, double Y) { return der(fg, 0, X, Y, t); };
      auto gy = [&](double X, double Y) { return der(fg, 1, X, Y, t); };
      const double lap = fd4(gx, 0, x, y, h()) + fd4(gy, 1, x, y, h());
      auto sx = [&](double X, double Y) { return c_.mu(state(D{X}, D{Y}, D{t})).v * der(fs, 0, X, Y, t); };
      auto sy = [&](double X, double Y) { return c_.mu(state(D{X}, D{Y}, D{t})).v * der(fs, 1, X, Y, t); };
      // bulk stress: d/dx_k (lambda_s div u_s), outer derivative by fd4 along this direction
      auto bulk = [&](double X, double Y) {
        return c_.lambda(state(D{X}, D{Y}, D{t})).v * (der(us, 0, X, Y, t) + der(vs, 1, X, Y, t));
      };
      double div_tau = fd4(sx, 0, x, y, h()) + fd4(sy, 1, x, y, h()) + (has_bulk_ ? fd4(bulk, k, x, y, h()) : 0.0);
      if (s_.solids_full_stress) {
        // the full stress's rest: d/dx_m (mu_s du_m/dx_k) - 2/3 d/dx_k (mu_s div u_s), outer derivatives by fd4
        auto tx = [&](double X, double Y) { return c_.mu(state(D{X}, D{Y}, D{t})).v * der(us, k, X, Y, t); };
        auto ty = [&](double X, double Y) { return c_.mu(state(D{X}, D{Y}, D{t})).v * der(vs, k, X, Y, t); };
        auto dv = [&](double X, double Y) {
          return c_.mu(state(D{X}, D{Y}, D{t})).v * (der(us, 0, X, Y, t) + der(vs, 1, X, Y, t));
        };
        div_tau += fd4(tx, 0, x, y, h()) + fd4(ty, 1, x, y, h()) - 2.0 / 3.0 * fd4(dv, k, x, y, h());
      }
      const double slip = std::hypot(Ug - Us, Vg - Vs), beta = c_.beta(a, slip);
      const double grad_p = der(pp, k, x, y, t), grad_P = der(P, k, x, y, t);
      const double grav = k == 1 ? s_.g : 0.0;
      const double S_g = s_.rho_g * ag * g_in + ag * grad_p + ag * s_.rho_g * grav - vi * s_.mu_g * ag * lap - beta * (cs - cg);
      const double S_s = s_.rho_s * a * s_in + a * grad_p + grad_P + a * s_.rho_s * grav - vi * div_tau - beta * (cg - cs);
      return std::array<double, 2>{S_g, S_s};
    };
    return k == 0 ? mom(ug, us, Ug, Us) : mom(vg, vs, Vg, Vs);
  }

  Fields m_;
  tfm::Grid2DSetup s_;
  Closures c_;
  bool has_bulk_ = false;
};

struct Errors {
  double alpha = 0, u_s = 0, v_s = 0, u_g = 0, v_g = 0, p = 0, theta = 0;
  double budget = 0, max_div = 0, seconds = 0, time = 0;
  std::size_t steps = 0;
  bool converged = true;
};

double order_of(double e_coarse, double e_fine, double ratio) {
  if (!(e_coarse > 0 && e_fine > 0)) return 0.0;
  return std::log(e_coarse / e_fine) / std::log(ratio);
}

tfm::Grid2DSetup setup_full(const json& cfg) {
  const tfm::ColumnSetup base = setup_from(cfg);
  tfm::Grid2DSetup s;
  s.rho_g = base.rho_g, s.mu_g = base.mu_g, s.rho_s = base.rho_s, s.alpha_max = base.alpha_max;
  s.alpha_min_friction = base.alpha_min_friction;
  s.d_p = positive(cfg, "d_p");
  s.g = base.g;
  s.e = cfg.at("e").get<double>();
  if (!(s.e > 0 && s.e <= 1)) throw Error(fmt::format("e: must be in (0, 1], got {}", s.e));
  s.width = positive(cfg, "width");
  s.height = positive(cfg, "height");
  s.u_inlet = 0.0;
  s.gas_no_slip = false;
  s.solids_no_slip = false;
  s.closures.base = base.closures;
  const json& c = cfg.at("closures");
  s.closures.shear_viscosity =
      tfm::select<tfm::ShearViscosityModel>("shear_viscosity", c.at("shear_viscosity").get<std::string>());
  s.closures.conductivity = tfm::select<tfm::ConductivityModel>("conductivity", c.at("conductivity").get<std::string>());
  if (std::holds_alternative<ktgf::conductivity::Lun>(s.closures.conductivity))
    throw Error("closures.conductivity: conductivity/lun reads the drag of the cell; tfm_mms_2d_full takes a gas-free "
                "conductivity (conductivity/gidaspow, conductivity/syamlal_obrien or none)");
  s.closures.exchange = tfm::select<tfm::ExchangeModel>("fluctuation_exchange", c.at("fluctuation_exchange").get<std::string>());
  s.closures.friction_viscosity = tfm::None{};
  s.closures.bulk_viscosity =
      tfm::select<tfm::BulkViscosityModel>("bulk_viscosity", c.at("bulk_viscosity").get<std::string>());
  s.convection = cfg.at("convection").get<bool>();
  if (const auto sc = cfg.at("solids_convection").get<std::string>(); sc == "flux" || sc == "flux_implicit") {
    s.solids_flux_convection = true;
    s.solids_flux_explicit = sc == "flux";
  } else if (sc != "plain")
    throw Error(fmt::format("solids_convection: '{}' is not one of plain (alpha_s u.grad u), flux (upwind in the "
                            "solids fluxes, explicit conservative), flux_implicit (the same, implicit in the face's "
                            "own velocity)", sc));
  s.solids_viscous_implicit = solids_viscous_implicit_from(cfg);
  s.solids_full_stress = solids_full_stress_from(cfg);
  s.viscous = cfg.at("viscous").get<bool>();
  s.drag = cfg.at("drag").get<bool>();
  s.theta_mode = tfm::ThetaMode::transport;
  s.theta_tol = 1e-11;
  s.theta_max_iter = 100;
  // converged (default: the verification's Picard passes to 1e-11) or one linearised pass per step
  // (the bubbling scene's form, its conduction solved to 1e-12 here)
  if (const auto ti = cfg.at("theta_iteration").get<std::string>(); ti == "linearised")
    s.theta_iteration = tfm::ThetaIteration::linearised;
  else if (ti != "converged")
    throw Error(fmt::format("theta_iteration: '{}' is not one of converged, linearised", ti));
  s.pressure_tol = 1e-11;
  return s;
}

Fields fields_from(const json& cfg, const tfm::Grid2DSetup& s) {
  Fields m;
  m.W = s.width, m.H = s.height;
  m.w = cfg.at("steady").get<bool>() ? 0.0 : 2 * pi / positive(cfg, "period");
  m.a0 = positive(cfg, "alpha_mean");
  m.a1 = positive(cfg, "alpha_amplitude");
  m.Us = positive(cfg, "u_s_amplitude");
  m.Vs = positive(cfg, "v_s_amplitude");
  m.F0 = positive(cfg, "mixture_flux_amplitude");
  m.Pg = cfg.at("pressure_gradient").get<double>();
  m.P1 = positive(cfg, "pressure_amplitude");
  m.th0 = positive(cfg, "theta_mean");
  m.th1 = positive(cfg, "theta_amplitude");
  if (m.a1 >= m.a0) throw Error("alpha_amplitude: must be < alpha_mean (alpha_s > 0)");
  if (m.a0 + m.a1 >= s.alpha_min_friction)
    throw Error("alpha_mean: alpha_mean + alpha_amplitude must be < alpha_min_friction (the frictional viscosity is "
                "off in this scene)");
  if (m.th1 >= 0.6) throw Error("theta_amplitude: must be < 0.6 (theta > 0)");
  return m;
}

Errors run_grid(const json& cfg, int n, double t_end, double courant, double u_ref, Context& ctx) {
  tfm::Grid2DSetup s = setup_full(cfg);
  const Fields m = fields_from(cfg, s);
  s.nx = s.ny = n;
  const double dx = s.width / n, dy = s.height / n;
  s.dt_max = courant * std::min(dx, dy) / u_ref;
  s.cfl = 0.95;  // the fixed dt binds while max |u| < 0.95 u_ref / courant (warned below)
  const auto src = std::make_shared<Sources>(m, s);
  double added = 0;  // integral of the solids volume source [m^2 per unit depth]
  const bool steady = m.w == 0.0;  // time-independent fields: the sources once
  s.sources = [src, &added, steady](const tfm::Grid2D& g, double t_new, double dt, tfm::Grid2DSources& o) {
    if (!steady || o.solids_volume.empty()) src->fill(g, t_new, o);
    for (double v : o.solids_volume) added += v * dt * g.dx() * g.dy();
  };
  tfm::Grid2D g(s);
  const auto N = std::size_t(n);
  std::vector<double> a(N * N), th(N * N), us((N + 1) * N, 0.0), ug = us, vs(N * (N + 1), 0.0), vg = vs;
  auto at = [](auto&& f, double x, double y, double t) { return f(D{x}, D{y}, D{t}).v; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dy;
      a[g.cell(i, j)] = at([&](auto... q) { return m.alpha(q...); }, x, y, 0.0);
      th[g.cell(i, j)] = at([&](auto... q) { return m.theta(q...); }, x, y, 0.0);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 1; i < n; ++i) {
      const std::size_t f = std::size_t(i) + (N + 1) * std::size_t(j);
      us[f] = at([&](auto... q) { return m.us(q...); }, i * dx, (j + 0.5) * dy, 0.0);
      ug[f] = at([&](auto... q) { return m.ug(q...); }, i * dx, (j + 0.5) * dy, 0.0);
    }
  for (int j = 1; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t f = std::size_t(i) + N * std::size_t(j);
      vs[f] = at([&](auto... q) { return m.vs(q...); }, (i + 0.5) * dx, j * dy, 0.0);
      vg[f] = at([&](auto... q) { return m.vg(q...); }, (i + 0.5) * dx, j * dy, 0.0);
    }
  g.initialise(a, th, us, vs, ug, vg);
  const double v0 = g.diagnostics().solids_mass / s.rho_s;
  // errors at the current time against the manufactured fields
  auto measure = [&]() {
    Errors e;
    const double T = g.time();
    double pm = 0, pe_min = 1e300, pe_max = -1e300;
    std::vector<double> pe(N * N);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::size_t c = g.cell(i, j);
        const double x = (i + 0.5) * dx, y = (j + 0.5) * dy;
        pe[c] = at([&](auto... q) { return m.p(q...); }, x, y, T);
        pm += (g.pressure()[c] - pe[c]) / double(N * N);
        pe_min = std::min(pe_min, pe[c]), pe_max = std::max(pe_max, pe[c]);
        const double da = g.alpha_s()[c] - at([&](auto... q) { return m.alpha(q...); }, x, y, T);
        const double dt_ = g.theta()[c] - at([&](auto... q) { return m.theta(q...); }, x, y, T);
        e.alpha += da * da, e.theta += dt_ * dt_;
      }
    for (std::size_t c = 0; c < N * N; ++c) e.p += (g.pressure()[c] - pe[c] - pm) * (g.pressure()[c] - pe[c] - pm);
    e.alpha = std::sqrt(e.alpha / double(N * N)) / m.a1;
    e.theta = std::sqrt(e.theta / double(N * N)) / (m.th0 * m.th1);
    e.p = std::sqrt(e.p / double(N * N)) / (pe_max - pe_min);
    auto face_err = [&](const std::vector<double>& num, auto&& f, bool xface) {
      double s2 = 0, mx = 0;
      std::size_t k = 0;
      for (int j = xface ? 0 : 1; j < n; ++j)
        for (int i = xface ? 1 : 0; i < n; ++i) {
          const double x = xface ? i * dx : (i + 0.5) * dx, y = xface ? (j + 0.5) * dy : j * dy;
          const std::size_t fi = xface ? std::size_t(i) + (N + 1) * std::size_t(j) : std::size_t(i) + N * std::size_t(j);
          const double ex = at(f, x, y, T);
          s2 += (num[fi] - ex) * (num[fi] - ex);
          mx = std::max(mx, std::abs(ex));
          ++k;
        }
      return std::sqrt(s2 / double(k)) / mx;
    };
    e.u_s = face_err(g.u_s(), [&](auto... q) { return m.us(q...); }, true);
    e.u_g = face_err(g.u_g(), [&](auto... q) { return m.ug(q...); }, true);
    e.v_s = face_err(g.v_s(), [&](auto... q) { return m.vs(q...); }, false);
    e.v_g = face_err(g.v_g(), [&](auto... q) { return m.vg(q...); }, false);
    return e;
  };
  const double t0 = now_s();
  Errors e;
  double max_div = 0;
  bool converged = !steady;
  if (steady) {
    // march to the discrete steady state: stop when no error norm changes by more than steady_tol
    // (relative) over one steady_interval; t_end is the cap
    const double every = positive(cfg, "steady_interval"), tol = positive(cfg, "steady_tol");
    Errors last = measure();
    while (g.time() < t_end * (1 - 1e-12) && !ctx.stopped()) {
      g.run_until(std::min(t_end, g.time() + every));
      max_div = std::max(max_div, g.diagnostics().max_divergence);
      e = measure();
      double change = 0;
      for (auto mem : {&Errors::alpha, &Errors::u_s, &Errors::v_s, &Errors::u_g, &Errors::v_g, &Errors::p, &Errors::theta})
        change = std::max(change, std::abs(e.*mem - last.*mem) / std::max(e.*mem, 1e-300));
      last = e;
      if (change <= tol) {
        converged = true;
        break;
      }
    }
  } else {
    while (g.time() < t_end * (1 - 1e-12) && !ctx.stopped()) {
      g.run_until(std::min(t_end, g.time() + 0.1 * t_end));
      max_div = std::max(max_div, g.diagnostics().max_divergence);
    }
    e = measure();
  }
  e.converged = converged;
  e.time = g.time();
  e.max_div = max_div;
  e.seconds = now_s() - t0;
  e.steps = g.steps();
  const double v1 = g.diagnostics().solids_mass / s.rho_s;
  e.budget = ((v1 - v0) - added) / v0;
  if (!steady && g.diagnostics().max_speed * courant / u_ref > 0.95)
    ctx.warn(fmt::format("n = {}: max speed {:.3g} m/s: the CFL bound, not the fixed dt, set the step", n,
                         g.diagnostics().max_speed));
  ctx.particle_steps += std::uint64_t(N * N) * e.steps;
  return e;
}

bool run_tfm_mms2d_full(Context& ctx, json& results, json& checks) {
  const json& cfg = ctx.cfg;
  const auto grids = cfg.at("grid_ladder").get<std::vector<int>>();
  if (grids.size() < 3) throw Error("grid_ladder: needs 3 or more grids");
  for (std::size_t i = 0; i < grids.size(); ++i)
    if (grids[i] < 4 || grids[i] > 2048 || (i > 0 && grids[i] <= grids[i - 1]))
      throw Error(fmt::format("grid_ladder[{}]: integers in [4, 2048], increasing", i));
  const double t_end = positive(cfg, "t_end"), courant = positive(cfg, "courant"), u_ref = positive(cfg, "u_ref");
  const double tol_order = positive(cfg, "tol_order"), tol_budget = positive(cfg, "tol_budget");
  ctx.series.columns = {"n", "dx", "err_alpha_s", "err_u_s", "err_v_s", "err_u_g", "err_v_g", "err_p", "err_theta"};
  ctx.particle_steps = 0;
  std::vector<Errors> errs;
  json rows = json::array();
  double seconds = 0;
  for (std::size_t k = 0; k < grids.size(); ++k) {
    const int n = grids[k];
    const Errors e = run_grid(cfg, n, t_end, courant, u_ref, ctx);
    if (ctx.stopped()) return false;
    seconds += e.seconds;
    errs.push_back(e);
    const double dx = positive(cfg, "width") / n;
    ctx.series.row({double(n), dx, e.alpha, e.u_s, e.v_s, e.u_g, e.v_g, e.p, e.theta});
    rows.push_back({{"n", n}, {"steps", e.steps}, {"err_alpha_s", e.alpha}, {"err_u_s", e.u_s}, {"err_v_s", e.v_s},
                    {"err_u_g", e.u_g}, {"err_v_g", e.v_g}, {"err_p", e.p}, {"err_theta", e.theta},
                    {"solids_volume_budget_error", e.budget}, {"max_divergence_dt", e.max_div},
                    {"solver_time_s", e.seconds}, {"time", e.time}, {"steady_state_reached", e.converged}});
    ctx.tick(double(k + 1) / double(grids.size()), ctx.particle_steps);
  }
  const std::vector<std::pair<const char*, double Errors::*>> fields = {
      {"alpha_s", &Errors::alpha}, {"u_s", &Errors::u_s}, {"v_s", &Errors::v_s}, {"u_g", &Errors::u_g},
      {"v_g", &Errors::v_g},       {"p", &Errors::p},     {"theta", &Errors::theta}};
  json orders = json::object();
  const double expected = 1.0;
  for (const auto& [name, mem] : fields) {
    json o = json::array();
    for (std::size_t k = 1; k < errs.size(); ++k)
      o.push_back(order_of(errs[k - 1].*mem, errs[k].*mem, double(grids[k]) / grids[k - 1]));
    orders[name] = o;
    checks.push_back(check(fmt::format("observed order of {} ({} -> {} cells a side, >= {:.2g})", name,
                                       grids[grids.size() - 2], grids.back(), expected * (1 - tol_order)),
                           std::min(o.back().get<double>(), expected), expected, tol_order,
                           "first order expected: explicit first-order upwind momentum convection, backward Euler "
                           "with dt ~ h, lagged solids pressure and viscosities, TVD phase fluxes (first order at "
                           "extrema), one-sided strain rates on the wall rows; tol_order is the margin for the next "
                           "term of the error expansion; an order above 1 is capped at 1 (not a failure)"));
  }
  double worst_budget = 0;
  for (const auto& e : errs) worst_budget = std::max(worst_budget, std::abs(e.budget));
  checks.push_back(check("solids volume budget (content change - integrated source) / content", worst_budget, 0.0,
                         tol_budget,
                         "conservative solids fluxes in a closed box: the content changes by the integrated "
                         "source to the round-off of the sums (and the correction's PCG tolerance)"));
  int not_steady = 0;
  for (const auto& e : errs) not_steady += e.converged ? 0 : 1;
  if (cfg.at("steady").get<bool>())
    checks.push_back(check("steady state reached on every grid (number of grids not converged)", not_steady, 0.0, 0.5,
                           "the errors are those of the discrete steady state only if the march converged: no "
                           "error norm changes by more than steady_tol over steady_interval before t_end"));
  results["runs"] = rows;
  results["observed_orders"] = orders;
  results["cell_steps"] = ctx.particle_steps;
  results["solver_time_s"] = seconds;
  results["cell_steps_per_s"] = seconds > 0 ? double(ctx.particle_steps) / seconds : 0.0;
  return true;
}

}  // namespace

SceneKind tfm_mms_2d_full_scene() {
  json d = material_defaults({});
  d["closures"] = closure_defaults("drag/gidaspow", "radial_distribution/lun", "solids_pressure/lun", "none",
                                   "dissipation/lun");
  d["closures"]["shear_viscosity"] = "shear_viscosity/gidaspow";
  d["closures"]["conductivity"] = "conductivity/gidaspow";
  d["closures"]["fluctuation_exchange"] = "fluctuation_exchange/viscous_damping";
  d["closures"]["bulk_viscosity"] = "none";  // bulk_viscosity/lun: lambda_s tr(D) I in the stress and the production
  d["d_p"] = 3e-4;
  d["e"] = 0.8;
  d["width"] = 0.04;
  d["height"] = 0.06;
  d["period"] = 1.0;
  d["alpha_mean"] = 0.3;
  d["alpha_amplitude"] = 0.1;
  d["u_s_amplitude"] = 0.05;
  d["v_s_amplitude"] = 0.05;
  d["mixture_flux_amplitude"] = 0.05;
  d["pressure_gradient"] = 7000.0;
  d["pressure_amplitude"] = 50.0;
  d["theta_mean"] = 1e-2;
  d["theta_amplitude"] = 0.3;
  d["t_end"] = 30.0;  // steady: the cap of the march; unsteady: the time of comparison
  d["steady_interval"] = 0.5;
  d["steady_tol"] = 2e-3;
  d["steady"] = true;
  d["solids_convection"] = "flux";
  d["solids_viscous"] = "lagged";
  d["solids_stress"] = "full";  // the solver's default (grid2d.hpp); laplacian: div(mu_s grad u) alone
  d["convection"] = true;
  d["viscous"] = true;
  d["drag"] = true;
  d["theta_iteration"] = "converged";
  d["courant"] = 0.9;
  d["u_ref"] = 0.1;
  d["grid_ladder"] = {16, 32, 64};
  d["tol_order"] = 0.2;
  d["tol_budget"] = 1e-10;
  return {"tfm_mms_2d_full",
          "two-fluid 2D manufactured solution of the full system (alpha_s, u_s, v_s, u_g, v_g, p, theta) in a closed "
          "box: observed spatial order on a grid ladder",
          d, run_tfm_mms2d_full};
}

}  // namespace ktgf::harness::run
