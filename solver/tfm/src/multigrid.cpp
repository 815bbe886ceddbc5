#include "ktgf/solver/tfm/multigrid.hpp"

#include <algorithm>
#include <cmath>

#include "ktgf/solver/tfm/grid2d.hpp"

namespace ktgf::solver::tfm {

void MultigridPcg5::allocate(Level& l, int nx, int ny) {
  l.nx = nx;
  l.ny = ny;
  l.sx = nx + 2;
  const std::size_t n = l.padded();
  for (auto* v : {&l.diag, &l.inv, &l.cw, &l.ce, &l.cs, &l.cn, &l.x, &l.b, &l.r}) v->assign(n, 0.0);
}

void MultigridPcg5::setup(const Stencil5& a) {
  const int nx = a.nx, ny = a.ny;
  if (lv_.empty()) lv_.emplace_back();
  lv_.resize(1);
  Level& f = lv_[0];
  allocate(f, nx, ny);
  const auto NX = std::size_t(nx);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t s = std::size_t(i) + NX * std::size_t(j), c = f.at(i, j);
      f.diag[c] = a.diag[s];
      if (i + 1 < nx) f.ce[c] = a.east[s];
      if (i > 0) f.cw[c] = a.east[s - 1];
      if (j + 1 < ny) f.cn[c] = a.north[s];
      if (j > 0) f.cs[c] = a.north[s - NX];
    }
  f.px = a.periodic_x;
  if (f.px)
    for (int j = 0; j < ny; ++j) {
      const double w = a.east[NX - 1 + NX * std::size_t(j)];
      f.cw[f.at(0, j)] = w;
      f.ce[f.at(nx - 1, j)] = w;
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = f.at(i, j);
      f.inv[c] = 1.0 / f.diag[c];
    }
  while (std::size_t(lv_.back().nx) * std::size_t(lv_.back().ny) > std::size_t(std::max(opt_.coarsest_cells, 1)) &&
         int(lv_.size()) < opt_.max_levels) {
    const std::size_t before = lv_.size();
    coarsen(lv_.size() - 1);
    if (lv_.size() == before) break;
  }
  factor_coarsest();
}

void MultigridPcg5::coarsen(std::size_t l) {
  Level& f = lv_[l];
  const int nx = f.nx, ny = f.ny;
  // mean coupling per link in each direction decides full or semi-coarsening
  double sxm = 0, sym = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = f.at(i, j);
      sxm += std::abs(f.ce[c]);
      sym += std::abs(f.cn[c]);
    }
  if (f.px) sxm /= double(nx) * double(ny);
  else if (nx > 1) sxm /= double(nx - 1) * double(ny);
  if (ny > 1) sym /= double(nx) * double(ny - 1);
  const bool do_x = nx >= 2 && !(sym > opt_.semi_ratio * sxm);
  const bool do_y = ny >= 2 && !(sxm > opt_.semi_ratio * sym);
  if (!do_x && !do_y) return;
  const int cx = do_x ? nx / 2 : nx, cy = do_y ? ny / 2 : ny;
  f.mapx.resize(std::size_t(nx));
  f.mapy.resize(std::size_t(ny));
  for (int i = 0; i < nx; ++i) f.mapx[std::size_t(i)] = do_x ? std::min(i / 2, cx - 1) : i;
  for (int j = 0; j < ny; ++j) f.mapy[std::size_t(j)] = do_y ? std::min(j / 2, cy - 1) : j;
  lv_.emplace_back();
  Level& fine = lv_[l];  // re-fetch: emplace_back may have moved the levels
  Level& c = lv_.back();
  allocate(c, cx, cy);
  c.px = fine.px && cx > 1;
  // Galerkin P^T A P with piecewise-constant P
  for (int j = 0; j < ny; ++j) {
    const int J = fine.mapy[std::size_t(j)];
    for (int i = 0; i < nx; ++i) {
      const int I = fine.mapx[std::size_t(i)];
      const std::size_t s = fine.at(i, j), C = c.at(I, J);
      c.diag[C] += fine.diag[s];
      if (i + 1 < nx) {
        const double e = fine.ce[s];
        const int I2 = fine.mapx[std::size_t(i + 1)];
        if (I2 == I) {
          c.diag[C] -= 2 * e;
        } else {
          c.ce[C] += e;
          c.cw[c.at(I2, J)] += e;
        }
      } else if (fine.px) {
        // the wrap edge: last aggregate -> first (one aggregate left: internal, into the diagonal)
        const double e = fine.ce[s];
        if (c.px) {
          c.ce[C] += e;
          c.cw[c.at(0, J)] += e;
        } else {
          c.diag[C] -= 2 * e;
        }
      }
      if (j + 1 < ny) {
        const double e = fine.cn[s];
        const int J2 = fine.mapy[std::size_t(j + 1)];
        if (J2 == J) {
          c.diag[C] -= 2 * e;
        } else {
          c.cn[C] += e;
          c.cs[c.at(I, J2)] += e;
        }
      }
    }
  }
  for (int j = 0; j < cy; ++j)
    for (int i = 0; i < cx; ++i) {
      const std::size_t C = c.at(i, j);
      c.inv[C] = 1.0 / c.diag[C];
    }
}

