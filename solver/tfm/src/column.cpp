#include "ktgf/solver/tfm/column.hpp"

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ktgf::solver::tfm {

namespace {

// van Leer limited upwind face value of q for a velocity of sign `positive` at face f
// (between cells f-1 and f).
double tvd_face(const std::vector<double>& q, int f, bool positive) {
  const int n = static_cast<int>(q.size());
  auto at = [&](int k) { return q[static_cast<std::size_t>(std::clamp(k, 0, n - 1))]; };
  const int up = positive ? f - 1 : f, down = positive ? f : f - 1, upup = positive ? f - 2 : f + 1;
  const double d1 = at(down) - at(up), d0 = at(up) - at(upup);
  double phi = 0;
  if (d1 * d0 > 0) {
    const double r = d0 / d1;
    phi = (r + std::abs(r)) / (1 + std::abs(r));
  }
  return at(up) + 0.5 * phi * d1;
}

// Solve a tridiagonal system with GSL (diag, upper, lower, rhs -> x).
void solve_tridiag(std::vector<double>& diag, std::vector<double>& upper, std::vector<double>& lower,
                   std::vector<double>& rhs, std::vector<double>& x) {
  const std::size_t n = diag.size();
  if (n == 1) {
    x[0] = rhs[0] / diag[0];
    return;
  }
  gsl_vector_view d = gsl_vector_view_array(diag.data(), n), u = gsl_vector_view_array(upper.data(), n - 1),
                  l = gsl_vector_view_array(lower.data(), n - 1), b = gsl_vector_view_array(rhs.data(), n),
                  xv = gsl_vector_view_array(x.data(), n);
  if (gsl_linalg_solve_tridiag(&d.vector, &u.vector, &l.vector, &b.vector, &xv.vector) != 0)
    throw std::runtime_error("two-fluid column: tridiagonal solve failed");
}

}  // namespace

Column::Column(ColumnSetup setup) : s_(std::move(setup)), dx_(s_.height / s_.cells) {
  if (s_.cells < 1) throw std::invalid_argument("cells must be >= 1");
  if (!(s_.height > 0)) throw std::invalid_argument("height must be > 0");
  const auto n = static_cast<std::size_t>(s_.cells);
  alpha_.assign(n, 0.0);
  theta_.assign(n, 0.0);
  p_.assign(n, 0.0);
  us_.assign(n + 1, 0.0);
  ug_.assign(n + 1, 0.0);
  fs_.assign(n + 1, 0.0);
}

void Column::initialise(const std::vector<double>& alpha_s, double theta) {
  if (alpha_s.size() != alpha_.size()) throw std::invalid_argument("initial alpha_s has the wrong number of cells");
  for (double a : alpha_s)
    if (!(a >= 0 && a < s_.alpha_max)) throw std::invalid_argument("initial alpha_s outside [0, alpha_max)");
  alpha_ = alpha_s;
  std::fill(theta_.begin(), theta_.end(), theta);
  for (std::size_t f = 0; f < ug_.size(); ++f) {
    const std::size_t k = std::min(f, alpha_.size() - 1);
    ug_[f] = s_.u_inlet / (1.0 - alpha_[k]);
    us_[f] = 0.0;
  }
  std::fill(fs_.begin(), fs_.end(), 0.0);
  alpha_prev_ = alpha_;
  theta_prev_ = theta_;
  us_prev_ = us_;
  ug_prev_ = ug_;
  have_prev_ = false;
  time_ = 0;
  steps_ = 0;
}

void Column::initialise(const std::vector<double>& alpha_s, const std::vector<double>& theta,
                        const std::vector<double>& u_s) {
  initialise(alpha_s, 0.0);
  if (theta.size() != theta_.size()) throw std::invalid_argument("initial theta has the wrong number of cells");
  if (u_s.size() != us_.size()) throw std::invalid_argument("initial u_s needs cells + 1 faces");
  for (double t : theta)
    if (!(t >= 0)) throw std::invalid_argument("initial theta must be >= 0");
  theta_ = theta;
  const std::size_t n = alpha_.size();
  for (std::size_t f = 1; f < n; ++f) {
    const double a = std::max(0.5 * (alpha_[f - 1] + alpha_[f]), s_.alpha_floor);
    us_[f] = u_s[f];
    ug_[f] = (s_.u_inlet - a * us_[f]) / (1.0 - a);
  }
  theta_prev_ = theta_;
  us_prev_ = us_;
  ug_prev_ = ug_;
}

double Column::stable_dt(double dt_limit) const {
  double umax = 1e-12;
  for (double u : us_) umax = std::max(umax, std::abs(u));
  for (double u : ug_) umax = std::max(umax, std::abs(u));
  return std::min({dt_limit, s_.dt_max, s_.cfl * dx_ / umax});
}

Column::Bdf Column::bdf_coefficients(double dt) const {
  // d q/dt at n+1 ~ c0 q^{n+1} - (c1 q^n - c2 q^{n-1}); variable-step BDF2 with w = dt / dt_prev
  if (s_.scheme == TimeScheme::bdf2 && have_prev_) {
    const double w = dt / dt_prev_;
    return {(1 + 2 * w) / ((1 + w) * dt), (1 + w) / dt, w * w / ((1 + w) * dt)};
  }
  return {1.0 / dt, 1.0 / dt, 0.0};
}

double Column::step(double dt_limit) {
  const double dt = stable_dt(dt_limit);
  const auto alpha_n = alpha_;
  const auto theta_n = theta_;
  const auto us_n = us_, ug_n = ug_;
  if (s_.sources) {
    s_.sources(*this, time_ + dt, dt, src_);
    const std::size_t n = alpha_.size();
    auto ok = [](const std::vector<double>& v, std::size_t m) { return v.empty() || v.size() == m; };
    if (!ok(src_.solids_volume, n) || !ok(src_.granular_energy, n) || !ok(src_.gas_momentum, n + 1) ||
        !ok(src_.solids_momentum, n + 1))
      throw std::invalid_argument("two-fluid column: a source vector has the wrong size (cells or cells + 1)");
  }
  if (s_.momentum && s_.cells > 1) momentum_step(dt);
  if (s_.theta_equation) theta_step(dt, alpha_n, theta_n);
  alpha_prev_ = alpha_n;
  theta_prev_ = theta_n;
  us_prev_ = us_n;
  ug_prev_ = ug_n;
  have_prev_ = true;
  dt_prev_ = dt;
  time_ += dt;
  ++steps_;
  return dt;
}

void Column::run_until(double t_end) {
  // Never end on a sliver of a step (it would make the inertia terms ill-conditioned):
  // when less than two stable steps remain, take two equal halves.
  while (time_ < t_end) {
    const double left = t_end - time_, dt = stable_dt(s_.dt_max);
    if (left <= 1e-9 * dt) {  // rounding residue of the accumulated time: snap, do not step
      time_ = t_end;
      break;
    }
    if (left <= dt * (1 + 1e-6)) step(left);
    else if (left < 2 * dt) step(0.5 * left);
    else step(dt);
  }
}

void Column::momentum_step(double dt) {
  const int n = s_.cells;
  const auto N = static_cast<std::size_t>(n);
  const Bdf b = bdf_coefficients(dt);
  const double c0 = b.c0;
  const double a_cap = s_.alpha_max - 1e-6;  // closures see alpha_s below alpha_max (documented)

  // Solids pressure P = kinetic + frictional per cell, and G = dP/dalpha_s (dual number).
  std::vector<double> P(N), G(N);
  std::visit(
      [&](const auto& radial, const auto& kin, const auto& fric) {
        for (std::size_t k = 0; k < N; ++k) {
          const Dual<double> a{std::min(alpha_[k], a_cap), 1.0};
          const Dual<double> total = solids_pressure_with_slope(radial, kin, fric, s_, a, theta_[k]);
          P[k] = total.v;
          G[k] = std::max(total.d, 0.0);
        }
      },
      s_.closures.radial, s_.closures.kinetic_pressure, s_.closures.friction_pressure);

  // Face systems: predictor velocities, their sensitivity c_f to the solids-pressure gradient.
  // Momentum is in non-conservative form, alpha (du/dt + u du/dx), first-order upwind. Known
  // limitation (measured): in a bubbling 1D bed the time-mean pressure drop exceeds the bed
  // weight by 2-5 %, growing with resolution (the discrete total momentum is not conserved).
  // A conservative face-volume form fixed the mean (to 1e-4) but sustained a time oscillation
  // in packed beds; resolving that is the next step for this solver.
  std::vector<double> us_star(N + 1, 0.0), cf(N + 1, 0.0), af(N + 1, 0.0), grad_p(N + 1, 0.0);
  std::vector<double> coef_ag(N + 1, 0.0), coef_bg(N + 1, 0.0), coef_beta(N + 1, 0.0);
  const double j = s_.u_inlet;
  const std::vector<double>&sg = src_.gas_momentum, &ss = src_.solids_momentum, &sv = src_.solids_volume;
  // Solids convection, upwind in the solids volume flux: the control volume of face f gains the
  // momentum of the upstream face with that face's own continuity flux q = aup u_s (previous
  // velocities): (1/dx) [max(q_{f-1}, 0) (u_f - u_{f-1}) + max(-q_{f+1}, 0) (u_f - u_{f+1})].
  // It is the non-conservative form derived from the conservative one by subtracting continuity,
  // and momentum enters a face only with solids that really move (a face whose donor cell is empty
  // carries q = 0). The plain form alpha u du/dx let the ghost velocity of the empty faces above a
  // bed surface push on the surface face: +10-15 % on the packed-bed pressure drop below U_mf with
  // a free surface, +1.5-4 % over the bed weight when fluidised (measured, tfm_fluidization).
  std::vector<double> q_face(N + 1, 0.0);
  for (int f = 1; f < n; ++f)
    q_face[std::size_t(f)] = std::max(tvd_face(alpha_, f, us_[std::size_t(f)] > 0), 0.0) * us_[std::size_t(f)];
  std::visit(
      [&](const auto& drag) {
        for (int f = 1; f < n; ++f) {
          const auto F = static_cast<std::size_t>(f);
          const double a = std::max(0.5 * (alpha_[F - 1] + alpha_[F]), s_.alpha_floor);
          const double ag = 1.0 - a;
          const double slip = std::abs(ug_[F] - us_[F]);
          const double beta = drag(drag::Args<double>{std::min(a, a_cap), s_.rho_g, s_.mu_g, s_.d_p, slip});
          // time-derivative right-hand sides (BE or BDF2)
          const double rg = b.c1 * ug_[F] - b.c2 * ug_prev_[F];
          const double rs = b.c1 * us_[F] - b.c2 * us_prev_[F];
          // explicit first-order upwind convection u du/dx
          auto conv = [&](const std::vector<double>& u) {
            const double du = u[F] > 0 ? u[F] - u[F - 1] : u[F + 1] - u[F];
            return u[F] * du / dx_;
          };
          const double a_g = s_.rho_g * ag * c0 + beta, a_s = s_.rho_s * a * c0 + beta;
          double b_g = s_.rho_g * ag * (rg - conv(ug_)) - ag * s_.rho_g * s_.g;
          const double conv_s =
              (std::max(q_face[F - 1], 0.0) * (us_[F] - us_[F - 1]) + std::max(-q_face[F + 1], 0.0) * (us_[F] - us_[F + 1])) / dx_;
          double b_s = s_.rho_s * (a * rs - conv_s) - a * s_.rho_s * s_.g - (P[F] - P[F - 1]) / dx_;
          if (!sg.empty()) b_g += sg[F];
          if (!ss.empty()) b_s += ss[F];
          // eliminate the pressure gradient, then the flux constraint ag u_g + a u_s = j
          const double A = a * a_g + ag * beta, B = a * beta + ag * a_s, R = a * b_g - ag * b_s;
          const double D = A * a / ag + B;
          const double u_s = (A * j / ag - R) / D;
          const double u_g = (j - a * u_s) / ag;
          us_star[F] = u_s;
          cf[F] = ag / D;
          af[F] = a;
          (void)u_g;
          coef_ag[F] = a_g;
          coef_bg[F] = b_g;
          coef_beta[F] = beta;
        }
      },
      s_.closures.drag);

  // Solids fraction correction: implicit solids-pressure gradient, conservative by construction.
  std::vector<double> flux(N + 1, 0.0), aup(N + 1, 0.0);
  for (int f = 1; f < n; ++f) {
    const auto F = static_cast<std::size_t>(f);
    aup[F] = std::max(tvd_face(alpha_, f, us_star[F] > 0), 0.0);
    flux[F] = aup[F] * us_star[F];
  }
  const double r = dt / (dx_ * dx_);
  std::vector<double> diag(N), upper(N > 1 ? N - 1 : 1), lower(N > 1 ? N - 1 : 1), rhs(N), delta(N);
  for (std::size_t k = 0; k < N; ++k) {
    const double wp = (k + 1 < N) ? aup[k + 1] * cf[k + 1] : 0.0;  // face above
    const double wm = (k > 0) ? aup[k] * cf[k] : 0.0;              // face below
    diag[k] = 1.0 + r * G[k] * (wp + wm);
    if (k + 1 < N) upper[k] = -r * wp * G[k + 1];
    if (k > 0) lower[k - 1] = -r * wm * G[k - 1];
    rhs[k] = -(dt / dx_) * (flux[k + 1] - flux[k]);
  }
  if (!sv.empty())
    for (std::size_t k = 0; k < N; ++k) rhs[k] += dt * sv[k];
  solve_tridiag(diag, upper, lower, rhs, delta);

  for (int f = 1; f < n; ++f) {
    const auto F = static_cast<std::size_t>(f);
    const double u_s = us_star[F] - cf[F] * (G[F] * delta[F] - G[F - 1] * delta[F - 1]) / dx_;
    const double a = af[F];
    us_[F] = u_s;
    ug_[F] = (j - a * u_s) / (1.0 - a);
    fs_[F] = aup[F] * u_s;  // the face flux that moved alpha_s (alpha_s += delta is its divergence)
    // the gas pressure gradient that balances the corrected velocities (gas momentum)
    grad_p[F] = (coef_bg[F] - coef_ag[F] * ug_[F] + coef_beta[F] * u_s) / (1.0 - a);
  }
  for (std::size_t k = 0; k < N; ++k) alpha_[k] += delta[k];
  // keep the stored gas velocity consistent with the flux constraint at the new alpha_s, so the
  // next step's gas inertia sees only the physical change of velocity
  for (int f = 1; f < n; ++f) {
    const auto F = static_cast<std::size_t>(f);
    const double a = std::max(0.5 * (alpha_[F - 1] + alpha_[F]), s_.alpha_floor);
    ug_[F] = (j - a * us_[F]) / (1.0 - a);
  }
  us_[0] = us_[N] = 0.0;
  ug_[0] = j / (1.0 - alpha_[0]);
  ug_[N] = j / (1.0 - alpha_[N - 1]);

  // Pressure: p = 0 in the top cell, integrated down with the face gradients.
  p_[N - 1] = 0.0;
  for (std::size_t k = N - 1; k-- > 0;) p_[k] = p_[k + 1] - grad_p[k + 1] * dx_;
}

void Column::theta_step(double dt, const std::vector<double>& alpha_n, const std::vector<double>& theta_n) {
  const auto N = alpha_.size();
  const Bdf b = bdf_coefficients(dt);
  const double c0 = b.c0;
  const double a_cap = s_.alpha_max - 1e-6;
  const double k32 = 1.5 * s_.rho_s;
  // Old-level part of the time derivative of alpha theta, and explicit upwind advection.
  // BDF2 positivity fallback: where the old-level part c1 q^n - c2 q^{n-1} is not positive (fast
  // cooling, q^{n-1} > (c1/c2) q^n: stiff dissipation with K sqrt(theta) dt >> 1), BDF2 has no
  // positive solution and the clip would set theta = 0, a fixed point of the cooling law. That cell
  // takes a backward-Euler step instead (first order there, positive). Measured on tfm_hcs at
  // alpha_s = 0.6, theta0 = 1, dt = 5e-4 s (K sqrt(theta0) dt = 5): theta fell to 0 at step 2.
  std::vector<double> rhs(N), c0k(N, c0), adv(N, 0.0), div(N, 0.0);
  for (std::size_t k = 0; k < N; ++k) {
    rhs[k] = b.c1 * alpha_n[k] * theta_n[k] - b.c2 * alpha_prev_[k] * theta_prev_[k];
    if (b.c2 > 0 && !(rhs[k] > 0) && alpha_n[k] * theta_n[k] > 0) {
      rhs[k] = alpha_n[k] * theta_n[k] / dt;
      c0k[k] = 1.0 / dt;
    }
  }
  // Advection with the continuity's own solids flux fs (the face flux whose divergence moved
  // alpha_s in momentum_step) times a TVD face value of theta, as the 2D solver (grid2d_theta.cpp):
  // with continuity, the discrete (alpha theta)^{n+1} is then alpha^{n+1} times a weighted mean
  // of the thetas that entered the cell. The former flux, a separate TVD face value of the
  // product alpha theta times u_s, is not that: at a bed surface the limiter of alpha_s took the
  // (empty) downwind value while the one of alpha theta took the upwind value, so a face carried
  // 1.7e-9 m/s of solids with 2.6e-7 m^3/s^3 of alpha theta: theta 156 per unit solids, 540 x the
  // donor cell's 0.29 (measured, 40 cells, u_inlet 0.25, t = 0.284 s: theta 176 at alpha_s 1.7e-10).
  if (s_.momentum && N > 1) {
    std::vector<double> fq(N + 1, 0.0);
    for (std::size_t f = 1; f < N; ++f)
      if (fs_[f] != 0.0) fq[f] = fs_[f] * std::max(tvd_face(theta_n, int(f), fs_[f] > 0), 0.0);
    for (std::size_t k = 0; k < N; ++k) {
      adv[k] = (fq[k + 1] - fq[k]) / dx_;
      div[k] = (us_[k + 1] - us_[k]) / dx_;
    }
  }
  // Per cell: kinetic-pressure coefficient pi = p_s / theta (the pressures are linear in theta),
  // and the state for the dissipation.
  std::vector<kinetic::State<double>> st(N);
  std::vector<double> pi(N, 0.0);
  std::visit(
      [&](const auto& radial, const auto& kin) {
        using K = std::decay_t<decltype(kin)>;
        for (std::size_t k = 0; k < N; ++k) {
          auto& x = st[k];
          x.alpha_s = std::min(alpha_[k], a_cap);
          x.rho_s = s_.rho_s;
          x.d_p = s_.d_p;
          x.e = s_.e;
          x.alpha_max = s_.alpha_max;
          x.g0 = radial(radial_distribution::Args<double>{x.alpha_s, s_.alpha_max});
          x.theta = 1.0;
          if constexpr (!std::is_same_v<K, None>) pi[k] = kin(x);
        }
      },
      s_.closures.radial, s_.closures.kinetic_pressure);

  // Picard iteration on the lagged sink coefficients: every linear solve keeps theta >= 0.
  std::vector<double> th = theta_;
  const std::vector<double>& se = src_.granular_energy;
  int it = 0;
  for (; it < 200; ++it) {
    double change = 0, scale = 1e-300;
    std::visit(
        [&](const auto& diss) {
          using Dm = std::decay_t<decltype(diss)>;
          for (std::size_t k = 0; k < N; ++k) {
            const double a = std::max(alpha_[k], s_.alpha_floor);
            double sink = 0, src = 0;
            if constexpr (!std::is_same_v<Dm, None>) {
              if (th[k] > 0) {
                auto x = st[k];
                x.theta = th[k];
                sink += diss(x) / th[k];
              }
            }
            if (div[k] > 0) sink += pi[k] * div[k];
            else src += -pi[k] * div[k] * th[k];
            const double num = k32 * (rhs[k] - adv[k]) + src + (se.empty() ? 0.0 : se[k]);
            const double next = std::max(num, 0.0) / (k32 * c0k[k] * a + sink);
            change = std::max(change, std::abs(next - th[k]));
            scale = std::max(scale, std::abs(next));
            th[k] = next;
          }
        },
        s_.closures.dissipation);
    if (change <= 1e-14 * scale) break;
  }
  last_theta_iterations_ = it + 1;
  theta_ = th;
}

ColumnDiagnostics Column::diagnostics() const {
  ColumnDiagnostics d;
  d.min_alpha = *std::min_element(alpha_.begin(), alpha_.end());
  d.max_alpha = *std::max_element(alpha_.begin(), alpha_.end());
  for (double a : alpha_) {
    d.solids_mass += s_.rho_s * a * dx_;
    d.gas_mass += s_.rho_g * (1.0 - a) * dx_;
  }
  d.pressure_drop = p_.front() - p_.back();
  d.bed_height = interface_height(0.5 * d.max_alpha);
  d.theta_iterations = last_theta_iterations_;
  return d;
}

double Column::interface_height(double level) const {
  const auto N = alpha_.size();
  for (std::size_t k = N; k-- > 0;) {
    if (alpha_[k] >= level) {
      if (k + 1 == N) return s_.height;
      // linear between centres k and k+1
      const double xk = (double(k) + 0.5) * dx_, t = (alpha_[k] - level) / (alpha_[k] - alpha_[k + 1]);
      return xk + t * dx_;
    }
  }
  return 0.0;
}

double Column::sediment_height(double level) const {
  const auto N = alpha_.size();
  for (std::size_t k = 0; k < N; ++k) {
    if (alpha_[k] < level) {
      if (k == 0) return 0.0;
      const double xk = (double(k) - 0.5) * dx_, t = (alpha_[k - 1] - level) / (alpha_[k - 1] - alpha_[k]);
      return xk + t * dx_;
    }
  }
  return s_.height;
}

}  // namespace ktgf::solver::tfm
