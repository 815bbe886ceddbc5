// The 2D two-fluid bed (grid2d.hpp): set-up, initial fields, the step driver and diagnostics.
// The parts of a step live in grid2d_closures.cpp (per-cell closures), grid2d_momentum.cpp (face
// predictors, projection, solids-fraction correction), grid2d_theta.cpp (granular temperature);
// the linear solvers in grid2d_linear.cpp and multigrid.cpp.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "grid2d_detail.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"

namespace ktgf::solver::tfm {

Grid2D::Grid2D(Grid2DSetup setup) : s_(std::move(setup)) {
  if (s_.nx < 2 || s_.ny < 2) throw std::invalid_argument("two-fluid 2D: nx and ny must be >= 2");
  if (!(s_.width > 0 && s_.height > 0)) throw std::invalid_argument("two-fluid 2D: width and height must be > 0");
  dx_ = s_.width / s_.nx;
  dy_ = s_.height / s_.ny;
  const auto nc = std::size_t(s_.nx) * std::size_t(s_.ny);
  alpha_.assign(nc, 0.0);
  theta_.assign(nc, 0.0);
  p_.assign(nc, 0.0);
  P_.assign(nc, 0.0);
  G_.assign(nc, 0.0);
  mus_.assign(nc, 0.0);
  if (!std::holds_alternative<None>(s_.closures.bulk_viscosity)) lam_.assign(nc, 0.0);
  beta_.assign(nc, 0.0);
  zc_.assign(nc, 0.0);
  ug_.assign(std::size_t(s_.nx + 1) * std::size_t(s_.ny), 0.0);
  us_ = ug_;
  vg_.assign(std::size_t(s_.nx) * std::size_t(s_.ny + 1), 0.0);
  vs_ = vg_;
  pa_.resize(s_.nx, s_.ny);
  ca_.resize(s_.nx, s_.ny);
  pa_.periodic_x = ca_.periodic_x = ta_.periodic_x = s_.periodic_x;
}

void Grid2D::initialise(const std::vector<double>& alpha_s, double theta) {
  if (alpha_s.size() != alpha_.size()) throw std::invalid_argument("two-fluid 2D: initial alpha_s has the wrong size");
  for (double a : alpha_s)
    if (!(a >= 0 && a < s_.alpha_max)) throw std::invalid_argument("two-fluid 2D: initial alpha_s outside [0, alpha_max)");
  alpha_ = alpha_s;
  std::fill(theta_.begin(), theta_.end(), theta);
  std::fill(ug_.begin(), ug_.end(), 0.0);
  std::fill(us_.begin(), us_.end(), 0.0);
  std::fill(vs_.begin(), vs_.end(), 0.0);
  const int nx = s_.nx, ny = s_.ny;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < nx; ++i)
      vg_[std::size_t(i + nx * j)] = s_.u_inlet / (1.0 - alpha_[cell(i, std::min(j, ny - 1))]);
  // hydrostatic mixture pressure, p = 0 on the top face
  for (int i = 0; i < nx; ++i) {
    double p = 0;
    for (int j = ny - 1; j >= 0; --j) {
      const double a = alpha_[cell(i, j)], w = (a * s_.rho_s + (1 - a) * s_.rho_g) * s_.g;
      p += w * 0.5 * dy_;
      p_[cell(i, j)] = p;
      p += w * 0.5 * dy_;
    }
  }
  time_ = 0;
  steps_ = 0;
  have_prev_ = false;
  dt_prev_ = 0;
  budget_ = budget_int_ = MomentumBudget2D{};
}

