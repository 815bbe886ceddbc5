// The 2D bed: face predictors of both phases, the pressure projection and the solids-fraction
// correction (one momentum step; see grid2d.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "grid2d_detail.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"

namespace ktgf::solver::tfm {

using detail::FluxConv;
using detail::tvd;


void Grid2D::momentum_step(double dt) {
  const int nx = s_.nx, ny = s_.ny;
  const auto NX = std::size_t(nx), NY = std::size_t(ny), NXF = NX + 1;
  const auto nc = NX * NY;
  const Bdf bc = bdf_coefficients(dt);
  const bool bdf2 = bc.c2 != 0.0;
  const double c0 = bc.c0, rg = s_.rho_g, rs = s_.rho_s, U = s_.u_inlet;
  // the old-level part of the inertia, c0 u^n (BE) or c1 u^n - c2 u^{n-1} (BDF2)
  auto told = [&](const std::vector<double>& u, const std::vector<double>& up, std::size_t F) {
    return bdf2 ? bc.c1 * u[F] - bc.c2 * up[F] : c0 * u[F];
  };
  const Grid2DSources& sr = src_;
  const bool have_src = bool(s_.sources);
  const bool visc = s_.viscous;
  const bool jj = s_.solids_johnson_jackson;
  const double gas_wall = s_.gas_no_slip ? 2.0 : 0.0, sol_wall = s_.solids_no_slip && !jj ? 2.0 : 0.0;
  auto xf = [&](int i, int j) { return std::size_t(i) + NXF * std::size_t(j); };
  auto yf = [&](int i, int j) { return std::size_t(i) + NX * std::size_t(j); };
  auto A = [&](int i, int j) { return alpha_[cell(i, j)]; };
  // x-periodic: faces i = 0 .. nx-1 are the unknowns (face nx is face 0), cell and face indices wrap
  const bool per = s_.periodic_x;
  const int i_first = per ? 0 : 1;
  auto wc = [&](int i) { return per ? wrap_i(i) : i; };
  auto xfw = [&](int i, int j) { return xf(per ? wrap_i(i) : i, j); };
  // moving bottom/top walls of the x-velocities: the no-slip factor (2: ghost 2 U_w - u) per phase
  const bool mwalls = s_.moving_walls;
  const double gas_ywall = y_wall_factor(false), sol_ywall = y_wall_factor(true);

  // Face arrays (x-faces then y-faces): predictors, sensitivities, fractions.
  const std::size_t nxf = ug_.size(), nyf = vg_.size();
  // scratch buffers kept between steps (no allocation per step)
  if (work_.size() < 80) work_.resize(80);
  int next_buf = 0;
  auto buf = [&](std::size_t n) -> std::vector<double>& {
    auto& v = work_[std::size_t(next_buf++)];
    v.assign(n, 0.0);
    return v;
  };
  auto &ugx = buf(nxf), &usx = buf(nxf), &cgx = buf(nxf), &csx = buf(nxf), &agx = buf(nxf), &asx = buf(nxf),
       &cfx = buf(nxf);
  auto &ugy = buf(nyf), &usy = buf(nyf), &cgy = buf(nyf), &csy = buf(nyf), &agy = buf(nyf), &asy = buf(nyf),
       &cfy = buf(nyf);
  // Solids convection (solids_flux_convection) is upwind in the continuity's solids volume fluxes
  // q = alpha_s' u_s (TVD donor fractions, previous velocities): the control volume of a face spans
  // the half cells on both sides, and its boundary fluxes are the means of the cell fluxes there
  // (along the normal: the mean of the face's own q and the upstream face's q, at the cell centre
  // between them; across: the mean of the two crossing faces' q), so the control volumes' mass
  // balances are the half sums of the cells' continuity. Momentum enters with the inflow, from the
  // upstream face: rho_s sum_in Q (u_f - u_up) / d, the non-conservative form derived from the
  // conservative one by subtracting that continuity, so the sum over the domain telescopes (up to the
  // one-step lag of the fluxes). A face whose donor cells are empty carries Q = 0: the ghost velocity
  // of the empty faces above a bed surface does not push on it (the plain alpha u.grad u did, as in
  // the 1D column, column.cpp). Measured with MomentumBudget2D on tfm_bubbling_bed (time mean over
  // 1-3 s): inertia - convection - d(momentum)/dt = +0.02 % of the weight at 15 x 100 (plain form:
  // +2.7 %; the 1D column's "own upstream flux" along the normal, as first written here: +0.6 %).
  // periodic_x: the fluxes and stencils wrap.
  // Budget bookkeeping (MomentumBudget2D, SolidsConvectionX2D): the face equation is
  // (M^{n+1} u^{n+1} - M^n u^n) / dt + sum of the boundary fluxes = forces, M^{n+1} = M^n + dt (in - out).
  // The convection is the flux sum alone (bc_sb - (bc_sd - bc_sm) u^{n+1}); the mass change bc_sm u^{n+1}
  // is the inertia's. Booked with the convection (the former bookkeeping), the domain sum was -sum u dM/dt,
  // the advective form's, which no wall condition makes vanish in an unsteady bed: -1.6 % of the
  // weight in tfm_bubbling_bed_openfoam (no-slip solids walls, 1-2 s), -0.27 % with free-slip walls,
  // -1.3 % in tfm_bubbling_bed (1.5-2 s), all of it in the bed's interior (wall columns 3 %), none a
  // boundary flux. The flux sum telescopes to the flux through the bottom row's centres (+0.007 % /
  // +0.009 %; the walls are not crossed) to round-off (test_grid2d_momentum.cpp), and the step is
  // unchanged. What is left of the non-conservation, inertia - convection - d(momentum)/dt = +0.19-
  // 0.20 % in all three runs, is the one-step lag: the control volumes' predicted mass (fluxes of the
  // step's start velocities) differs from the continuity's (its end velocities) by dt div(alpha' dv).
  // Grid2DSetup::solids_carried_mass (off by default) removes it: the next step starts from the
  // predicted mass's momentum.
  // Time level (issue 5; detail::FluxConv): the former form, implicit in the face's own velocity and
  // explicit in the upstream ones (solids_flux_explicit = false, scene key flux_implicit), solves
  // (1 + sigma) d_t u + u.grad u with sigma = Q dt / (alpha_s d) ~ the Courant number, so at a fixed
  // Courant number it is neither explicit nor implicit upwind and the unsteady manufactured solution
  // (tfm_mms_2d_full, steady = false, courant 0.4, viscous off) stops converging: 32 -> 64 orders
  // -0.24 (alpha_s), 0.07 (u_s), -0.77 (u_g). The default is the explicit conservative upwind with
  // the predicted control-volume mass, (M^{n+1} u^{n+1} - M^n u^n) / dt + out u^n - in u_up^n,
  // M^{n+1} = M^n + dt (in - out): the mass change on the diagonal, the convection on the right;
  // a convex combination of u^n and the upstream u^n while alpha_s / dt >= out (else, a near-empty
  // face or a TVD overshoot, that face takes the former form). Same test: 0.74 / 0.84 / 1.02 / 0.91
  // / 1.00 / 0.82 / 0.79 (alpha_s, u_s, v_s, u_g, v_g, p, theta); the steady state is the same.
  const bool flux_conv = s_.convection && s_.solids_flux_convection;
  const bool flux_explicit = s_.solids_flux_explicit;
  // solids_viscous_implicit: the solids viscous neighbours implicit (one 5-point solve per face
  // grid, grid2d_facesolve.cpp) and the projection incremental (old pressure gradient in the
  // predictor, the correction on the increment); the faces' rows are stored and eliminated after
  // the solve
  const bool vimp = visc && s_.solids_viscous_implicit;
  const bool inc = vimp;
  // Solids bulk viscosity (closures.bulk_viscosity; lam_ filled by closures_step): the solids stress
  // gains lambda_s (div u_s) I, cell-centred like P. Its force at a face is the normal difference of
  // lambda_s div u_s; div u_s = du/dx + dv/dy of the cell. The part along the face's own velocity
  // component, d/dx (lambda du/dx) at an x-face, has the form of the viscous Laplacian's normal
  // direction, so it is discretised with it: lambda_s added to the cell viscosities of the normal
  // neighbours (own coefficient implicit, neighbours explicit, the same lag correction; with
  // solids_viscous_implicit the same couplings enter the face solve, which stays symmetric: the pair
  // of faces around a cell couples through that cell's lambda). The cross part, d/dx (lambda dv/dy),
  // is explicit at the old level: both faces of a cell see the same lambda dv/dy, so its domain sum
  // telescopes exactly. The Laplacian form of the shear stress (no transpose, no -2/3 mu div u: the
  // stress as it was) is unchanged; the bulk term is the whole lambda_s tr(D) I of the Lun stress.
  const bool bulk = visc && !lam_.empty();
  // Full solids stress (solids_full_stress): div(mu (grad u + grad u^T - 2/3 div u I)) where the
  // Laplacian form has div(mu grad u). At an x-face the difference is d/dx(mu/3 du/dx) (normal part:
  // mu_s/3 joins the viscous Laplacian's normal coefficients, as lambda_s does, so its stiff part is
  // treated like the Laplacian's) plus the cross parts -2/3 d/dx(mu dv/dy) + d/dy(mu dv/dx), explicit
  // at the old level: cell and corner stresses differenced across the face, so their domain sum
  // telescopes to the bottom / top rows (u_s = 0 along a side wall: nothing at the walls). At a y-face
  // likewise with x and y swapped; with lagged neighbours the cross parts get a stabilising
  // pseudo-mass S (the x-face code; why: the note on Grid2DSetup::solids_full_stress). (All explicit,
  // the normal part made the small bubbling box grow x1.75 per step.) third = 0 when off: bit-identical.
  const bool full_stress = visc && s_.solids_full_stress;
  const double third = full_stress ? 1.0 / 3.0 : 0.0;
  if (full_stress) {
    fs_bottom_.assign(NX, 0.0);
    fs_top_.assign(NX, 0.0);
    fs_face_.assign(nyf, 0.0);
  }
  auto &rag_x = buf(nxf), &ras_x = buf(nxf), &rbg_x = buf(nxf), &rbs_x = buf(nxf), &rbe_x = buf(nxf),
       &rfr_x = buf(nxf);
  auto &rag_y = buf(nyf), &ras_y = buf(nyf), &rbg_y = buf(nyf), &rbs_y = buf(nyf), &rbe_y = buf(nyf),
       &rfr_y = buf(nyf);
  const int nxu = per ? nx : nx - 1;  // x-face unknowns per row
  if (vimp) {
    vx_.resize(nxu, ny);
    vx_.periodic_x = per;
    vy_.resize(nx, ny - 1);
    vy_.periodic_x = per;
    vfx_.resize(std::size_t(std::max(nxu, 0)) * NY);
    vfy_.resize(NX * (NY - 1));
  }
  // incremental projection: the predictor's pressure pe = p^n + (dt / dt_prev) (p^n - p^{n-1})
  // (linear extrapolation: the increment and so the splitting error of the local correction are
  // O(dt^2); the first step of a run from p^n alone)
  auto& pe = buf(nc);
  if (inc) {
    const bool ex = have_prev_ && p_m1_.size() == nc && dt_prev_ > 0;
    const double w = ex ? dt / dt_prev_ : 0.0;
    for (std::size_t c = 0; c < nc; ++c) pe[c] = ex ? p_[c] + w * (p_[c] - p_m1_[c]) : p_[c];
    p_m1_ = p_;
  }
  auto kx = [&](int i, int j) { return std::size_t(i - i_first) + std::size_t(nxu) * std::size_t(j); };
  auto ky = [&](int i, int j) { return std::size_t(i) + NX * std::size_t(j - 1); };
  auto &qx = buf(nxf), &qy = buf(nyf);
  const bool lag2 = flux_conv && have_prev_ && us_m1_.size() == nxf && vs_m1_.size() == nyf;
  auto &ones_x = buf(nxf), &ones_y = buf(nyf), &ug_n = buf(nxf), &us_n = buf(nxf), &vg_n = buf(nyf), &vs_n = buf(nyf);
  std::fill(ones_x.begin(), ones_x.end(), 1.0);
  std::fill(ones_y.begin(), ones_y.end(), 1.0);
  ug_n = ug_, us_n = us_, vg_n = vg_, vs_n = vs_;
  // Viscous stresses: div(mu grad u) with the face's own coefficient implicit and the neighbours
  // explicit (stable for any mu). Alone, that is not conservative: a pair of faces exchanges
  // mu (u_n^n - u_f^{n+1}) and mu (u_f^n - u_n^{n+1}), which sum to -mu (du_f + du_n), so over the
  // domain the viscous force is -sum D (u^{n+1} - u^n) (D = the sum of the neighbour coefficients):
  // a pseudo-mass D dt per face, up to mu dt / (rho_s alpha_s d^2) ~ 1-2 of the real mass with the
  // frictional viscosity (mu_max 100 Pa s). Where dense solids decelerate (landing, mu growing) it
  // pulls the bed down: measured -6.9 % of the weight in the time-mean momentum budget of the
  // 30 x 200 bubbling bed (-3.3 % at 15 x 100, -1.3 % at 15 x 100 with half the step: first order in
  // dt, and it grows with refinement at the fixed dt_max). The correction + D (u^n - u^{n-1}) (own
  // face, previous step) makes the pair's sum a second difference in time, -mu (d2u_f + d2u_n), which
  // telescopes: +0.2 % of the weight at 15 x 100. It is stable for any D (the two roots of
  // (a + D) z^2 - (a + 2D - lambda) z + D = 0, a = rho alpha / dt, lambda in [0, 2D], lie in the unit
  // disc) and vanishes at a steady state; the first step of a run goes without it. With D >> a the
  // roots of the checkerboard mode (lambda = 2D) approach the unit circle (|z|^2 = D / (a + D)), so
  // the correction leans on the damping of the implicit flux convection: with the plain (explicit)
  // convection the small bubbling box of test_grid2d_momentum.cpp went non-finite at 1.09 s. It is
  // therefore on with solids_flux_convection only; the plain form keeps the uncorrected viscous lag.
  // On near-empty faces (face alpha_s < 0.01) the correction is capped, C = min(D, (a + D) / 2) (a =
  // rho alpha c0, the face's own inertia): with C in [0, D] the roots of (a + D) z^2 - (a + D - lambda
  // + C) z + C = 0 stay in the unit disc (Jury: p(1) = lambda >= 0, p(-1) = 2 (a + D + C) - lambda > 0,
  // C < a + D) and the checkerboard mode is damped at least by |z|^2 = C / (a + D) <= 1/2. Uncapped,
  // those faces (the dilute viscosity does not vanish with alpha_s, so D >> a) kept their checkerboard
  // noise almost undamped: the half-size bubbling bed on 24 x 80 took 66966 steps for 1.5 s instead of
  // 3000 (the CFL on ~85 m/s face velocities) with alpha_s down to -4.8e-4. Their momentum is
  // negligible, so the cap costs the budget nothing; the dense faces keep the whole correction (a
  // cap there too, with D ~ 3 a on fine grids, left dp / weight +1.8 % in the 1 mm DEM-match bed:
  // 1.018 vs 0.985 uncapped, 0.990 with the cap on near-empty faces only). Measured dp / weight with
  // it: 30 x 200 0.998 (statistics 1-4 s), half-size 24 x 80 0.980 (0.5-1.5 s, 3044 steps), DEM-match
  // quick 0.990. With the explicit conservative flux convection (above; the lag correction then no
  // longer has the implicit convection's damping) the same beds still run: half-size 24 x 80 0.983
  // in 3061 steps, 15 x 100 0.999, DEM-match at cfl 0.3 0.990, min alpha_s >= -2e-14.
  // The lag correction leaves D dt^2 d_tt u (not vanishing at a fixed Courant number);
  // solids_viscous_implicit removes the lag of the solids instead: grid2d_facesolve.cpp.
  constexpr double lag_alpha_full = 0.01;  // faces at or above it keep the whole correction
  auto lagc = [&](double nb, const std::vector<double>& u, const std::vector<double>& um1, std::size_t F, double mass,
                  double alpha) {
    if (!lag2) return 0.0;
    const double c = alpha >= lag_alpha_full ? nb : std::min(nb, 0.5 * (mass + nb));
    return c * (u[F] - um1[F]);
  };
  // per y-face parts of the momentum budget (MomentumBudget2D): old-level inertia, and the
  // convection / viscous terms as (explicit part) - (implicit coefficient) x v_new
  auto &bo_g = buf(nyf), &bo_s = buf(nyf), &bc_g = buf(nyf), &bc_sd = buf(nyf), &bc_sb = buf(nyf), &bv_gd = buf(nyf),
       &bv_gb = buf(nyf), &bv_sd = buf(nyf), &bv_sb = buf(nyf);
  // flux-form solids convection per face (both face grids), for the budgets: the control volume's
  // predicted mass change rho_s (in - out) / V (cm), whether the face took the implicit-own fallback
  // (fb), and the flux through the ends of the budgets' domains (the first / last row or column of
  // cell centres): the inflowing momentum (e*i) and the outflow weight (e*o, times the face's velocity)
  auto &bc_sm = buf(nyf), &bc_fb = buf(nyf), &bc_ebi = buf(nyf), &bc_ebo = buf(nyf), &bc_eti = buf(nyf),
       &bc_eto = buf(nyf);
  auto &bcx_b = buf(nxf), &bcx_d = buf(nxf), &bcx_m = buf(nxf), &bcx_fb = buf(nxf), &bcx_ewi = buf(nxf),
       &bcx_ewo = buf(nxf), &bcx_eei = buf(nxf), &bcx_eeo = buf(nxf);
  // Grid2DSetup::solids_carried_mass (flux form, backward Euler): the old-level solids momentum of a
  // face is the one the previous step conserved, its predicted control-volume mass (mc*_) times u^n,
  // where that mass is within [1/2, 2] of the face's alpha_s and alpha_s >= 0.01 (else alpha_s'
  // mean, as without the option); mp*: this step's predicted masses (per rho_s)
  const bool carry = flux_conv && s_.solids_carried_mass && !bdf2;
  const bool have_carry = carry && have_prev_ && mcx_.size() == nxf && mcy_.size() == nyf;
  auto carried = [&](const std::vector<double>& mc, std::size_t F, double as) {
    if (!have_carry || as < 0.01) return as;
    const double m = mc[F];
    return m >= 0.5 * as && m <= 2.0 * as ? m : as;
  };
  auto &mpx = buf(nxf), &mpy = buf(nyf);
  auto end_flux = [&](double q, double d, double u_up, double& in, double& out) {
    if (q > 0) in += rs * q / d * u_up;
    else out -= rs * q / d;
  };
  if (flux_conv) {
    for (int j = 0; j < ny; ++j) {
      for (int i = i_first; i < nx; ++i) {
        auto line = [&](int k) { return A(wc(k), j); };
        qx[xf(i, j)] = std::max(tvd(line, nx, i - 1, us_[xf(i, j)] > 0, per), 0.0) * us_[xf(i, j)];
      }
      if (per) qx[xf(nx, j)] = qx[xf(0, j)];  // the east copy of the periodic face
    }
    for (int j = 1; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        auto line = [&](int k) { return A(i, k); };
        qy[yf(i, j)] = std::max(tvd(line, ny, j - 1, vs_[yf(i, j)] > 0), 0.0) * vs_[yf(i, j)];
      }
  }

  // the 2x2 partial elimination of one face: returns predictors and sensitivities
  struct Face {
    double ug, us, cg, cs, cf;
  };
  auto eliminate = [](double ag, double as, double a_g, double a_s, double beta, double b_g, double b_s, double agp,
                      double asp) {
    const double det = a_g * a_s - beta * beta;
    Face f;
    f.ug = (a_s * b_g + beta * b_s) / det;
    f.us = (beta * b_g + a_g * b_s) / det;
    f.cg = (a_s * ag + beta * as) / det;
    f.cs = (beta * ag + a_g * as) / det;
    // sensitivity of u_s to the solids-pressure gradient at fixed mixture flux (1D column's c_f)
    const double Aa = as * a_g + ag * beta, Bb = as * beta + ag * a_s;
    f.cf = ag / (Aa * asp / agp + Bb);
    return f;
  };

  // solids-pressure jump across a face, P -> N: the difference of p_s (conservative), or the mean
  // slope times the jump of alpha_s (OpenFOAM's form, Grid2DSetup::solids_pressure_slope_form)
  const bool slope_form = s_.solids_pressure_slope_form;
  auto dps = [&](std::size_t P, std::size_t N) {
    return slope_form ? 0.5 * (G_[P] + G_[N]) * (alpha_[N] - alpha_[P]) : P_[N] - P_[P];
  };

  // ---- x-faces (internal i = 1..nx-1; periodic: 0..nx-1) -----------------------------------
  for (int j = 0; j < ny; ++j)
    for (int i = i_first; i < nx; ++i) {
      const std::size_t F = xf(i, j), cl = cell(wc(i - 1), j), cr = cell(i, j);
      const double as = std::max(0.5 * (alpha_[cl] + alpha_[cr]), s_.alpha_floor), ag = 1.0 - as;
      const double beta = 0.5 * (beta_[cl] + beta_[cr]);
      double a_g = rg * ag * c0 + beta, a_s = rs * as * c0 + beta;
      const double asc = carried(mcx_, F, as);
      double b_g = rg * ag * told(ug_, ug_prev_, F), b_s = rs * asc * told(us_, us_prev_, F) - dps(cl, cr) / dx_;
      if (inc) {  // incremental projection: the old gas pressure gradient
        const double gp = (pe[cr] - pe[cl]) / dx_;
        b_g -= ag * gp, b_s -= as * gp;
      }
      if (have_src) {
        if (!sr.gas_x.empty()) b_g += sr.gas_x[F];
        if (!sr.solids_x.empty()) b_s += sr.solids_x[F];
      }
      // convection u du/dx + v du/dy, first-order upwind, explicit
      auto conv = [&](const std::vector<double>& u, const std::vector<double>& v) {
        const double uf = u[F];
        const double vf = 0.25 * (v[yf(wc(i - 1), j)] + v[yf(i, j)] + v[yf(wc(i - 1), j + 1)] + v[yf(i, j + 1)]);
        const double dudx = uf > 0 ? (uf - u[xfw(i - 1, j)]) / dx_ : (u[xf(i + 1, j)] - uf) / dx_;
        double dudy = 0;
        if (vf > 0 && j > 0) dudy = (uf - u[xf(i, j - 1)]) / dy_;
        else if (vf < 0 && j + 1 < ny) dudy = (u[xf(i, j + 1)] - uf) / dy_;
        return uf * dudx + vf * dudy;
      };
      if (s_.convection) {
        b_g -= rg * ag * conv(ug_, vg_);
        if (!flux_conv) b_s -= rs * as * conv(us_, vs_);
      }
      if (flux_conv) {
        FluxConv fc;
        const double qw = 0.5 * (qx[xfw(i - 1, j)] + qx[F]), qe = -0.5 * (qx[xf(i + 1, j)] + qx[F]);
        fc.in(qw, dx_, us_[xfw(i - 1, j)]);
        fc.in(qe, dx_, us_[xf(i + 1, j)]);
        if (j > 0) fc.in(0.5 * (qy[yf(wc(i - 1), j)] + qy[yf(i, j)]), dy_, us_[xf(i, j - 1)]);
        if (j + 1 < ny) fc.in(-0.5 * (qy[yf(wc(i - 1), j + 1)] + qy[yf(i, j + 1)]), dy_, us_[xf(i, j + 1)]);
        const auto [d, b] = fc.terms(as * c0, us_[F], flux_explicit);
        a_s += rs * d;
        b_s += rs * b;
        bcx_b[F] = rs * b, bcx_d[F] = rs * d, bcx_m[F] = rs * (fc.w_in - fc.w_out);
        bcx_fb[F] = fc.explicit_taken(as * c0, flux_explicit) ? 0.0 : 1.0;
        if (carry) mpx[F] = as + d / c0;
        if (!per && i == 1) end_flux(qw, dx_, us_[xf(0, j)], bcx_ewi[F], bcx_ewo[F]);
        if (!per && i + 1 == nx) end_flux(qe, dx_, us_[xf(nx, j)], bcx_eei[F], bcx_eeo[F]);
      }
      if (visc) {
        // div(mu grad u): east/west cell viscosities, north/south corner means; top/bottom zero gradient
        auto lap = [&](const std::vector<double>& u, double mw, double me, double ms, double mn, double& diag) {
          double s = me * u[xf(i + 1, j)] / (dx_ * dx_) + mw * u[xfw(i - 1, j)] / (dx_ * dx_);
          diag += (me + mw) / (dx_ * dx_);
          if (j + 1 < ny) {
            s += mn * u[xf(i, j + 1)] / (dy_ * dy_);
            diag += mn / (dy_ * dy_);
          }
          if (j > 0) {
            s += ms * u[xf(i, j - 1)] / (dy_ * dy_);
            diag += ms / (dy_ * dy_);
          }
          return s;
        };
        const double mg = s_.mu_g * ag;
        double dg = 0, ds = 0;
        b_g += lap(ug_, mg, mg, mg, mg, dg);
        {
          double dummy = 0;
          b_g += lagc(lap(ones_x, mg, mg, mg, mg, dummy), ug_, ug_m1_, F, rg * ag * c0, 1.0);
        }
        auto corner = [&](int jj) {
          if (jj < 0 || jj >= ny) return 0.0;
          return 0.25 * (mus_[cell(wc(i - 1), jj)] + mus_[cell(i, jj)] +
                         mus_[cell(wc(i - 1), std::clamp(jj + 1, 0, ny - 1))] + mus_[cell(i, std::clamp(jj + 1, 0, ny - 1))]);
        };
        // normal-direction coefficients: mu_s, plus lambda_s with the bulk viscosity
        const double mxl = (bulk ? mus_[cl] + lam_[cl] : mus_[cl]) + third * mus_[cl],
                     mxr = (bulk ? mus_[cr] + lam_[cr] : mus_[cr]) + third * mus_[cr];
        const double cs = corner(j - 1), cn = corner(j);  // the face's south / north corner viscosities
        const double nb_s = lap(us_, mxl, mxr, cs, cn, ds);
        // full stress, lagged neighbours: the explicit cross coupling to v_s (below) gets the pseudo-mass
        // S (u^n - u^{n+1}) with S half its row sum of |coefficients| (per unknown v_s: bulk and -2/3 mu
        // normal parts with the corner shear), so that the split stays stable for any dt (the note on
        // Grid2DSetup::solids_full_stress); the lag correction takes it with the neighbours' sum
        double S = 0;
        if (full_stress && !vimp) {
          const double kr = (bulk ? lam_[cr] : 0.0) - 2.0 / 3.0 * mus_[cr], kl = (bulk ? lam_[cl] : 0.0) - 2.0 / 3.0 * mus_[cl];
          S = 0.5 * ((j + 1 < ny ? std::abs(kr + cn) + std::abs(kl + cn) : 0.0) + (j > 0 ? std::abs(kr + cs) + std::abs(kl + cs) : 0.0)) /
              (dx_ * dy_);
          ds += S;
          b_s += S * us_[F];
        }
        if (vimp) {  // the neighbours go to the face solve
          const std::size_t k = kx(i, j);
          vfx_[k] = F;
          vx_.east[k] = i + 1 < nx || per ? mxr / (dx_ * dx_) : 0.0;
          vx_.north[k] = j + 1 < ny ? cn / (dy_ * dy_) : 0.0;
        } else {
          b_s += nb_s;
          double dummy = 0;
          b_s += lagc(lap(ones_x, mxl, mxr, cs, cn, dummy) + S, us_, us_m1_, F, rs * as * c0, as);
        }
        if (bulk)  // the cross part d/dx (lambda_s dv_s/dy), explicit (v_s = 0 on the bottom and top faces)
          b_s += (lam_[cr] * (vs_[yf(i, j + 1)] - vs_[yf(i, j)]) -
                  lam_[cl] * (vs_[yf(wc(i - 1), j + 1)] - vs_[yf(wc(i - 1), j)])) /
                 (dx_ * dy_);
        if (full_stress) {  // the cross parts -2/3 d/dx(mu dv/dy) + d/dy(mu dv/dx), explicit
          const int il = wc(i - 1);
          auto dvdy = [&](int ii) { return (vs_[yf(ii, j + 1)] - vs_[yf(ii, j)]) / dy_; };
          b_s += -2.0 / 3.0 * (mus_[cr] * dvdy(i) - mus_[cl] * dvdy(il)) / dx_ +
                 (cn * (vs_[yf(i, j + 1)] - vs_[yf(il, j + 1)]) - cs * (vs_[yf(i, j)] - vs_[yf(il, j)])) /
                     (dx_ * dy_);
        }
        if (mwalls && (j == 0 || j + 1 == ny)) {
          // the moving wall half a cell away: flux f mu (U_w - u) / dy, f = 2 no-slip, 0 free slip
          const double uw = j == 0 ? s_.u_wall_bottom : s_.u_wall_top;
          const double kg = gas_ywall * mg / (dy_ * dy_), ks = sol_ywall * 0.5 * (mus_[cl] + mus_[cr]) / (dy_ * dy_);
          dg += kg, b_g += kg * uw;
          ds += ks, b_s += ks * uw;
        }
        a_g += dg;
        a_s += ds;
      }
      if (mwalls && jj && (j == 0 || j + 1 == ny)) {
        // Johnson-Jackson partial slip on the moving wall: tau_w = c (u_s - U_w), implicit in u_s
        const double cw = jj_wall_coefficient(cl, cr) / dy_;
        a_s += cw;
        b_s += cw * (j == 0 ? s_.u_wall_bottom : s_.u_wall_top);
      }
      // TVD face fractions upwind of the previous velocities
      auto line = [&](int k) { return A(wc(k), j); };
      const double asp = std::max(tvd(line, nx, i - 1, us_[F] > 0, per), 0.0);
      const double agp = 1.0 - std::max(tvd(line, nx, i - 1, ug_[F] > 0, per), 0.0);
      agx[F] = agp, asx[F] = asp;
      if (vimp) {
        rag_x[F] = a_g, ras_x[F] = a_s, rbg_x[F] = b_g, rbs_x[F] = b_s, rbe_x[F] = beta, rfr_x[F] = as;
        continue;
      }
      const Face f = eliminate(ag, as, a_g, a_s, beta, b_g, b_s, agp, asp);
      ugx[F] = f.ug, usx[F] = f.us, cgx[F] = f.cg, csx[F] = f.cs, cfx[F] = f.cf;
    }

  // ---- y-faces (internal j = 1..ny-1, and the top face j = ny for the gas) ------------------
  for (int j = 1; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t F = yf(i, j);
      const bool top = j == ny;
      const std::size_t cb = cell(i, j - 1), ct = top ? cb : cell(i, j);
      const double as = std::max(0.5 * (alpha_[cb] + alpha_[ct]), s_.alpha_floor), ag = 1.0 - as;
      const double beta = 0.5 * (beta_[cb] + beta_[ct]);
      double a_g = rg * ag * c0 + beta, a_s = rs * as * c0 + beta;
      double b_g = rg * ag * (told(vg_, vg_prev_, F) - s_.g);
      const double asc = top ? as : carried(mcy_, F, as);
      // (asc == as, always without solids_carried_mass: the former expression, so bit-identical)
      double b_s = (asc != as ? rs * asc * told(vs_, vs_prev_, F) - rs * as * s_.g
                              : rs * as * (told(vs_, vs_prev_, F) - s_.g)) -
                   (top ? 0.0 : dps(cb, ct) / dy_);
      if (inc) {  // incremental projection: the old gas pressure gradient (top: p = 0 on the face)
        const double gp = top ? (0.0 - pe[cb]) / (0.5 * dy_) : (pe[ct] - pe[cb]) / dy_;
        b_g -= ag * gp, b_s -= top ? 0.0 : as * gp;
      }
      bo_g[F] = rg * ag * told(vg_, vg_prev_, F);
      bo_s[F] = rs * asc * told(vs_, vs_prev_, F);
      if (have_src) {
        if (!sr.gas_y.empty()) b_g += sr.gas_y[F];
        if (!sr.solids_y.empty() && !top) b_s += sr.solids_y[F];
      }
      auto conv = [&](const std::vector<double>& u, const std::vector<double>& v) {
        const double vf = v[F];
        const int jt = std::min(j, ny - 1);
        const double uf = 0.25 * (u[xf(i, j - 1)] + u[xf(i + 1, j - 1)] + u[xf(i, jt)] + u[xf(i + 1, jt)]);
        double dvdy;
        if (vf > 0) dvdy = (vf - v[yf(i, j - 1)]) / dy_;
        else dvdy = top ? 0.0 : (v[yf(i, j + 1)] - vf) / dy_;
        double dvdx = 0;
        if (uf > 0 && (i > 0 || per)) dvdx = (vf - v[yf(wc(i - 1), j)]) / dx_;
        else if (uf < 0 && (i + 1 < nx || per)) dvdx = (v[yf(wc(i + 1), j)] - vf) / dx_;
        return vf * dvdy + uf * dvdx;
      };
      if (s_.convection) {
        bc_g[F] = -rg * ag * conv(ug_, vg_);
        b_g += bc_g[F];
        if (!top && !flux_conv) {
          bc_sb[F] = -rs * as * conv(us_, vs_);
          b_s += bc_sb[F];
        }
      }
      if (flux_conv && !top) {
        {
          FluxConv fc;
          const double qs = 0.5 * (qy[yf(i, j - 1)] + qy[F]), qn = -0.5 * (qy[yf(i, j + 1)] + qy[F]);
          fc.in(qs, dy_, vs_[yf(i, j - 1)]);
          fc.in(qn, dy_, vs_[yf(i, j + 1)]);
          if (i > 0 || per) fc.in(0.5 * (qx[xf(i, j - 1)] + qx[xf(i, j)]), dx_, vs_[yf(wc(i - 1), j)]);
          if (i + 1 < nx || per) fc.in(-0.5 * (qx[xf(i + 1, j - 1)] + qx[xf(i + 1, j)]), dx_, vs_[yf(wc(i + 1), j)]);
          const auto [d, b] = fc.terms(as * c0, vs_[F], flux_explicit);
          a_s += rs * d;
          b_s += rs * b;
          bc_sd[F] = rs * d;
          bc_sb[F] = rs * b;
          bc_sm[F] = rs * (fc.w_in - fc.w_out);
          bc_fb[F] = fc.explicit_taken(as * c0, flux_explicit) ? 0.0 : 1.0;
          if (carry) mpy[F] = as + d / c0;
          if (j == 1) end_flux(qs, dy_, vs_[yf(i, 0)], bc_ebi[F], bc_ebo[F]);
          if (j + 1 == ny) end_flux(qn, dy_, vs_[yf(i, ny)], bc_eti[F], bc_eto[F]);
        }
      }
      if (visc) {
        // north/south: cell viscosities; east/west: corner means, or the wall (ghost -v: 2 mu / dx^2)
        auto lap = [&](const std::vector<double>& v, double ms, double mn, double mw, double me, double wall,
                       double& diag) {
          double s = 0;
          if (!top) {
            s += mn * v[yf(i, j + 1)] / (dy_ * dy_);
            diag += mn / (dy_ * dy_);
          }
          s += ms * v[yf(i, j - 1)] / (dy_ * dy_);
          diag += ms / (dy_ * dy_);
          if (i + 1 < nx || per) {
            s += me * v[yf(wc(i + 1), j)] / (dx_ * dx_);
            diag += me / (dx_ * dx_);
          } else diag += wall * me / (dx_ * dx_);
          if (i > 0 || per) {
            s += mw * v[yf(wc(i - 1), j)] / (dx_ * dx_);
            diag += mw / (dx_ * dx_);
          } else diag += wall * mw / (dx_ * dx_);
          return s;
        };
        const double mg = s_.mu_g * ag;
        double dg = 0;
        {
          double dummy = 0;
          bv_gb[F] = lap(vg_, mg, mg, mg, mg, gas_wall, dg) +
                     lagc(lap(ones_y, mg, mg, mg, mg, gas_wall, dummy), vg_, vg_m1_, F, rg * ag * c0, 1.0);
        }
        b_g += bv_gb[F];
        a_g += dg;
        bv_gd[F] = dg;
        if (!top) {
          auto corner = [&](int ii) {
            const int i0 = per ? wrap_i(ii) : std::clamp(ii, 0, nx - 1), i1 = per ? wrap_i(ii + 1) : std::clamp(ii + 1, 0, nx - 1);
            return 0.25 * (mus_[cell(i0, j - 1)] + mus_[cell(i1, j - 1)] + mus_[cell(i0, j)] + mus_[cell(i1, j)]);
          };
          double ds = 0;
          {
            const double mw = i > 0 || per ? corner(i - 1) : mus_[cb], me = i + 1 < nx || per ? corner(i) : mus_[cb];
            // normal-direction coefficients: mu_s, plus lambda_s with the bulk viscosity
            const double myb = (bulk ? mus_[cb] + lam_[cb] : mus_[cb]) + third * mus_[cb],
                         myt = (bulk ? mus_[ct] + lam_[ct] : mus_[ct]) + third * mus_[ct];
            double dummy = 0;
            const double nb_s = lap(vs_, myb, myt, mw, me, sol_wall, ds);
            double S = 0;  // full stress, lagged neighbours: the pseudo-mass of the cross coupling (x-faces)
            if (full_stress && !vimp) {
              const double kt = (bulk ? lam_[ct] : 0.0) - 2.0 / 3.0 * mus_[ct], kb = (bulk ? lam_[cb] : 0.0) - 2.0 / 3.0 * mus_[cb];
              S = 0.5 * ((i + 1 < nx || per ? std::abs(kt + me) + std::abs(kb + me) : 0.0) +
                         (i > 0 || per ? std::abs(kt + mw) + std::abs(kb + mw) : 0.0)) /
                  (dx_ * dy_);
              ds += S;
            }
            if (vimp) {  // the neighbours go to the face solve (bv_sb: their sum, added after it)
              const std::size_t k = ky(i, j);
              vfy_[k] = F;
              vy_.north[k] = j + 1 < ny ? myt / (dy_ * dy_) : 0.0;
              vy_.east[k] = i + 1 < nx || per ? me / (dx_ * dx_) : 0.0;
              bv_sb[F] = 0.0;
            } else
              bv_sb[F] = nb_s + S * vs_[F] + lagc(lap(ones_y, myb, myt, mw, me, sol_wall, dummy) + S, vs_, vs_m1_, F, rs * as * c0, as);
            if (bulk)  // the cross part d/dy (lambda_s du_s/dx), explicit (periodic: the east copy of face 0)
              bv_sb[F] += (lam_[ct] * (us_[xf(i + 1, j)] - us_[xf(i, j)]) -
                           lam_[cb] * (us_[xf(i + 1, j - 1)] - us_[xf(i, j - 1)])) /
                          (dx_ * dy_);
          }
          if (full_stress) {  // the cross parts -2/3 d/dy(mu du/dx) + d/dx(mu du/dy), explicit
            auto dudx = [&](int jj) { return (us_[xf(i + 1, jj)] - us_[xf(i, jj)]) / dx_; };
            const double tb = -2.0 / 3.0 * mus_[cb] * dudx(j - 1), tt = -2.0 / 3.0 * mus_[ct] * dudx(j);
            const double mw = i > 0 || per ? corner(i - 1) : mus_[cb], me = i + 1 < nx || per ? corner(i) : mus_[cb];
            fs_face_[F] = (tt - tb) / dy_ + (me * (us_[xf(i + 1, j)] - us_[xf(i + 1, j - 1)]) -
                                             mw * (us_[xf(i, j)] - us_[xf(i, j - 1)])) / (dx_ * dy_);
            bv_sb[F] += fs_face_[F];
            if (j == 1) fs_bottom_[std::size_t(i)] = -tb * dx_;   // through the bottom row's centre
            if (j + 1 == ny) fs_top_[std::size_t(i)] = tt * dx_;  // through the top row's centre
          }
          b_s += bv_sb[F];
          a_s += ds;
          bv_sd[F] = ds;
        }
      }
      if (jj && !top && !per && (i == 0 || i + 1 == nx)) {
        const double cw = jj_wall_coefficient(cb, ct) / dx_;
        a_s += cw;
        bv_sd[F] += cw;
      }
      if (top) {
        // gas outlet: solids at rest on the face (a wall for them), gas momentum alone
        const double agp = 1.0 - alpha_[cb];
        ugy[F] = b_g / a_g;
        cgy[F] = ag / a_g;
        agy[F] = agp;
        continue;
      }
      auto line = [&](int k) { return A(i, k); };
      const double asp = std::max(tvd(line, ny, j - 1, vs_[F] > 0), 0.0);
      const double agp = 1.0 - std::max(tvd(line, ny, j - 1, vg_[F] > 0), 0.0);
      agy[F] = agp, asy[F] = asp;
      if (vimp) {
        rag_y[F] = a_g, ras_y[F] = a_s, rbg_y[F] = b_g, rbs_y[F] = b_s, rbe_y[F] = beta, rfr_y[F] = as;
        continue;
      }
      const Face f = eliminate(ag, as, a_g, a_s, beta, b_g, b_s, agp, asp);
      ugy[F] = f.ug, usy[F] = f.us, cgy[F] = f.cg, csy[F] = f.cs, cfy[F] = f.cf;
    }

  if (vimp) {
    // ---- the implicit solids viscous solves (grid2d_facesolve.cpp), then each face's elimination
    auto &nbx = buf(nxf), &nby = buf(nyf);
    last_v_iter_ = detail::solve_face_viscous(vx_, vpcg_, vfx_, {rag_x, ras_x, rbg_x, rbe_x}, rbs_x, us_, vrhs_,
                                              vsol_, vax_, nbx);
    last_v_iter_ += detail::solve_face_viscous(vy_, vpcg_, vfy_, {rag_y, ras_y, rbg_y, rbe_y}, rbs_y, vs_, vrhs_,
                                               vsol_, vax_, nby);
    for (const std::size_t F : vfx_) {
      const double as = rfr_x[F];
      const Face f = eliminate(1.0 - as, as, rag_x[F], ras_x[F], rbe_x[F], rbg_x[F], rbs_x[F], agx[F], asx[F]);
      ugx[F] = f.ug, usx[F] = f.us, cgx[F] = f.cg, csx[F] = f.cs, cfx[F] = f.cf;
    }
    for (const std::size_t F : vfy_) {
      const double as = rfr_y[F];
      const Face f = eliminate(1.0 - as, as, rag_y[F], ras_y[F], rbe_y[F], rbg_y[F], rbs_y[F], agy[F], asy[F]);
      ugy[F] = f.ug, usy[F] = f.us, cgy[F] = f.cg, csy[F] = f.cs, cfy[F] = f.cf;
      bv_sb[F] += nby[F];
    }
  } else
    last_v_iter_ = 0;

  auto spd_solve = [this](const Stencil5& a, const std::vector<double>& b, std::vector<double>& x, double tol,
                          int max_iter, double abs_floor) {
    return s_.pressure_solver == PressureSolver::multigrid ? mg_.solve(a, b, x, tol, max_iter, abs_floor)
                                                           : pcg_.solve(a, b, x, tol, max_iter, abs_floor);
  };
  // ---- pressure equation: sum_f T_f (p_c - p_nb) = -div(F*) -------------------------------
  auto& rhs = buf(nc);
  std::fill(pa_.diag.begin(), pa_.diag.end(), 0.0);
  std::fill(pa_.east.begin(), pa_.east.end(), 0.0);
  std::fill(pa_.north.begin(), pa_.north.end(), 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = i_first; i < nx; ++i) {
      const std::size_t F = xf(i, j), cl = cell(wc(i - 1), j), cr = cell(i, j);
      const double T = (agx[F] * cgx[F] + asx[F] * csx[F]) * dy_ / dx_;
      const double Fs = (agx[F] * ugx[F] + asx[F] * usx[F]) * dy_;
      pa_.diag[cl] += T;
      pa_.diag[cr] += T;
      pa_.east[cl] = T;
      rhs[cl] -= Fs;
      rhs[cr] += Fs;
    }
  for (int j = 1; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t F = yf(i, j), cb = cell(i, j - 1);
      if (j == ny) {
        const double T = agy[F] * cgy[F] * dx_ / (0.5 * dy_);
        pa_.diag[cb] += T;
        rhs[cb] -= agy[F] * ugy[F] * dx_;
        continue;
      }
      const std::size_t ct = cell(i, j);
      const double T = (agy[F] * cgy[F] + asy[F] * csy[F]) * dx_ / dy_;
      const double Fs = (agy[F] * ugy[F] + asy[F] * usy[F]) * dx_;
      pa_.diag[cb] += T;
      pa_.diag[ct] += T;
      pa_.north[cb] = T;
      rhs[cb] -= Fs;
      rhs[ct] += Fs;
    }
  for (int i = 0; i < nx; ++i) rhs[cell(i, 0)] += U * dx_;  // inlet gas flux
  // absolute floor of the residual scale: the inlet volume flux per cell (round-off of a quiet box)
  // incremental (vimp): the unknown is the increment p^{n+1} - p^n, from zero
  auto& dpv = buf(nc);
  std::vector<double>& pp = inc ? dpv : p_;
  last_p_iter_ = spd_solve(pa_, rhs, pp, s_.pressure_tol, 5000, std::max(U, 1e-3) * dx_ * std::sqrt(double(nc)));

  // ---- velocities from the pressure ---------------------------------------------------------
  for (int j = 0; j < ny; ++j)
    for (int i = i_first; i < nx; ++i) {
      const std::size_t F = xf(i, j);
      const double g = (pp[cell(i, j)] - pp[cell(wc(i - 1), j)]) / dx_;
      ug_[F] = ugx[F] - cgx[F] * g;
      us_[F] = usx[F] - csx[F] * g;
    }
  for (int j = 1; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t F = yf(i, j);
      if (j == ny) {
        vg_[F] = ugy[F] - cgy[F] * (0.0 - pp[cell(i, ny - 1)]) / (0.5 * dy_);
        vs_[F] = 0.0;
        continue;
      }
      const double g = (pp[cell(i, j)] - pp[cell(i, j - 1)]) / dy_;
      vg_[F] = ugy[F] - cgy[F] * g;
      vs_[F] = usy[F] - csy[F] * g;
    }
  if (inc)
    for (std::size_t c = 0; c < nc; ++c) p_[c] = pe[c] + dpv[c];
  for (int i = 0; i < nx; ++i) {
    vg_[yf(i, 0)] = U / (1.0 - alpha_[cell(i, 0)]);
    vs_[yf(i, 0)] = 0.0;
  }

  // ---- solids fraction correction: (I + G^1/2 L G^1/2) z = G^1/2 r ------------------------
  // BDF2: c0 alpha^{n+1} = c1 alpha^n - c2 alpha^{n-1} - div(m): the step dte = 1/c0 from the
  // extrapolated level (c1 alpha^n - c2 alpha^{n-1}) / c0 (BE: dte = dt from alpha^n)
  const double V = dx_ * dy_;
  auto &r = buf(nc), &sg = buf(nc), &tx = buf(nxf), &ty = buf(nyf);
  for (std::size_t c = 0; c < nc; ++c) sg[c] = std::sqrt(G_[c]);
  const double dte = bdf2 ? 1.0 / c0 : dt;
  if (bdf2)
    for (std::size_t c = 0; c < nc; ++c) r[c] = (bc.c1 * alpha_[c] - bc.c2 * alpha_prev_[c]) * dte - alpha_[c];
  if (have_src && !sr.solids_volume.empty())
    for (std::size_t c = 0; c < nc; ++c) r[c] += dte * sr.solids_volume[c];
  std::fill(ca_.east.begin(), ca_.east.end(), 0.0);
  std::fill(ca_.north.begin(), ca_.north.end(), 0.0);
  std::fill(ca_.diag.begin(), ca_.diag.end(), 1.0);
  for (int j = 0; j < ny; ++j)
    for (int i = i_first; i < nx; ++i) {
      const std::size_t F = xf(i, j), cl = cell(wc(i - 1), j), cr = cell(i, j);
      const double fl = asx[F] * us_[F] * dy_ * dte / V;
      r[cl] -= fl;
      r[cr] += fl;
      const double t = dte * asx[F] * cfx[F] * dy_ / (dx_ * V);
      tx[F] = t;
      ca_.diag[cl] += G_[cl] * t;
      ca_.diag[cr] += G_[cr] * t;
      ca_.east[cl] = sg[cl] * sg[cr] * t;
    }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t F = yf(i, j), cb = cell(i, j - 1), ct = cell(i, j);
      const double fl = asy[F] * vs_[F] * dx_ * dte / V;
      r[cb] -= fl;
      r[ct] += fl;
      const double t = dte * asy[F] * cfy[F] * dx_ / (dy_ * V);
      ty[F] = t;
      ca_.diag[cb] += G_[cb] * t;
      ca_.diag[ct] += G_[ct] * t;
      ca_.north[cb] = sg[cb] * sg[ct] * t;
    }
  auto& rhs_c = buf(nc);
  double rscale = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    rhs_c[c] = sg[c] * r[c];
    rscale = std::max(rscale, std::abs(r[c]));
  }
  for (std::size_t c = 0; c < nc; ++c) zc_[c] = 0.0;
  last_c_iter_ = spd_solve(ca_, rhs_c, zc_, 1e-12, 5000, 1e-30);
  // q = G dalpha = G^1/2 z; dalpha = r - L q
  auto &q = buf(nc), &dal = buf(nc);
  dal = r;
  for (std::size_t c = 0; c < nc; ++c) q[c] = sg[c] * zc_[c];
  for (int j = 0; j < ny; ++j)
    for (int i = i_first; i < nx; ++i) {
      const std::size_t F = xf(i, j), cl = cell(wc(i - 1), j), cr = cell(i, j);
      const double d = q[cr] - q[cl];
      dal[cl] += tx[F] * d;
      dal[cr] -= tx[F] * d;
      const double dus = -cfx[F] * d / dx_;
      us_[F] += dus;
      ug_[F] -= asx[F] * dus / agx[F];
    }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t F = yf(i, j), cb = cell(i, j - 1), ct = cell(i, j);
      const double d = q[ct] - q[cb];
      dal[cb] += ty[F] * d;
      dal[ct] -= ty[F] * d;
      const double dvs = -cfy[F] * d / dy_;
      vs_[F] += dvs;
      vg_[F] -= asy[F] * dvs / agy[F];
    }
  last_pk_faces_ = s_.packing_limiter ? limit_packing(dte, asx, agx, asy, agy, dal) : 0;
  for (std::size_t c = 0; c < nc; ++c) alpha_[c] += dal[c];
  if (per)
    for (int j = 0; j < ny; ++j) {  // the east copy of the periodic face
      ug_[xf(nx, j)] = ug_[xf(0, j)];
      us_[xf(nx, j)] = us_[xf(0, j)];
    }
  if (s_.theta_mode == ThetaMode::transport) {
    // the solids volume fluxes of the step (walls: zero), for the theta advection
    fsx_.assign(nxf, 0.0);
    fsy_.assign(nyf, 0.0);
    for (int j = 0; j < ny; ++j)
      for (int i = i_first; i < nx; ++i) fsx_[xf(i, j)] = asx[xf(i, j)] * us_[xf(i, j)];
    for (int j = 1; j < ny; ++j)
      for (int i = 0; i < nx; ++i) fsy_[yf(i, j)] = asy[yf(i, j)] * vs_[yf(i, j)];
  }

  // ---- mixture vertical momentum budget over the internal y-faces (MomentumBudget2D) -------
  {
    MomentumBudget2D b;
    for (int j = 1; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t F = yf(i, j), cb = cell(i, j - 1), ct = cell(i, j);
        const double as = std::max(0.5 * (alpha_[cb] - dal[cb] + alpha_[ct] - dal[ct]), s_.alpha_floor), ag = 1.0 - as;
        const double ve_g = vg_[F], ve_s = vs_[F];
        b.gas_pressure -= (p_[ct] - p_[cb]) * dx_;
        // the force the step applied: alpha_s at the old level (alpha_ - dal), as in dps()
        b.solids_pressure -= (slope_form ? 0.5 * (G_[cb] + G_[ct]) * ((alpha_[ct] - dal[ct]) - (alpha_[cb] - dal[cb]))
                                         : P_[ct] - P_[cb]) * dx_;
        b.weight -= (rg * ag + rs * as) * s_.g * V;
        b.convection_gas += bc_g[F] * V;
        // the flux-form solids convection without the control volume's predicted mass change
        // (bc_sm v^{n+1}; it goes to the inertia): the sum of the face fluxes, which telescopes
        b.convection_solids += (bc_sb[F] - bc_sd[F] * ve_s + bc_sm[F] * ve_s) * V;
        // the outflow through the ends leaves with the face's velocity of its form: old (explicit), new (fallback)
        const double vo_s = bc_fb[F] != 0.0 ? ve_s : vs_n[F];
        b.convection_solids_bottom += (bc_ebi[F] - bc_ebo[F] * vo_s) * V;
        b.convection_solids_top += (bc_eti[F] - bc_eto[F] * vo_s) * V;
        b.viscous_gas += (bv_gb[F] - bv_gd[F] * ve_g) * V;
        b.viscous_solids += (bv_sb[F] - bv_sd[F] * ve_s) * V;
        // (the full stress's mu_s/3 of the normal coefficient: third = 0 when off, bit-identical)
        if (s_.viscous && j == 1) b.viscous_solids_bottom += (1.0 + third) * mus_[cb] * (vs_[yf(i, 0)] - ve_s) * dx_ / dy_;
        if (s_.viscous && j + 1 == ny) b.viscous_solids_top += (1.0 + third) * mus_[ct] * (vs_[yf(i, ny)] - ve_s) * dx_ / dy_;
        if (full_stress) {  // the explicit cross parts: their domain sum and their flux through the end rows
          b.full_stress_solids += fs_face_[F] * V;
          if (j == 1) b.viscous_solids_bottom += fs_bottom_[std::size_t(i)], b.full_stress_solids_ends += fs_bottom_[std::size_t(i)];
          if (j + 1 == ny) b.viscous_solids_top += fs_top_[std::size_t(i)], b.full_stress_solids_ends += fs_top_[std::size_t(i)];
        }
        if (bulk && j == 1)  // the bulk normal stress -lambda_s div u_s of the bottom row (as face j = 1 sees it)
          b.viscous_solids_bottom -=
              lam_[cb] * ((ve_s - vs_[yf(i, 0)]) / dy_ + (us_n[xf(i + 1, 0)] - us_n[xf(i, 0)]) / dx_) * dx_;
        if (bulk && j + 1 == ny)  // + lambda_s div u_s of the top row
          b.viscous_solids_top +=
              lam_[ct] * ((vs_[yf(i, ny)] - ve_s) / dy_ + (us_n[xf(i + 1, ny - 1)] - us_n[xf(i, ny - 1)]) / dx_) * dx_;
        b.inertia += (rg * ag * c0 * ve_g - bo_g[F] + rs * as * c0 * ve_s - bo_s[F] + bc_sm[F] * ve_s) * V;
        const double an = std::max(0.5 * (alpha_[cb] + alpha_[ct]), s_.alpha_floor);
        b.momentum += (rg * (1.0 - an) * ve_g + rs * an * ve_s) * V;
      }
    if (have_src && (!sr.gas_y.empty() || !sr.solids_y.empty()))
      for (int j = 1; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t F = yf(i, j);
          if (!sr.gas_y.empty()) b.weight += sr.gas_y[F] * V;  // sources counted with the body force
          if (!sr.solids_y.empty()) b.weight += sr.solids_y[F] * V;
        }
    b.correction = b.inertia - (b.gas_pressure + b.solids_pressure + b.weight + b.convection_gas + b.convection_solids +
                                b.viscous_gas + b.viscous_solids);
    budget_ = b;
    auto& I = budget_int_;
    I.gas_pressure += dt * b.gas_pressure, I.solids_pressure += dt * b.solids_pressure, I.weight += dt * b.weight;
    I.convection_gas += dt * b.convection_gas, I.convection_solids += dt * b.convection_solids;
    I.viscous_gas += dt * b.viscous_gas, I.viscous_solids += dt * b.viscous_solids;
    I.inertia += dt * b.inertia, I.correction += dt * b.correction;
    I.viscous_solids_bottom += dt * b.viscous_solids_bottom, I.viscous_solids_top += dt * b.viscous_solids_top;
    I.convection_solids_bottom += dt * b.convection_solids_bottom, I.convection_solids_top += dt * b.convection_solids_top;
    I.full_stress_solids += dt * b.full_stress_solids, I.full_stress_solids_ends += dt * b.full_stress_solids_ends;
    I.momentum = b.momentum;
    // the horizontal solids convection over the internal x-faces (SolidsConvectionX2D)
    SolidsConvectionX2D cx;
    if (flux_conv)
      for (int j = 0; j < ny; ++j)
        for (int i = i_first; i < nx; ++i) {
          const std::size_t F = xf(i, j);
          const double u_new = us_[F], uo = bcx_fb[F] != 0.0 ? u_new : us_n[F];
          cx.domain += (bcx_b[F] - bcx_d[F] * u_new + bcx_m[F] * u_new) * V;
          cx.sides += (bcx_ewi[F] - bcx_ewo[F] * uo + bcx_eei[F] - bcx_eeo[F] * uo) * V;
        }
    conv_x_ = cx;
  }

  if (carry) std::swap(mcx_, mpx), std::swap(mcy_, mpy);
  // the step's old level is the next step's n-1 (lagged-neighbour viscous correction)
  std::swap(ug_m1_, ug_n), std::swap(us_m1_, us_n), std::swap(vg_m1_, vg_n), std::swap(vs_m1_, vs_n);

  // projection residual: max |dt div F| over cells (F with the fractions of the step)
  double mdiv = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      auto fx = [&](int ii) {
        if (!per && (ii == 0 || ii == nx)) return 0.0;
        const std::size_t F = xf(ii == nx ? 0 : ii, j);
        return agx[F] * ug_[F] + asx[F] * us_[F];
      };
      auto fy = [&](int jj) {
        if (jj == 0) return U;
        const std::size_t F = yf(i, jj);
        if (jj == ny) return agy[F] * vg_[F];
        return agy[F] * vg_[F] + asy[F] * vs_[F];
      };
      const double d = (fx(i + 1) - fx(i)) / dx_ + (fy(j + 1) - fy(j)) / dy_;
      mdiv = std::max(mdiv, std::abs(d) * dt);
    }
  last_div_ = mdiv;
}

}  // namespace ktgf::solver::tfm