void MultigridPcg5::factor_coarsest() {
  const Level& l = lv_.back();
  transposed_ = !l.px && l.nx > l.ny;  // periodic: row-major, the wrap coupling stays in the band
  const int fast = transposed_ ? l.ny : l.nx, slow = transposed_ ? l.nx : l.ny;
  bw_ = fast;
  const int n = fast * slow, w = bw_ + 1;
  chol_.assign(std::size_t(n) * std::size_t(w), 0.0);
  cb_.assign(std::size_t(n), 0.0);
  auto L = [&](int k, int t) -> double& { return chol_[std::size_t(k) * std::size_t(w) + std::size_t(k - t)]; };
  // band of A: A(k,k) = diag, A(k, k-1) = -coupling along the fast direction, A(k, k-bw) along the slow
  for (int s = 0; s < slow; ++s)
    for (int f = 0; f < fast; ++f) {
      const int k = f + fast * s;
      const int i = transposed_ ? s : f, j = transposed_ ? f : s;
      const std::size_t c = l.at(i, j);
      L(k, k) = l.diag[c];
      if (f > 0) L(k, k - 1) = -(transposed_ ? l.cs[c] : l.cw[c]);
      if (s > 0) L(k, k - bw_) = -(transposed_ ? l.cw[c] : l.cs[c]);
      if (l.px && f == fast - 1) L(k, k - (fast - 1)) -= l.ce[c];  // wrap (fast = 2: adds to the west)
    }
  for (int k = 0; k < n; ++k) {
    const int t0 = std::max(0, k - bw_);
    for (int m = t0; m < k; ++m) {
      double s = L(k, m);
      for (int t = std::max(t0, m - bw_); t < m; ++t) s -= L(k, t) * L(m, t);
      L(k, m) = s / L(m, m);
    }
    double d = L(k, k);
    for (int t = t0; t < k; ++t) d -= L(k, t) * L(k, t);
    // a non-positive pivot only for a singular (pure Neumann) operator: regularise, stay finite
    const double a_kk = chol_[std::size_t(k) * std::size_t(w)];
    L(k, k) = std::sqrt(d > 1e-14 * std::abs(a_kk) ? d : std::max(std::abs(a_kk), 1e-300));
  }
}

void MultigridPcg5::solve_coarsest() {
  Level& l = lv_.back();
  const int fast = transposed_ ? l.ny : l.nx, slow = transposed_ ? l.nx : l.ny;
  const int n = fast * slow, w = bw_ + 1;
  auto L = [&](int k, int t) { return chol_[std::size_t(k) * std::size_t(w) + std::size_t(k - t)]; };
  auto cell = [&](int k) {
    const int f = k % fast, s = k / fast;
    return transposed_ ? l.at(s, f) : l.at(f, s);
  };
  for (int k = 0; k < n; ++k) {
    double s = l.b[cell(k)];
    for (int t = std::max(0, k - bw_); t < k; ++t) s -= L(k, t) * cb_[std::size_t(t)];
    cb_[std::size_t(k)] = s / L(k, k);
  }
  for (int k = n; k-- > 0;) {
    double s = cb_[std::size_t(k)];
    for (int t = k + 1; t <= std::min(n - 1, k + bw_); ++t) s -= L(t, k) * cb_[std::size_t(t)];
    cb_[std::size_t(k)] = s / L(k, k);
  }
  for (int k = 0; k < n; ++k) l.x[cell(k)] = cb_[std::size_t(k)];
}