void Grid2D::initialise(const std::vector<double>& alpha_s, const std::vector<double>& theta,
                        const std::vector<double>& u_s, const std::vector<double>& v_s, const std::vector<double>& u_g,
                        const std::vector<double>& v_g) {
  initialise(alpha_s, 0.0);
  if (theta.size() != theta_.size()) throw std::invalid_argument("two-fluid 2D: initial theta has the wrong size");
  if (u_s.size() != us_.size() || u_g.size() != ug_.size())
    throw std::invalid_argument("two-fluid 2D: initial x-face velocities need (nx+1) ny entries");
  if (v_s.size() != vs_.size() || v_g.size() != vg_.size())
    throw std::invalid_argument("two-fluid 2D: initial y-face velocities need nx (ny+1) entries");
  for (double t : theta)
    if (!(t >= 0 && std::isfinite(t))) throw std::invalid_argument("two-fluid 2D: initial theta must be >= 0");
  theta_ = theta;
  us_ = u_s;
  ug_ = u_g;
  vs_ = v_s;
  vg_ = v_g;
  const int nx = s_.nx, ny = s_.ny;
  for (int j = 0; j < ny; ++j) {
    const std::size_t w = std::size_t(nx + 1) * std::size_t(j), e = w + std::size_t(nx);
    if (s_.periodic_x) {  // one face: the west copy is the unknown
      us_[e] = us_[w];
      ug_[e] = ug_[w];
      continue;
    }
    for (std::size_t f : {w, e}) {
      us_[f] = 0.0;
      ug_[f] = 0.0;
    }
  }
  for (int i = 0; i < nx; ++i) {
    vs_[std::size_t(i)] = 0.0;
    vs_[std::size_t(i + nx * ny)] = 0.0;
    vg_[std::size_t(i)] = s_.u_inlet / (1.0 - alpha_[cell(i, 0)]);
  }
}

double Grid2D::jj_wall_coefficient(std::size_t cb, std::size_t ct) const {
  // tau_w / u_sl of the Johnson-Jackson wall at a y-face next to a side wall (face means of the cells)
  const double a = std::clamp(0.5 * (alpha_[cb] + alpha_[ct]), 0.0, s_.alpha_max - 1e-6);
  wall::Args<double> w;
  w.alpha_s = a;
  w.alpha_max = s_.alpha_max;
  w.rho_s = s_.rho_s;
  w.g0 = std::visit(
      [&](const auto& m) { return m(radial_distribution::Args<double>{g0_argument(a, s_.g0_alpha_limit), s_.alpha_max}); },
      s_.closures.base.radial);
  w.theta = std::max(0.5 * (theta_[cb] + theta_[ct]), 0.0);
  w.slip_wall = 1.0;
  w.specularity = s_.specularity;
  w.e_w = s_.e_wall;
  return wall::JohnsonJacksonShearStress{}(w);
}

double Grid2D::y_wall_factor(bool solids) const {
  if (!solids) return s_.gas_no_slip ? 2.0 : 0.0;
  return s_.solids_no_slip && !s_.solids_johnson_jackson ? 2.0 : 0.0;
}

