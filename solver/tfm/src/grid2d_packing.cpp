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
// transfers of that cell are scaled by one factor mu in [0, 1] so that it ends at alpha_max; the donor
// cells keep what did not move (the face transfer is one number for both cells, so solids mass is
// conserved to round-off). A donor that now exceeds alpha_max is limited in the next sweep (the
// factors only decrease). The lower bound (positivity_limiter) is the mirror image: where a cell would
// end below 0, its outflowing transfers are scaled so that it ends at 0 (plus a few hundred ulps of
// alpha_max; cells within those ulps below 0 are left: round-off), in the same sweeps with the same per-face factors. After max_sweeps proportional sweeps
// any cell still out of bounds has all its inflows (outflows) closed (each such sweep closes at least
// one face, so the loop ends); with every inflow closed a cell keeps alpha^n - outflow <= alpha^n <=
// alpha_max, with every outflow closed alpha^n + inflow >= alpha^n >= 0 (a manufactured source is not
// bounded by it). A limited face's solids velocity is scaled by its factor and the gas velocity takes
// the difference at fixed mixture flux (as the fraction correction does), so the projection's div F = 0
// holds. Where no cell would leave [0, alpha_max] the step is untouched (bit-identical).
//
// BDF2 (TimeScheme::bdf2; measured before this form: max alpha_s = alpha_max + 6.2e-5 in the settling
// box of test_grid2d_packing.cpp, + 1.8e-2 in a 1 m/s bubbling box, min -4.9e-12). The BDF2 continuity
// c0 a^{n+1} = c1 a^n - c2 a^{n-1} - div m starts the step from B = (c1 a^n - c2 a^{n-1}) / c0 =
// a^n + (c2/c0)(a^n - a^{n-1}) (c1 - c2 = c0), which is not bounded by [0, alpha_max]: a cell packing up
// (or emptying) is extrapolated past the bound before any flux acts, so closing its inflows cannot bring
// it back. Two local remedies were rejected: falling back to backward Euler in an offending cell, or
// blending its time weights towards BE, changes that cell's base level by (c2/c0)(a^n - a^{n-1}) and
// the weight of its share of the face fluxes (dte = 1/c0 against dt) while the neighbour keeps BDF2's:
// the shared face flux would count differently in the two cells and mass would not be conserved. The
// form used instead: the last step's change a^n - a^{n-1} is itself -div Phi^n, Phi^n the last step's
// total face transfers (conservative steps), so the BDF2 step is
//   a^{n+1} = a^n - div T,  T = h + f,  h = (c2/c0) Phi^n (history), f = dte alpha_s' u_s A / V,
// a face-transfer update from the bounded level a^n, exactly as BE's. The limit scales T (one factor
// per face, shared by both cells: conservative to round-off), so BE's bound argument holds unchanged;
// it records Phi^{n+1} = lambda T for the next step. The per-cell difference between B - a^n and
// -div h (round-off, and the source part of a manufactured solution) stays a per-cell term. The
// limited face's velocity scales the step's own part f by lambda; the scaled history (lambda - 1) h is
// in alpha_s but not in the step's velocities (carrying it in u_s needs (lambda - 1) T / (dte alpha_s'
// A / V), which blew up to 51 m/s on faces of near-empty cells; measured). Where no cell would leave the
// bounds BDF2 is untouched, so its order is kept where the limit is inactive (test_tfm_mms*.cpp).
#include <algorithm>
#include <cmath>

#include "grid2d_detail.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"

