// The 2D bed: the implicit solids viscous solve of one face grid (solids_viscous_implicit; see
// grid2d_momentum.cpp, which fills the couplings and calls it once for the x-faces and once for the
// y-faces).
//
// Per face F (k its unknown index), the two phases' predictor equations are
//   a_g u_g - beta u_s                 = b_g
//   a_s u_s - beta u_g - sum_nb k u_nb = b_s          (k: the solids viscous neighbour coefficients)
// with the predictor pressure gradient already in b_g, b_s (incremental projection) and the own viscous
// coefficient D = sum k in a_s. Eliminating u_g = (b_g + beta u_s) / a_g leaves one symmetric
// 5-point system in u_s,
//   (a_s - beta^2 / a_g) u_s - sum_nb k u_nb = b_s + beta b_g / a_g,
// whose diagonal a_s0 + beta a_g0 / a_g (a_s0 = a_s - beta, a_g0 = a_g - beta: inertia, convection
// and viscous diagonals; written so, there is no cancellation when beta >> a) exceeds the sum of
// its same-sign couplings by the inertia: SPD, diagonally dominant, solved by MIC(0)-PCG in a few
// iterations. Its solution is returned as the neighbour sum sum_nb k u_nb per face added to b_s, so
// the face's own 2x2 elimination (grid2d_momentum.cpp) then yields exactly the solved u_s, u_g and
// keeps the local sensitivities to the pressure increment.
//
// Why (issue 5): the lagged form's lag correction leaves D dt^2 d_tt u, which at a fixed Courant
// number is O(1) x (D dt / (rho alpha)) dt d_tt u, D dt / (rho alpha) ~ 1 / h: small but not
// vanishing. solids_viscous_implicit removes the lag of the solids instead (the gas, mu_g tiny,
// keeps it): the face's neighbours at the new level, one SPD 5-point solve per face grid with the
// drag elimination folded in (here), no correction and no cap. Its sensitivity to
// the pressure is then no longer local, so the projection becomes incremental: the predictor
// carries the gradient of the extrapolated pressure pe = p^n + (dt / dt_prev) (p^n - p^{n-1}), the
// correction the increment p^{n+1} - pe with the local (diagonal) sensitivities, which drop (D / (a
// + D)) grad(p^{n+1} - pe) of the solids momentum. With pe = p^n (first tried) that splitting error
// is O(dt) x (D / (a + D)), which grows like 1 / h before it saturates: the unsteady MMS (courant
// 0.4) then converged at 0.2-0.6 only (errors at 64: alpha_s 0.082, u_s 0.47); with the
// extrapolation it is O(dt^2). Measured (tfm_mms_2d_full unsteady, courant 0.4, flux, 32 / 64 /
// 128): implicit alpha_s 0.0168 / 0.0117 / 0.0073, u_s 0.30 / 0.18 / 0.11, orders 64 -> 128
// 0.66-0.83 on the seven fields; lagged with the correction 0.0134 / 0.0074 / 0.0036, 0.20 / 0.093
// / 0.032, orders 1.06-1.52 (its residual is still below the other errors here). Bubbling beds: dp
// / weight 0.9975 (quick 12 x 40), 1.0013 (15 x 100; viscous budget -6e-5 of the weight, lagged
// +1.1e-3), DEM-match cfl 0.3 0.984; 1/3 fewer cell-steps per CPU second (15 x 100: 1.14e6 vs
// 1.66e6; the two MIC(0)-PCG face solves per step). The default stays lagged (more accurate in the MMS at these grids,
// cheaper); both are measured in the README (issue 5). The Couette step limit is not set by the
// viscous term: implicit, dt x shear rate 0.06 and 0.07 run, 0.08 loses the mirror symmetry at 2e-8, 0.1
// diverges (lagged: 0.08 runs, 0.1 fails).
#include <algorithm>
#include <cmath>

#include "grid2d_detail.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"

namespace ktgf::solver::tfm::detail {

int solve_face_viscous(Stencil5& st, Pcg5& pcg, const std::vector<std::size_t>& faces, const FaceRows& f,
                       std::vector<double>& b_s, const std::vector<double>& u_old, std::vector<double>& rhs,
                       std::vector<double>& x, std::vector<double>& ax, std::vector<double>& nb) {
  const std::size_t n = faces.size();
  if (n == 0) return 0;
  rhs.resize(n);
  x.resize(n);
  ax.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t F = faces[k];
    const double beta = f.beta[F], ag = f.a_g[F];
    st.diag[k] = (f.a_s[F] - beta) + beta * (ag - beta) / ag;
    rhs[k] = b_s[F] + beta * f.b_g[F] / ag;
    x[k] = u_old[F];  // warm start: the old velocity
  }
  // residual scale: max(||b||, ||diag u_old||) (a quiet face grid has b = 0), floored
  double sn = 0;
  for (std::size_t k = 0; k < n; ++k) sn += (st.diag[k] * x[k]) * (st.diag[k] * x[k]);
  const int it = pcg.solve(st, rhs, x, 1e-11, 1000, std::max(std::sqrt(sn), 1e-200));
  // neighbour sums of the solution: diag x - A x
  st.apply(x, ax);
  for (std::size_t k = 0; k < n; ++k) {
    nb[faces[k]] = st.diag[k] * x[k] - ax[k];
    b_s[faces[k]] += nb[faces[k]];
  }
  return it;
}

}  // namespace ktgf::solver::tfm::detail