void MultigridPcg5::wrap_halo(const Level& l, std::vector<double>& v) const {
  if (!l.px) return;
  for (int j = 0; j < l.ny; ++j) {
    v[l.at(-1, j)] = v[l.at(l.nx - 1, j)];
    v[l.at(l.nx, j)] = v[l.at(0, j)];
  }
}

void MultigridPcg5::sweep(Level& l, int colour) const {
  wrap_halo(l, l.x);
  const std::size_t sx = std::size_t(l.sx);
  double* x = l.x.data();
  const double *b = l.b.data(), *inv = l.inv.data(), *cw = l.cw.data(), *ce = l.ce.data(), *cs = l.cs.data(),
               *cn = l.cn.data();
  for (int j = 0; j < l.ny; ++j) {
    const std::size_t row = l.at(0, j);
    for (std::size_t i = std::size_t((j + colour) & 1); i < std::size_t(l.nx); i += 2) {
      const std::size_t c = row + i;
      x[c] = (b[c] + cw[c] * x[c - 1] + ce[c] * x[c + 1] + cs[c] * x[c - sx] + cn[c] * x[c + sx]) * inv[c];
    }
  }
}

void MultigridPcg5::apply_padded(const Level& l, const std::vector<double>& xv, std::vector<double>& yv) const {
  const std::size_t sx = std::size_t(l.sx);
  const double* x = xv.data();
  double* y = yv.data();
  const double *d = l.diag.data(), *cw = l.cw.data(), *ce = l.ce.data(), *cs = l.cs.data(), *cn = l.cn.data();
  for (int j = 0; j < l.ny; ++j) {
    const std::size_t row = l.at(0, j);
    for (std::size_t c = row; c < row + std::size_t(l.nx); ++c)
      y[c] = d[c] * x[c] - cw[c] * x[c - 1] - ce[c] * x[c + 1] - cs[c] * x[c - sx] - cn[c] * x[c + sx];
  }
}

void MultigridPcg5::residual(Level& l) const {
  wrap_halo(l, l.x);
  apply_padded(l, l.x, l.r);
  for (int j = 0; j < l.ny; ++j) {
    const std::size_t row = l.at(0, j);
    for (std::size_t c = row; c < row + std::size_t(l.nx); ++c) l.r[c] = l.b[c] - l.r[c];
  }
}

void MultigridPcg5::cycle(std::size_t k, bool from_zero) {
  if (k + 1 == lv_.size()) {
    solve_coarsest();
    return;
  }
  Level& f = lv_[k];
  for (int s = 0; s < opt_.nu; ++s) {
    if (s == 0 && from_zero) {  // the first red half-sweep from x = 0 needs no neighbours
      for (int j = 0; j < f.ny; ++j) {
        const std::size_t row = f.at(0, j);
        for (std::size_t i = std::size_t(j & 1); i < std::size_t(f.nx); i += 2) f.x[row + i] = f.b[row + i] * f.inv[row + i];
      }
    } else {
      sweep(f, 0);
    }
    sweep(f, 1);
  }
  residual(f);
  Level& c = lv_[k + 1];
  std::fill(c.b.begin(), c.b.end(), 0.0);
  const bool px = c.nx < f.nx;  // pairs along x (the odd last cell joins the last pair)
  const std::size_t cx = std::size_t(c.nx), fx = std::size_t(f.nx);
  for (int j = 0; j < f.ny; ++j) {
    const double* r = &f.r[f.at(0, j)];
    double* cb = &c.b[c.at(0, f.mapy[std::size_t(j)])];
    if (px) {
      for (std::size_t I = 0; I < cx; ++I) cb[I] += r[2 * I] + r[2 * I + 1];
      if (fx % 2) cb[cx - 1] += r[fx - 1];
    } else {
      for (std::size_t i = 0; i < fx; ++i) cb[i] += r[i];
    }
  }
  std::fill(c.x.begin(), c.x.end(), 0.0);
  // the coarsest level is exact: one visit suffices; a W-cycle only below full (2 x 2) coarsening,
  // so that semi-coarsened levels (half the cells) do not double the work per level
  const bool full = std::size_t(c.nx) * std::size_t(c.ny) * 3 <= std::size_t(f.nx) * std::size_t(f.ny);
  const int visits = k + 2 == lv_.size() || !full ? 1 : std::max(opt_.gamma, 1);
  for (int g = 0; g < visits; ++g) cycle(k + 1, g == 0);
  const double om = opt_.omega;
  for (int j = 0; j < f.ny; ++j) {
    double* x = &f.x[f.at(0, j)];
    const double* e = &c.x[c.at(0, f.mapy[std::size_t(j)])];
    if (px) {
      for (std::size_t I = 0; I < cx; ++I) {
        x[2 * I] += om * e[I];
        x[2 * I + 1] += om * e[I];
      }
      if (fx % 2) x[fx - 1] += om * e[cx - 1];
    } else {
      for (std::size_t i = 0; i < fx; ++i) x[i] += om * e[i];
    }
  }
  for (int s = 0; s < opt_.nu; ++s) {
    sweep(f, 1);
    sweep(f, 0);
  }
}

