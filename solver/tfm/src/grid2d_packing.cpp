// The 2D bed: the packing limit of the step's solids fluxes (Grid2DSetup::packing_limiter; issue 5).
//
// Why (measured on tfm_bubbling_bed_openfoam, 30 x 200, see the commit message): nothing in the
// continuity knows alpha_max. The van Leer face fractions are bounded by the two neighbouring cells
// (so by max alpha_s, not by alpha_max), and the cell update alpha^{n+1} = alpha^n - dt div(alpha' u_s)
// of a converging solids velocity (div u_s < 0, the solids velocity is not solenoidal) exceeds any
// bound; the only brake is the implicit solids-pressure increment of the fraction correction, whose
// stiffness is G = dp_s/dalpha_s at the old level. With Johnson-Jackson's alpha_delta_min cap the
// frictional slope stays finite (p_f = Fr (a - a_min)^n / delta^p above alpha_max - delta), so
// the correction's diffusion number dt^2 G c_f / h^2 stays O(0.1) and the step lets the fraction
// through; above alpha_max the closures see alpha_max - 1e-6 (grid2d_closures.cpp), so p_s is flat
// there and nothing pushes back at all. Measured at the first overshoot (t = 2.167 s, cell (6, 71),
// y = 0.36 m, the packed roof under a bubble: alpha_s of the cell above 0.29): alpha^n = 0.6016, the
// convective update with the predicted velocities 0.6151 (inflow from the west, east and below, 1.0e-2,
// 0.5e-2, 1.8e-2 of the cell per step, outflow 2.0e-2 up; dt div u_s = -0.021), and the correction
// took back only 0.0012 to 0.6139: its diagonal G t = 0.10 with G = 3.5e4 Pa, where the uncapped
// Johnson-Jackson slope at 0.60 is 4.2e7 Pa (the cap lowers the stiffness 1200-fold). Two more steps
// brought it to 0.6211; the run's maximum was 0.6259 (cell (9, 77), t = 2.18 s).
//
// What (the MULES idea with psi_max = alpha_max, as twoPhaseEulerFoam bounds alpha with its phase's
// alphaMax): after the correction, where a cell would end above alpha_max, the inflowing solids
// fluxes of that cell are scaled by one factor mu in [0, 1] so that it ends at alpha_max; the donor
// cells keep what did not move (the face flux is one number for both cells, so solids mass is
// conserved to round-off). A donor that now exceeds alpha_max is limited in the next sweep (the
// factors only decrease). After max_sweeps proportional sweeps any cell still above alpha_max has
// all its inflows closed (each such sweep closes at least one face, so the loop ends); with every
// inflow closed a cell keeps alpha^n - outflow <= alpha^n <= alpha_max (backward Euler; BDF2's
// extrapolated level and a manufactured source are not bounded by it). A limited face's solids
// velocity is the limited flux over its face fraction and the gas velocity takes the difference at
// fixed mixture flux (as the fraction correction does), so the projection's div F = 0 holds.
// Where no cell would exceed alpha_max the step is untouched (bit-identical).
#include <algorithm>
#include <cmath>

#include "grid2d_detail.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"