namespace ktgf::solver::tfm {

int Grid2D::limit_packing(double dte, const std::vector<double>& asx, const std::vector<double>& agx,
                          const std::vector<double>& asy, const std::vector<double>& agy, std::vector<double>& dal) {
  const double amax = s_.alpha_max;
  const std::size_t nc = alpha_.size();
  const bool lower = s_.positivity_limiter, record = s_.scheme == TimeScheme::bdf2;
  // the BDF2 history transfer h = (c2/c0) Phi^n, if the last step recorded its transfers Phi^n
  const bool hist = pk_hist_ != 0.0 && pkh_step_ == steps_ && pkhx_.size() == ug_.size() && pkhy_.size() == vg_.size();
  const int nx = s_.nx, ny = s_.ny;
  const auto NX = std::size_t(nx), NXF = NX + 1;
  const bool per = s_.periodic_x;
  const int i_first = per ? 0 : 1;
  const double V = dx_ * dy_;
  auto xf = [&](int i, int j) { return std::size_t(i) + NXF * std::size_t(j); };
  auto yf = [&](int i, int j) { return std::size_t(i) + NX * std::size_t(j); };
  // the step's total face transfers in cell fractions (> 0: towards +x / +y): f = dte alpha_s' u_s
  // A / V, plus the history transfer under BDF2
  auto transfers = [&] {
    pkfx_.assign(ug_.size(), 0.0), pkfy_.assign(vg_.size(), 0.0);
    for (int j = 0; j < ny; ++j)
      for (int i = i_first; i < nx; ++i) {
        const std::size_t F = xf(i, j);
        pkfx_[F] = dte * asx[F] * us_[F] * dy_ / V;
        if (hist) pkfx_[F] += pk_hist_ * pkhx_[F];
      }
    for (int j = 1; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t F = yf(i, j);
        pkfy_[F] = dte * asy[F] * vs_[F] * dx_ / V;
        if (hist) pkfy_[F] += pk_hist_ * pkhy_[F];
      }
  };
  auto keep_history = [&] {  // Phi^{n+1}: what the step moved (after the limit)
    std::swap(pkhx_, pkfx_), std::swap(pkhy_, pkfy_);
    pkh_step_ = steps_ + 1;
  };
  // a cell counts as full above `full` and is brought to `target`: a margin of a few hundred ulps, so
  // that a neighbour landing next to alpha_max stays below it after alpha_s += dalpha rounds. The lower
  // bound acts below -`full_lo` (the same margin: a cell that empties exactly ends at +-1e-17 from the
  // rounding of its flux sum; acting on that sign flipped face velocities to zero on noise and made
  // the periodic box's shifted twin and its MIC(0) twin differ by 5e-7 in alpha_s, measured) and
  // brings the cell to +`target_lo`
  const double full = amax * (1.0 - 1e-13), target = amax * (1.0 - 2e-13);
  const double full_lo = amax * 1e-13, target_lo = amax * 2e-13;
  bool out = false;
  for (std::size_t c = 0; c < nc && !out; ++c) {
    const double a = alpha_[c] + dal[c];
    out = a > amax || (lower && a < -full_lo);
  }
  if (!out) {
    if (record) transfers(), keep_history();
    return 0;
  }
  transfers();
  pklx_.assign(ug_.size(), 1.0), pkly_.assign(vg_.size(), 1.0);
  pkan_.resize(nc), pkdd_.assign(nc, 0.0);
  for (std::size_t c = 0; c < nc; ++c) pkan_[c] = alpha_[c] + dal[c];
  // the (up to) four faces of cell (i, j): flux array, face index, neighbour cell, sign (+1: flux > 0 enters)
  struct Side {
    std::vector<double>* f;
    std::vector<double>* lam;
    std::size_t F, nb;
    double sign;
  };
  auto sides = [&](int i, int j, Side* sd) {
    int n = 0;
    if (per || i > 0) sd[n++] = {&pkfx_, &pklx_, xf(i, j), cell(per ? wrap_i(i - 1) : i - 1, j), 1.0};
    if (per || i + 1 < nx)
      sd[n++] = {&pkfx_, &pklx_, xf(per ? wrap_i(i + 1) : i + 1, j), cell(per ? wrap_i(i + 1) : i + 1, j), -1.0};
    if (j > 0) sd[n++] = {&pkfy_, &pkly_, yf(i, j), cell(i, j - 1), 1.0};
    if (j + 1 < ny) sd[n++] = {&pkfy_, &pkly_, yf(i, j + 1), cell(i, j + 1), -1.0};
    return n;
  };
  // x-periodic: face nx is face 0 (sides() wraps the east face of the last column to it)
  constexpr int max_sweeps = 32;
  int limited = 0;
  for (int sweep = 0;; ++sweep) {
    bool any = false, closed_one = false;
    const bool close_all = sweep >= max_sweeps;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = cell(i, j);
        const bool hi = pkan_[c] > full, lo = lower && pkan_[c] < -full_lo;
        if (!hi && !lo) continue;
        // above: the inflows (dir = +1) are scaled; below 0: the outflows (dir = -1)
        const double dir = hi ? 1.0 : -1.0;
        Side sd[4];
        const int n = sides(i, j, sd);
        double flow = 0;
        for (int k = 0; k < n; ++k) flow += std::max(dir * sd[k].sign * (*sd[k].lam)[sd[k].F] * (*sd[k].f)[sd[k].F], 0.0);
        if (!(flow > 0)) continue;  // nothing flows in (out): a manufactured source, not bounded here
        any = true;
        const double excess = hi ? pkan_[c] - target : target_lo - pkan_[c];
        const double mu = close_all ? 0.0 : std::clamp(1.0 - excess / flow, 0.0, 1.0);
        for (int k = 0; k < n; ++k) {
          double& lam = (*sd[k].lam)[sd[k].F];
          const double q = dir * sd[k].sign * lam * (*sd[k].f)[sd[k].F];
          if (!(q > 0)) continue;
          if (lam == 1.0) ++limited;
          const double back = dir * (1.0 - mu) * q;  // what stays in the donor
          lam *= mu;
          pkan_[c] -= back, pkdd_[c] -= back;
          pkan_[sd[k].nb] += back, pkdd_[sd[k].nb] += back;
          closed_one = true;
        }
      }
    if (!any || (close_all && !closed_one)) break;
  }
  for (std::size_t c = 0; c < nc; ++c) dal[c] += pkdd_[c];
  // the limited solids velocities, u_s -> lambda u_s (the step's own transfer scaled as the total);
  // the gas takes the difference at fixed mixture flux. Under BDF2 the scaled history transfer
  // (lambda - 1) h of a limited face is in alpha_s and Phi^{n+1}, not in the step's velocities
  // (carrying it there, u_s += (lambda - 1) T / (dte alpha_s' A / V), blew up on faces of near-empty
  // cells: 51 m/s against 1.7 m/s in a 0.3 m/s bubbling box, measured; this form never raises |u_s|)
  for (int j = 0; j < ny; ++j)
    for (int i = i_first; i < nx; ++i) {
      const std::size_t F = xf(i, j);
      if (pklx_[F] == 1.0) continue;
      const double dus = (pklx_[F] - 1.0) * us_[F];
      us_[F] += dus;
      ug_[F] -= asx[F] * dus / agx[F];
      pkfx_[F] *= pklx_[F];
    }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t F = yf(i, j);
      if (pkly_[F] == 1.0) continue;
      const double dvs = (pkly_[F] - 1.0) * vs_[F];
      vs_[F] += dvs;
      vg_[F] -= asy[F] * dvs / agy[F];
      pkfy_[F] *= pkly_[F];
    }
  if (record) keep_history();
  return limited;
}

}  // namespace ktgf::solver::tfm
