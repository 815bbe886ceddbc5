// Internal helpers of the 2D two-fluid bed (grid2d*.cpp), not part of the public interface.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "ktgf/solver/tfm/grid2d.hpp"

namespace ktgf::solver::tfm::detail {

// van Leer limited upwind value at the face between cells (lo, hi) of a 1D line `at(k)`, k in [0, n).
// periodic: the far upwind index is not clamped (`at` wraps its argument itself).
template <class At>
double tvd(At&& at, int n, int lo, bool positive, bool periodic = false) {
  const int hi = lo + 1;
  const int up = positive ? lo : hi, down = positive ? hi : lo, upup = positive ? lo - 1 : hi + 1;
  const double qu = at(up), d1 = at(down) - qu, d0 = qu - at(periodic ? upup : std::clamp(upup, 0, n - 1));
  double phi = 0;
  if (d1 * d0 > 0) {
    const double r = d0 / d1;
    phi = (r + std::abs(r)) / (1 + std::abs(r));
  }
  return qu + 0.5 * phi * d1;
}

/// The flux-form solids convection of one face's control volume (per unit volume and rho_s):
/// in(q, d, u_up) adds one boundary with the volume flux q into the control volume (q < 0: out of
/// it) across a distance d, u_up the upstream face's velocity. terms() returns (diagonal, right
/// side) of the face's equation rho_s alpha D_t u + rho_s conv = ...:
///  - implicit own (explicit = false, the former form): sum_in Q (u_f^{n+1} - u_up^n) / d, i.e.
///    (w_in, sum_in Q u_up / d): pseudo-inertia sigma = Q dt / (alpha d) at a fixed Courant number;
///  - explicit conservative (explicit = true): (M^{n+1} u^{n+1} - M^n u^n) / dt + out u_f^n - in
///    u_up^n with the predicted control-volume mass M^{n+1} = M^n + dt (in - out), i.e. the
///    diagonal (w_in - w_out) (the mass change) and the right side sum_in Q u_up / d - w_out u_f^n.
///    With mass = alpha c0 >= w_out (outflow CFL) u^{n+1} is a convex combination of u_f^n and the
///    upstream u^n (backward Euler, no other force); where not (a near-empty face, a TVD overshoot)
///    the face falls back to the implicit-own form.
struct FluxConv {
  double w_in = 0, w_out = 0, wu = 0;
  void in(double q, double d, double u_up) {
    if (q > 0) w_in += q / d, wu += q / d * u_up;
    else w_out -= q / d;
  }
  /// Whether terms() takes the explicit conservative form (else the implicit-own fallback).
  [[nodiscard]] bool explicit_taken(double mass, bool explicit_form) const { return explicit_form && mass >= w_out; }
  [[nodiscard]] std::pair<double, double> terms(double mass, double u_own, bool explicit_form) const {
    if (explicit_taken(mass, explicit_form)) return {w_in - w_out, wu - w_out * u_own};
    return {w_in, wu};
  }
};

/// Per-face coefficients of the two predictor equations (indexed by the face's array index):
/// a_g u_g - beta u_s = b_g, a_s u_s - beta u_g - (viscous neighbours) = b_s (grid2d_facesolve.cpp).
struct FaceRows {
  const std::vector<double>& a_g;
  const std::vector<double>& a_s;
  const std::vector<double>& b_g;
  const std::vector<double>& beta;
};

/// The implicit solids viscous solve of one face grid: `st` holds the couplings (east, north) of the
/// unknowns k (faces[k] their face indices); fills its diagonal, solves (warm start u_old), and adds
/// each face's viscous neighbour sum of the solution to b_s and writes it to nb (per face). rhs, x,
/// ax: scratch. Returns the PCG iterations.
int solve_face_viscous(Stencil5& st, Pcg5& pcg, const std::vector<std::size_t>& faces, const FaceRows& f,
                       std::vector<double>& b_s, const std::vector<double>& u_old, std::vector<double>& rhs,
                       std::vector<double>& x, std::vector<double>& ax, std::vector<double>& nb);

}  // namespace ktgf::solver::tfm::detail