std::vector<double> Grid2D::shear_stress_profile(bool solids) const {
  // the x-momentum fluxes of momentum_step (grid2d_momentum.cpp) at the horizontal faces
  const int nx = s_.nx, ny = s_.ny;
  const auto NXF = std::size_t(nx + 1);
  const std::vector<double>& u = solids ? us_ : ug_;
  std::vector<double> tau(std::size_t(ny + 1), 0.0);
  const int i0 = s_.periodic_x ? 0 : 1;
  const double n_faces = double(nx - i0);
  auto xf = [&](int i, int j) { return std::size_t(i) + NXF * std::size_t(j); };
  for (int i = i0; i < nx; ++i) {
    const std::size_t cl0 = cell(wrap_i(i - 1), 0), cr0 = cell(i, 0);
    for (int j = 1; j < ny; ++j) {
      const std::size_t cl = cell(wrap_i(i - 1), j), cr = cell(i, j);
      // solids: the corner mean of the four cells; gas: mu_g alpha_g of the face below (the gas
      // Laplacian takes its own face's mu_g alpha_g for all neighbours: not exactly conservative)
      const double mu = solids ? 0.25 * (mus_[cl] + mus_[cr] + mus_[cl - std::size_t(nx)] + mus_[cr - std::size_t(nx)])
                               : s_.mu_g * (1.0 - std::max(0.5 * (alpha_[cl - std::size_t(nx)] + alpha_[cr - std::size_t(nx)]),
                                                            s_.alpha_floor));
      tau[std::size_t(j)] += mu * (u[xf(i, j)] - u[xf(i, j - 1)]) / dy_ / n_faces;
    }
    if (!s_.moving_walls) continue;
    const std::size_t clt = cell(wrap_i(i - 1), ny - 1), crt = cell(i, ny - 1);
    auto wall = [&](std::size_t cl, std::size_t cr) {
      const double as = std::max(0.5 * (alpha_[cl] + alpha_[cr]), s_.alpha_floor);
      if (solids && s_.solids_johnson_jackson) return jj_wall_coefficient(cl, cr);
      const double mu = solids ? 0.5 * (mus_[cl] + mus_[cr]) : s_.mu_g * (1.0 - as);
      return s_.viscous ? y_wall_factor(solids) * mu / dy_ : 0.0;
    };
    tau[0] += wall(cl0, cr0) * (u[xf(i, 0)] - s_.u_wall_bottom) / n_faces;
    tau[std::size_t(ny)] += wall(clt, crt) * (s_.u_wall_top - u[xf(i, ny - 1)]) / n_faces;
  }
  return tau;
}

Grid2D::Bdf Grid2D::bdf_coefficients(double dt) const {
  // d q/dt at n+1 ~ c0 q^{n+1} - (c1 q^n - c2 q^{n-1}); variable-step BDF2 with w = dt / dt_prev
  // (the first step, and backward Euler: c2 = 0)
  if (s_.scheme == TimeScheme::bdf2 && have_prev_) {
    const double w = dt / dt_prev_;
    return {(1 + 2 * w) / ((1 + w) * dt), (1 + w) / dt, w * w / ((1 + w) * dt)};
  }
  return {1.0 / dt, 1.0 / dt, 0.0};
}

double Grid2D::stable_dt(double dt_limit) const {
  return std::min({dt_limit, s_.dt_max, s_.cfl * std::min(dx_, dy_) / std::max(max_speed(), 1e-12)});
}

double Grid2D::max_speed() const {
  // gas everywhere; solids only on faces next to a cell that holds solids (alpha_s > 1e-6): in
  // empty cells the solids velocity is a free-fall value of no consequence (no solids to move)
  const int nx = s_.nx, ny = s_.ny;
  const auto NXF = std::size_t(nx + 1);
  const double a_min = 1e-6;
  double umax = 0;
  for (double u : ug_) umax = std::max(umax, std::abs(u));
  for (double u : vg_) umax = std::max(umax, std::abs(u));
  for (int j = 0; j < ny; ++j)
    for (int i = s_.periodic_x ? 0 : 1; i < nx; ++i)
      if (std::max(alpha_[cell(wrap_i(i - 1), j)], alpha_[cell(i, j)]) > a_min)
        umax = std::max(umax, std::abs(us_[std::size_t(i) + NXF * std::size_t(j)]));
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (std::max(alpha_[cell(i, j - 1)], alpha_[cell(i, j)]) > a_min)
        umax = std::max(umax, std::abs(vs_[std::size_t(i) + std::size_t(nx) * std::size_t(j)]));
  return umax;
}

