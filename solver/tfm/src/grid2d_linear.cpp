// The 2D bed's symmetric 5-point operator (Stencil5) and its MIC(0)-preconditioned CG (Pcg5).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ktgf/solver/tfm/grid2d.hpp"

namespace ktgf::solver::tfm {

void Stencil5::resize(int nx_, int ny_) {
  nx = nx_;
  ny = ny_;
  const auto n = std::size_t(nx) * std::size_t(ny);
  diag.assign(n, 0.0);
  east.assign(n, 0.0);
  north.assign(n, 0.0);
}

void Stencil5::apply(const std::vector<double>& x, std::vector<double>& y) const {
  const auto NX = std::size_t(nx), NY = std::size_t(ny);
  for (std::size_t j = 0; j < NY; ++j) {
    const std::size_t row = j * NX;
    for (std::size_t i = 0; i < NX; ++i) {
      const std::size_t c = row + i;
      double s = diag[c] * x[c];
      if (i + 1 < NX) s -= east[c] * x[c + 1];
      else if (periodic_x) s -= east[c] * x[row];
      if (i > 0) s -= east[c - 1] * x[c - 1];
      else if (periodic_x) s -= east[row + NX - 1] * x[row + NX - 1];
      if (j + 1 < NY) s -= north[c] * x[c + NX];
      if (j > 0) s -= north[c - NX] * x[c - NX];
      y[c] = s;
    }
  }
}

void Pcg5::factor(const Stencil5& a) {
  // Modified incomplete Cholesky, tau = 0.97, safety sigma = 0.25 (Bridson, Fluid Simulation, 2015).
  // Periodic x: the wrap couplings (east of the last cell of a row) are left out of the factor (a
  // weaker but still SPD preconditioner; the CG applies the full periodic operator).
  const double tau = 0.97, sigma = 0.25;
  const auto n = a.diag.size();
  const auto NX = std::size_t(a.nx);
  inv_.assign(n, 0.0);
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t i = c % NX;
    double e = a.diag[c];
    if (i > 0) {
      const std::size_t w = c - 1;
      const double ew = a.east[w] * inv_[w];
      e -= ew * ew + tau * a.east[w] * a.north[w] * inv_[w] * inv_[w];
    }
    if (c >= NX) {
      const std::size_t s = c - NX;
      const double ns = a.north[s] * inv_[s];
      const double es = i + 1 < NX ? a.east[s] : 0.0;
      e -= ns * ns + tau * a.north[s] * es * inv_[s] * inv_[s];
    }
    if (e < sigma * a.diag[c]) e = a.diag[c];
    inv_[c] = 1.0 / std::sqrt(e);
  }
  ew_.resize(n);
  nw_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    ew_[c] = a.east[c] * inv_[c];
    nw_[c] = a.north[c] * inv_[c];
  }
}

void Pcg5::precondition(const Stencil5& a, const std::vector<double>& r, std::vector<double>& z) {
  // L q = r forward, L^T z = q backward; L = (D^-1 - strict lower) with D^-1/2 = inv_;
  // ew_/nw_ hold east/north times inv_ of the same cell (set in factor()).
  const auto NX = std::size_t(a.nx), NY = std::size_t(a.ny);
  std::vector<double>& q = q_;
  for (std::size_t j = 0; j < NY; ++j) {
    const std::size_t row = j * NX;
    for (std::size_t i = 0; i < NX; ++i) {
      const std::size_t c = row + i;
      double t = r[c];
      if (i > 0) t += ew_[c - 1] * q[c - 1];
      if (j > 0) t += nw_[c - NX] * q[c - NX];
      q[c] = t * inv_[c];
    }
  }
  for (std::size_t j = NY; j-- > 0;) {
    const std::size_t row = j * NX;
    for (std::size_t i = NX; i-- > 0;) {
      const std::size_t c = row + i;
      double t = q[c];
      if (i + 1 < NX) t += ew_[c] * z[c + 1];
      if (j + 1 < NY) t += nw_[c] * z[c + NX];
      z[c] = t * inv_[c];
    }
  }
}

int Pcg5::solve(const Stencil5& a, const std::vector<double>& b, std::vector<double>& x, double tol, int max_iter,
                double abs_floor) {
  const auto n = b.size();
  factor(a);
  r_.resize(n);
  z_.resize(n);
  p_.resize(n);
  q_.resize(n);
  ap_.resize(n);
  std::vector<double>& ap = ap_;
  a.apply(x, ap);
  double bnorm = 0, rnorm = 0;
  for (std::size_t c = 0; c < n; ++c) {
    r_[c] = b[c] - ap[c];
    bnorm += b[c] * b[c];
    rnorm += r_[c] * r_[c];
  }
  const double target = tol * std::max(std::sqrt(bnorm), abs_floor);
  last_residual = std::sqrt(rnorm);
  if (last_residual <= target) return 0;
  precondition(a, r_, z_);
  p_ = z_;
  double rz = 0;
  for (std::size_t c = 0; c < n; ++c) rz += r_[c] * z_[c];
  int it = 0;
  while (it < max_iter) {
    ++it;
    a.apply(p_, ap);
    double pap = 0;
    for (std::size_t c = 0; c < n; ++c) pap += p_[c] * ap[c];
    if (!(pap > 0)) break;
    const double al = rz / pap;
    rnorm = 0;
    for (std::size_t c = 0; c < n; ++c) {
      x[c] += al * p_[c];
      r_[c] -= al * ap[c];
      rnorm += r_[c] * r_[c];
    }
    last_residual = std::sqrt(rnorm);
    if (last_residual <= target) break;
    precondition(a, r_, z_);
    double rz_new = 0;
    for (std::size_t c = 0; c < n; ++c) rz_new += r_[c] * z_[c];
    const double be = rz_new / rz;
    rz = rz_new;
    for (std::size_t c = 0; c < n; ++c) p_[c] = z_[c] + be * p_[c];
  }
  if (!(last_residual <= target))
    throw std::runtime_error("two-fluid 2D: PCG did not converge (residual " + std::to_string(last_residual) +
                             ", target " + std::to_string(target) + ")");
  return it;
}
}  // namespace ktgf::solver::tfm