void MultigridPcg5::precondition(const std::vector<double>& r, std::vector<double>& z) {
  Level& f = lv_[0];
  const auto NX = std::size_t(f.nx);
  std::fill(f.x.begin(), f.x.end(), 0.0);
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) f.b[f.at(i, j)] = r[std::size_t(i) + NX * std::size_t(j)];
  cycle(0, true);
  z.resize(r.size());
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) z[std::size_t(i) + NX * std::size_t(j)] = f.x[f.at(i, j)];
}

int MultigridPcg5::solve(const Stencil5& a, const std::vector<double>& b, std::vector<double>& x, double tol,
                         int max_iter, double abs_floor) {
  setup(a);
  Level& f = lv_[0];
  const std::size_t n = f.padded(), NX = std::size_t(f.nx);
  for (auto* v : {&x_, &r_, &z_, &p_, &q_}) v->assign(n, 0.0);
  double bnorm = 0;
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const std::size_t s = std::size_t(i) + NX * std::size_t(j), c = f.at(i, j);
      x_[c] = x[s];
      r_[c] = b[s];
      bnorm += b[s] * b[s];
    }
  wrap_halo(f, x_);
  apply_padded(f, x_, q_);
  double rnorm = 0;
  for (std::size_t c = 0; c < n; ++c) {
    r_[c] -= q_[c];
    rnorm += r_[c] * r_[c];
  }
  const double target = tol * std::max(std::sqrt(bnorm), abs_floor);
  last_residual = std::sqrt(rnorm);
  int it = 0;
  if (last_residual > target) {
    auto apply_m = [&] {
      f.b.swap(r_);
      std::fill(f.x.begin(), f.x.end(), 0.0);
      cycle(0, true);
      f.b.swap(r_);
      z_.swap(f.x);
    };
    apply_m();
    p_ = z_;
    double rz = 0;
    for (std::size_t c = 0; c < n; ++c) rz += r_[c] * z_[c];
    while (it < max_iter) {
      ++it;
      wrap_halo(f, p_);
      apply_padded(f, p_, q_);
      double pq = 0;
      for (std::size_t c = 0; c < n; ++c) pq += p_[c] * q_[c];
      if (!(pq > 0)) break;
      const double al = rz / pq;
      rnorm = 0;
      for (std::size_t c = 0; c < n; ++c) {
        x_[c] += al * p_[c];
        r_[c] -= al * q_[c];
        rnorm += r_[c] * r_[c];
      }
      last_residual = std::sqrt(rnorm);
      if (last_residual <= target) break;
      apply_m();
      double rz_new = 0;
      for (std::size_t c = 0; c < n; ++c) rz_new += r_[c] * z_[c];
      const double be = rz_new / rz;
      rz = rz_new;
      for (std::size_t c = 0; c < n; ++c) p_[c] = z_[c] + be * p_[c];
    }
  }
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) x[std::size_t(i) + NX * std::size_t(j)] = x_[f.at(i, j)];
  return it;
}

}  // namespace ktgf::solver::tfm