namespace ktgf::solver::tfm {

int Grid2D::limit_packing(double dte, const std::vector<double>& asx, const std::vector<double>& agx,
                          const std::vector<double>& asy, const std::vector<double>& agy, std::vector<double>& dal) {
  const double amax = s_.alpha_max;
  const std::size_t nc = alpha_.size();
  bool over = false;
  for (std::size_t c = 0; c < nc && !over; ++c) over = alpha_[c] + dal[c] > amax;
  if (!over) return 0;
  const int nx = s_.nx, ny = s_.ny;
  const auto NX = std::size_t(nx), NXF = NX + 1;
  const bool per = s_.periodic_x;
  const int i_first = per ? 0 : 1;
  const double V = dx_ * dy_;
  auto xf = [&](int i, int j) { return std::size_t(i) + NXF * std::size_t(j); };
  auto yf = [&](int i, int j) { return std::size_t(i) + NX * std::size_t(j); };
  // the step's face fluxes in cell fractions (> 0: towards +x / +y), their factors, the new fractions
  pkfx_.assign(ug_.size(), 0.0), pkfy_.assign(vg_.size(), 0.0);
  pklx_.assign(ug_.size(), 1.0), pkly_.assign(vg_.size(), 1.0);
  pkan_.resize(nc), pkdd_.assign(nc, 0.0);
  for (std::size_t c = 0; c < nc; ++c) pkan_[c] = alpha_[c] + dal[c];
  for (int j = 0; j < ny; ++j)
    for (int i = i_first; i < nx; ++i) pkfx_[xf(i, j)] = dte * asx[xf(i, j)] * us_[xf(i, j)] * dy_ / V;
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) pkfy_[yf(i, j)] = dte * asy[yf(i, j)] * vs_[yf(i, j)] * dx_ / V;
  // the (up to) four faces of cell (i, j): flux array, face index, donor cell, sign (+1: flux > 0 enters)
  struct Side {
    std::vector<double>* f;
    std::vector<double>* lam;
    std::size_t F, donor;
    double sign;
  };
  auto sides = [&](int i, int j, Side* out) {
    int n = 0;
    if (per || i > 0) out[n++] = {&pkfx_, &pklx_, xf(i, j), cell(per ? wrap_i(i - 1) : i - 1, j), 1.0};
    if (per || i + 1 < nx)
      out[n++] = {&pkfx_, &pklx_, xf(per ? wrap_i(i + 1) : i + 1, j), cell(per ? wrap_i(i + 1) : i + 1, j), -1.0};
    if (j > 0) out[n++] = {&pkfy_, &pkly_, yf(i, j), cell(i, j - 1), 1.0};
    if (j + 1 < ny) out[n++] = {&pkfy_, &pkly_, yf(i, j + 1), cell(i, j + 1), -1.0};
    return n;
  };
  // x-periodic: face nx is face 0 (sides() wraps the east face of the last column to it)
  // a cell counts as full above `full` and is brought to `target`: a margin of a few hundred ulps, so
  // that a donor landing next to alpha_max stays below it after alpha_s += dalpha rounds
  const double full = amax * (1.0 - 1e-13), target = amax * (1.0 - 2e-13);
  constexpr int max_sweeps = 32;
  int limited = 0;
  for (int sweep = 0;; ++sweep) {
    bool any = false, closed_one = false;
    const bool close_all = sweep >= max_sweeps;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = cell(i, j);
        if (!(pkan_[c] > full)) continue;
        Side sd[4];
        const int n = sides(i, j, sd);
        double in = 0;
        for (int k = 0; k < n; ++k) in += std::max(sd[k].sign * (*sd[k].lam)[sd[k].F] * (*sd[k].f)[sd[k].F], 0.0);
        if (!(in > 0)) continue;  // nothing flows in (BDF2 extrapolation / source): not bounded here
        any = true;
        const double mu = close_all ? 0.0 : std::clamp(1.0 - (pkan_[c] - target) / in, 0.0, 1.0);
        for (int k = 0; k < n; ++k) {
          double& lam = (*sd[k].lam)[sd[k].F];
          const double q = sd[k].sign * lam * (*sd[k].f)[sd[k].F];
          if (!(q > 0)) continue;
          if (lam == 1.0) ++limited;
          const double back = (1.0 - mu) * q;  // what stays in the donor
          lam *= mu;
          pkan_[c] -= back, pkdd_[c] -= back;
          pkan_[sd[k].donor] += back, pkdd_[sd[k].donor] += back;
          closed_one = true;
        }
      }
    if (!any || (close_all && !closed_one)) break;
  }
  for (std::size_t c = 0; c < nc; ++c) dal[c] += pkdd_[c];
  // the limited solids velocities; the gas takes the difference at fixed mixture flux
  for (int j = 0; j < ny; ++j)
    for (int i = i_first; i < nx; ++i) {
      const std::size_t F = xf(i, j);
      if (pklx_[F] == 1.0) continue;
      const double dus = (pklx_[F] - 1.0) * us_[F];
      us_[F] += dus;
      ug_[F] -= asx[F] * dus / agx[F];
    }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t F = yf(i, j);
      if (pkly_[F] == 1.0) continue;
      const double dvs = (pkly_[F] - 1.0) * vs_[F];
      vs_[F] += dvs;
      vg_[F] -= asy[F] * dvs / agy[F];
    }
  return limited;
}

}  // namespace ktgf::solver::tfm