double Grid2D::step(double dt_limit) {
  const double dt = stable_dt(dt_limit);
  const bool bdf2 = s_.scheme == TimeScheme::bdf2, transport = s_.theta_mode == ThetaMode::transport;
  if (s_.sources) {
    s_.sources(*this, time_ + dt, dt, src_);
    const std::size_t nc = alpha_.size(), nxf = ug_.size(), nyf = vg_.size();
    auto ok = [](const std::vector<double>& v, std::size_t m) { return v.empty() || v.size() == m; };
    if (!ok(src_.granular_energy, nc) || !ok(src_.solids_volume, nc) || !ok(src_.gas_x, nxf) ||
        !ok(src_.solids_x, nxf) || !ok(src_.gas_y, nyf) || !ok(src_.solids_y, nyf))
      throw std::invalid_argument("two-fluid 2D: a source vector has the wrong size (cells, x-faces or y-faces)");
  }
  if (bdf2 || transport) {
    alpha_n_ = alpha_;
    theta_n_ = theta_;
  }
  if (bdf2) {
    ugn_ = ug_, usn_ = us_, vgn_ = vg_, vsn_ = vs_;
    if (!have_prev_) {
      alpha_prev_ = alpha_, theta_prev_ = theta_;
      ug_prev_ = ug_, us_prev_ = us_, vg_prev_ = vg_, vs_prev_ = vs_;
    }
  }
  {  // the BDF2 history weight of the packing limit (grid2d_packing.cpp)
    const Bdf b = bdf_coefficients(dt);
    pk_hist_ = b.c2 != 0.0 ? b.c2 / b.c0 : 0.0;
  }
  closures_step();
  momentum_step(dt);
  if (transport) theta_transport(dt);
  else theta_algebraic();
  if (bdf2) {
    std::swap(alpha_prev_, alpha_n_);
    std::swap(theta_prev_, theta_n_);
    std::swap(ug_prev_, ugn_), std::swap(us_prev_, usn_), std::swap(vg_prev_, vgn_), std::swap(vs_prev_, vsn_);
  }
  have_prev_ = true;
  dt_prev_ = dt;
  time_ += dt;
  ++steps_;
  return dt;
}

void Grid2D::run_until(double t_end) {
  while (time_ < t_end) {
    const double left = t_end - time_, dt = stable_dt(s_.dt_max);
    if (left <= 1e-9 * dt) {
      time_ = t_end;
      break;
    }
    if (left <= dt * (1 + 1e-6)) step(left);
    else if (left < 2 * dt) step(0.5 * left);
    else step(dt);
  }
}

Grid2DDiagnostics Grid2D::diagnostics() const {
  Grid2DDiagnostics d;
  d.min_alpha = *std::min_element(alpha_.begin(), alpha_.end());
  d.max_alpha = *std::max_element(alpha_.begin(), alpha_.end());
  double m = 0, mt = 0;
  for (std::size_t c = 0; c < alpha_.size(); ++c) {
    m += alpha_[c];
    mt += alpha_[c] * theta_[c];
  }
  d.solids_mass = s_.rho_s * m * dx_ * dy_;
  d.mean_theta = m > 0 ? mt / m : 0.0;
  d.max_divergence = last_div_;
  d.max_speed = max_speed();
  d.pressure_iterations = last_p_iter_;
  d.correction_iterations = last_c_iter_;
  d.theta_iterations = last_t_iter_;
  d.theta_linear_iterations = last_tl_iter_;
  d.viscous_iterations = last_v_iter_;
  d.packing_limited_faces = last_pk_faces_;
  return d;
}

double Grid2D::row_pressure(int j) const {
  double s = 0;
  for (int i = 0; i < s_.nx; ++i) s += p_[cell(i, j)];
  return s / s_.nx;
}

double Grid2D::row_alpha(int j) const {
  double s = 0;
  for (int i = 0; i < s_.nx; ++i) s += alpha_[cell(i, j)];
  return s / s_.nx;
}

double Grid2D::bed_height(double level) const {
  for (int j = s_.ny; j-- > 0;) {
    const double a = row_alpha(j);
    if (a >= level) {
      if (j + 1 == s_.ny) return s_.height;
      const double an = row_alpha(j + 1), t = (a - level) / (a - an);
      return (j + 0.5 + t) * dy_;
    }
  }
  return 0.0;
}

}  // namespace ktgf::solver::tfm
