// The 2D bed: granular temperature, transport equation (Picard + PCG) or local equilibrium.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "grid2d_detail.hpp"
#include "ktgf/solver/tfm/grid2d.hpp"

#include "ktgf/fluctuation_exchange/viscous_damping.hpp"

namespace ktgf::solver::tfm {

using detail::tvd;

void Grid2D::theta_transport(double dt) {
  // The granular energy balance of the header, per cell (volume V), after the step's continuity.
  const int nx = s_.nx, ny = s_.ny;
  const auto NX = std::size_t(nx), NXF = NX + 1;
  const auto nc = alpha_.size();
  const Bdf b = bdf_coefficients(dt);
  const bool bdf2 = b.c2 != 0.0;
  const double k32 = 1.5 * s_.rho_s, V = dx_ * dy_;
  const double a_cap = s_.alpha_max - 1e-6;
  if (twork_.size() < 10) twork_.resize(10);
  int next = 0;
  auto buf = [&]() -> std::vector<double>& {
    auto& v = twork_[std::size_t(next++)];
    v.assign(nc, 0.0);
    return v;
  };
  auto &rhs0 = buf(), &sig = buf(), &dvu = buf(), &slip = buf(), &g0 = buf(), &pi1 = buf(), &th = buf(),
       &rhs = buf(), &c0k = buf();
  tsink_.assign(nc, 0.0);
  tsrc_.assign(nc, 0.0);
  tkap_.assign(nc, 0.0);

  // old level of the time derivative, explicit TVD advection of theta with the step's solids fluxes
  // BDF2 positivity fallback (as the 1D column): where BDF2's old-level part c1 q^n - c2 q^{n-1}
  // is not positive (stiff cooling, q^{n-1} > (c1/c2) q^n) it has no positive solution and the
  // clip would set theta = 0 for ever; that cell takes a backward-Euler step (c0 = 1/dt).
  for (std::size_t c = 0; c < nc; ++c) {
    const double qn = alpha_n_[c] * theta_n_[c];
    c0k[c] = b.c0;
    rhs0[c] = bdf2 ? k32 * (b.c1 * qn - b.c2 * alpha_prev_[c] * theta_prev_[c]) : k32 * b.c0 * qn;
    if (bdf2 && !(rhs0[c] > 0) && qn > 0) {
      c0k[c] = 1.0 / dt;
      rhs0[c] = k32 * qn / dt;
    }
  }
  const std::vector<double>& tn = theta_n_;
  const bool per = s_.periodic_x;
  auto wc = [&](int i) { return per ? wrap_i(i) : i; };
  for (int j = 0; j < ny; ++j)
    for (int i = per ? 0 : 1; i < nx; ++i) {
      const std::size_t F = std::size_t(i) + NXF * std::size_t(j);
      const double m = fsx_[F];
      if (m == 0.0) continue;
      auto line = [&](int k) { return tn[cell(wc(k), j)]; };
      const double q = k32 * m * std::max(tvd(line, nx, i - 1, m > 0, per), 0.0) / dx_;
      rhs0[cell(wc(i - 1), j)] -= q;
      rhs0[cell(i, j)] += q;
    }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t F = std::size_t(i) + NX * std::size_t(j);
      const double m = fsy_[F];
      if (m == 0.0) continue;
      auto line = [&](int k) { return tn[cell(i, k)]; };
      const double q = k32 * m * std::max(tvd(line, ny, j - 1, m > 0), 0.0) / dy_;
      rhs0[cell(i, j - 1)] -= q;
      rhs0[cell(i, j)] += q;
    }
  if (s_.sources && !src_.granular_energy.empty())
    for (std::size_t c = 0; c < nc; ++c) rhs0[c] += src_.granular_energy[c];

  // strain rates of the new solids velocity: Sigma = 2 D':D', div u_s; cell slip |u_g - u_s|
  auto uc = [&](const std::vector<double>& u, int ii, int jj) {
    const std::size_t w = std::size_t(ii) + NXF * std::size_t(jj);
    return 0.5 * (u[w] + u[w + 1]);
  };
  auto vc = [&](const std::vector<double>& v, int ii, int jj) {
    const std::size_t sf = cell(ii, jj);
    return 0.5 * (v[sf] + v[sf + NX]);
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = cell(i, j), xw = std::size_t(i) + NXF * std::size_t(j);
      const double dudx = (us_[xw + 1] - us_[xw]) / dx_;
      const double dvdy = (vs_[c + NX] - vs_[c]) / dy_;
      const int jm = std::max(j - 1, 0), jp = std::min(j + 1, ny - 1);
      const int im = per ? wrap_i(i - 1) : std::max(i - 1, 0), ip = per ? wrap_i(i + 1) : std::min(i + 1, nx - 1);
      const double span_x = per ? 2.0 : double(ip - im);
      const double dudy = (uc(us_, i, jp) - uc(us_, i, jm)) / (dy_ * double(jp - jm));
      const double dvdx = (vc(vs_, ip, j) - vc(vs_, im, j)) / (dx_ * span_x);
      const double bb = 0.5 * (dudy + dvdx), tr = dudx + dvdy;
      sig[c] = 2.0 * std::max(dudx * dudx + dvdy * dvdy + 2 * bb * bb - tr * tr / 3.0, 0.0);
      dvu[c] = tr;
      slip[c] = std::hypot(uc(ug_, i, j) - uc(us_, i, j), vc(vg_, i, j) - vc(vs_, i, j));
    }
  // per-cell constants of the step: g0, pi1 = p_s(theta = 1)
  auto state = [&](std::size_t c, double theta) {
    kinetic::State<double> st;
    st.alpha_s = std::clamp(alpha_[c], 0.0, a_cap);
    st.rho_s = s_.rho_s;
    st.d_p = s_.d_p;
    st.theta = theta;
    st.e = s_.e;
    st.g0 = g0[c];
    st.alpha_max = s_.alpha_max;
    st.beta = beta_[c];
    st.rho_g = s_.rho_g;
    st.mu_g = s_.mu_g;
    st.slip = slip[c];
    return st;
  };
  std::visit(
      [&](const auto& radial) {
        for (std::size_t c = 0; c < nc; ++c)
          g0[c] = radial(radial_distribution::Args<double>{
              g0_argument(std::clamp(alpha_[c], 0.0, a_cap), s_.g0_alpha_limit), s_.alpha_max});
      },
      s_.closures.base.radial);
  std::visit(
      [&](const auto& kin) {
        using K = std::decay_t<decltype(kin)>;
        if constexpr (!std::is_same_v<K, None>)
          for (std::size_t c = 0; c < nc; ++c) pi1[c] = kin(state(c, 1.0));
      },
      s_.closures.base.kinetic_pressure);

  const bool conduct = !std::holds_alternative<None>(s_.closures.conductivity);
  if (conduct) ta_.resize(nx, ny);
  th = theta_;  // iterate: theta^n (theta_ is untouched by the momentum step)
  // linearised (a fixed number of passes, no convergence test): under BDF2 the passes start from
  // the extrapolation theta^n + r (theta^n - theta^(n-1)), r = dt / dt_prev, so that the lagged
  // coefficients are O(dt^2) off and one pass leaves an O(dt^3) local error (BDF2's own order);
  // backward Euler starts from theta^n (O(dt^2) local: first order kept)
  const bool linearised = s_.theta_iteration == ThetaIteration::linearised;
  if (linearised && bdf2 && have_prev_ && dt_prev_ > 0) {
    const double r = dt / dt_prev_;
    for (std::size_t c = 0; c < nc; ++c) th[c] = std::max(theta_n_[c] + r * (theta_n_[c] - theta_prev_[c]), 0.0);
  }
  const int passes = linearised ? std::max(s_.theta_passes, 1) : std::max(s_.theta_max_iter, 1);
  last_tl_iter_ = 0;
  // conduction-solve tolerance of a pass: linearised, theta_solve_tol; converged, an inexact-Newton
  // forcing below the previous pass's relative change (1e-4 of it, at most 1e-6; the residual is
  // relative to ||b||, and the near-singular freeboard rows amplify it in theta), never tighter than
  // 1e-12 (the former fixed tolerance): the early passes, whose change is ~1e-2 in a bubbling bed, need no 1e-12 solve.
  // (1e-3 / 1e-4 broke the periodic shift-invariance test at theta_tol 1e-12, 2e-8 vs 1e-8.)
  double prev_change = 1.0;
  int it = 0;
  for (; it < passes; ++it) {
    const double solve_tol =
        linearised ? s_.theta_solve_tol : std::max(1e-12, std::min(1e-6, 1e-4 * prev_change));
    std::fill(tsink_.begin(), tsink_.end(), 0.0);
    std::fill(tsrc_.begin(), tsrc_.end(), 0.0);
    // production mu_s Sigma (the momentum equation's kinetic viscosity, gas-free form), lagged
    std::visit(
        [&](const auto& visc) {
          using Vm = std::decay_t<decltype(visc)>;
          if constexpr (!std::is_same_v<Vm, None>)
            for (std::size_t c = 0; c < nc; ++c)
              if (th[c] > 0 && sig[c] > 0) {
                auto st = state(c, th[c]);
                st.beta = 0.0;
                tsrc_[c] += visc(st) * sig[c];
              }
        },
        s_.closures.shear_viscosity);
    // production lambda_s (div u_s)^2 by the bulk viscosity (closures.bulk_viscosity), lagged the same
    // way (the momentum equation's lambda_s, at the iterate); None: no loop
    std::visit(
        [&](const auto& bulk) {
          using Bm = std::decay_t<decltype(bulk)>;
          if constexpr (!std::is_same_v<Bm, None>)
            for (std::size_t c = 0; c < nc; ++c)
              if (th[c] > 0 && dvu[c] != 0.0) {
                auto st = state(c, th[c]);
                st.beta = 0.0;
                tsrc_[c] += bulk(st) * dvu[c] * dvu[c];
              }
        },
        s_.closures.bulk_viscosity);
    // a sink f(theta) < 0 (or source) linearised about the iterate: f ~ f* + f' (theta - theta*)
    auto linearise = [&](std::size_t c, double f, double fp, double t) {
      // dissipation-like (f <= 0): sink s = max(-f', -f/t) >= 0, source s t + f >= 0
      if (f <= 0) {
        const double sk = std::max(-fp, t > 0 ? -f / t : 0.0);
        tsink_[c] += sk;
        tsrc_[c] += std::max(sk * t + f, 0.0);
      } else {
        tsrc_[c] += f;  // a net source, lagged
      }
    };
    std::visit(
        [&](const auto& diss) {
          using Dm = std::decay_t<decltype(diss)>;
          if constexpr (!std::is_same_v<Dm, None>)
            for (std::size_t c = 0; c < nc; ++c)
              if (th[c] > 0) {
                const auto st = state(c, th[c]);
                linearise(c, -diss(st), -kinetic::d_dtheta(diss, st), th[c]);
              }
        },
        s_.closures.base.dissipation);
    std::visit(
        [&](const auto& ex) {
          using Em = std::decay_t<decltype(ex)>;
          if constexpr (!std::is_same_v<Em, None>)
            for (std::size_t c = 0; c < nc; ++c) {
              const double t = std::max(th[c], 1e-12);  // slip production is singular at theta = 0
              // alpha_s as in beta_ (floored at alpha_floor): J2 ~ beta^2 / alpha_s with beta taken at
              // the floor and the raw alpha_s below it (the freeboard) was a source without a matching
              // sink 3 beta, whose Picard iterate grew x3 per pass (theta 1e-4 -> 1e9 in 20 passes at alpha_s 1e-23)
              auto st = state(c, t);
              st.alpha_s = std::max(st.alpha_s, s_.alpha_floor);
              // a positive source f ~ theta^-1/2 (the beta-slip production J2): Newton about the
              // iterate, f ~ f* + f' (theta - theta*), f' = -f*/(2 theta*): sink f*/(2 theta*), source 1.5 f*
              auto beta_slip = [&](double f) {
                tsink_[c] += 0.5 * f / t;
                tsrc_[c] += 1.5 * f;
              };
              if constexpr (std::is_same_v<Em, fluctuation_exchange::ViscousDamping>) {
                tsink_[c] += 3.0 * st.beta;  // linear in theta: exact
              } else if constexpr (std::is_same_v<Em, fluctuation_exchange::GidaspowBetaSlip>) {
                beta_slip(ex(st));
              } else if constexpr (std::is_same_v<Em, fluctuation_exchange::VanWachemJs>) {
                tsink_[c] += 3.0 * st.beta;  // J1 exact, J2 by Newton
                beta_slip(ex.production(st));
              } else {
                linearise(c, ex(st), kinetic::d_dtheta(ex, st), t);
              }
            }
        },
        s_.closures.exchange);
    // Johnson-Jackson wall energy flux q_w into a wall cell (per volume q_w / h, h the cell size
    // normal to the wall): slip generation lagged, collisional loss linearised
    auto jj_wall_flux = [&](std::size_t c, double slip, double h) {
      wall::Args<Dual<double>> w;
      w.alpha_s = std::clamp(alpha_[c], 0.0, a_cap);
      w.alpha_max = s_.alpha_max;
      w.rho_s = s_.rho_s;
      w.g0 = g0[c];
      w.theta = Dual<double>{std::max(th[c], 0.0), 1.0};
      w.slip_wall = slip;
      w.specularity = s_.specularity;
      w.e_w = s_.e_wall;
      const Dual<double> gen = wall::JohnsonJacksonEnergyFlux{}(w);
      wall::Args<Dual<double>> w0 = w;
      w0.slip_wall = 0.0;
      const Dual<double> loss = wall::JohnsonJacksonEnergyFlux{}(w0);  // <= 0
      tsrc_[c] += (gen.v - loss.v) / h;
      linearise(c, loss.v / h, loss.d / h, th[c]);
    };
    // side walls: u_sl = the cell-centre u_s along the wall
    if (s_.solids_johnson_jackson && !per)
      for (int j = 0; j < ny; ++j)
        for (int i : {0, nx - 1}) {
          jj_wall_flux(cell(i, j), std::abs(vc(vs_, i, j)), dx_);
          if (nx == 1) break;
        }
    // moving bottom/top walls (moving_walls): slip u_s - U_w at the wall cell's centre
    if (s_.solids_johnson_jackson && s_.moving_walls)
      for (int i = 0; i < nx; ++i)
        for (int j : {0, ny - 1})
          jj_wall_flux(cell(i, j), std::abs(uc(us_, i, j) - (j == 0 ? s_.u_wall_bottom : s_.u_wall_top)), dy_);
    // compression work -p_s div u_s
    for (std::size_t c = 0; c < nc; ++c) {
      const double w = pi1[c] * dvu[c];
      if (w > 0) tsink_[c] += w;
      else tsrc_[c] -= w * th[c];
    }
    // cell equations (times V), right side clipped at 0
    double change = 0, scale = 1e-300;
    for (std::size_t c = 0; c < nc; ++c) rhs[c] = std::max((rhs0[c] + tsrc_[c]) * V, 0.0);
    if (!conduct) {
      for (std::size_t c = 0; c < nc; ++c) {
        const double a = std::max(alpha_[c], s_.alpha_floor);
        const double next = rhs[c] / ((k32 * c0k[c] * a + tsink_[c]) * V);
        change = std::max(change, std::abs(next - th[c]));
        scale = std::max(scale, next);
        th[c] = next;
      }
    } else {
      std::visit(
          [&](const auto& cond) {
            using Cm = std::decay_t<decltype(cond)>;
            if constexpr (!std::is_same_v<Cm, None>)
              for (std::size_t c = 0; c < nc; ++c) tkap_[c] = th[c] > 0 ? cond(state(c, th[c])) : 0.0;
          },
          s_.closures.conductivity);
      for (std::size_t c = 0; c < nc; ++c)
        ta_.diag[c] = (k32 * c0k[c] * std::max(alpha_[c], s_.alpha_floor) + tsink_[c]) * V;
      std::fill(ta_.east.begin(), ta_.east.end(), 0.0);
      std::fill(ta_.north.begin(), ta_.north.end(), 0.0);
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i + 1 < nx || (per && i < nx); ++i) {
          const std::size_t c = cell(i, j), ce = cell(wc(i + 1), j);
          const double t = 0.5 * (tkap_[c] + tkap_[ce]) * dy_ / dx_;
          ta_.east[c] = t;
          ta_.diag[c] += t;
          ta_.diag[ce] += t;
        }
      for (int j = 0; j + 1 < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t c = cell(i, j);
          const double t = 0.5 * (tkap_[c] + tkap_[c + NX]) * dx_ / dy_;
          ta_.north[c] = t;
          ta_.diag[c] += t;
          ta_.diag[c + NX] += t;
        }
      auto& x = twork_[9];  // solution buffer (warm start: the iterate), after the buf() slots 0-8
      x = th;
      // MG-PCG where the pressure uses it (MIC(0)-PCG was 66 % of a theta-transport bubbling run)
      if (s_.pressure_solver == PressureSolver::multigrid) last_tl_iter_ += tmg_.solve(ta_, rhs, x, solve_tol, 5000, 1e-200);
      else last_tl_iter_ += tpcg_.solve(ta_, rhs, x, solve_tol, 5000, 1e-200);
      for (std::size_t c = 0; c < nc; ++c) {
        const double next = std::max(x[c], 0.0);
        change = std::max(change, std::abs(next - th[c]));
        scale = std::max(scale, next);
        th[c] = next;
      }
    }
    // a stop needs a tight solve: a loose one may leave the warm start unchanged (change 0)
    const bool tight = solve_tol <= std::max(1e-12, 1e-3 * s_.theta_tol);
    if (!linearised && tight && change <= s_.theta_tol * scale) break;
    prev_change = change / scale;
  }
  last_t_iter_ = std::min(it + 1, passes);
  for (std::size_t c = 0; c < nc; ++c) theta_[c] = std::min(th[c], s_.theta_max);
}

void Grid2D::theta_algebraic() {
  // Local equilibrium of the theta equation: production by the solids shear stress equals the
  // collisional dissipation plus the viscous (drag) damping, with the compression work:
  //   m1 x Sigma = gamma1 x^3 + pi1 div x^2 + 3 beta x^2,  x = sqrt(theta),
  // m1 = mu_s(theta = 1) (kinetic-theory shear viscosity ~ sqrt(theta)), gamma1 = gamma_s(1)
  // (~ theta^1.5), pi1 = p_s(1) (~ theta), 3 beta from fluctuation_exchange/viscous_damping,
  // Sigma = 2 D':D'. With closures.bulk_viscosity the production gains lambda_s (div u_s)^2 = l1 x
  // tr^2 (lambda_s ~ sqrt(theta), l1 = lambda_s(theta = 1)): m1 Sigma becomes m1 Sigma + l1 tr^2.
  // The positive root of the quadratic in x; theta <= theta_max.
  const int nx = s_.nx, ny = s_.ny;
  const auto NXF = std::size_t(nx + 1);
  const double a_cap = s_.alpha_max - 1e-6;
  const fluctuation_exchange::ViscousDamping damping{};
  // the cell state at theta = 1 (the coefficients m1, gamma1, pi1, l1 of the balance scale with theta)
  auto unit_state = [&](const auto& radial, double al) {
    kinetic::State<double> st;
    st.alpha_s = al;
    st.rho_s = s_.rho_s;
    st.d_p = s_.d_p;
    st.theta = 1.0;
    st.e = s_.e;
    st.alpha_max = s_.alpha_max;
    st.g0 = radial(radial_distribution::Args<double>{g0_argument(al, s_.g0_alpha_limit), s_.alpha_max});
    return st;
  };
  // l1 = lambda_s(theta = 1) per cell at the state of the loop below (its own visit: None, no loop)
  const bool bulk = !std::holds_alternative<None>(s_.closures.bulk_viscosity);
  if (bulk) {
    lam1_.assign(alpha_.size(), 0.0);
    std::visit(
        [&](const auto& radial, const auto& bv) {
          using Bm = std::decay_t<decltype(bv)>;
          if constexpr (!std::is_same_v<Bm, None>)
            for (std::size_t c = 0; c < alpha_.size(); ++c) {
              const double al = std::min(alpha_[c], a_cap);
              if (!(al > 1e-6)) continue;
              lam1_[c] = bv(unit_state(radial, al));
            }
        },
        s_.closures.base.radial, s_.closures.bulk_viscosity);
  }
  std::visit(
      [&](const auto& radial, const auto& kin, const auto& diss, const auto& visc) {
        using K = std::decay_t<decltype(kin)>;
        using Dm = std::decay_t<decltype(diss)>;
        using Vm = std::decay_t<decltype(visc)>;
        if constexpr (std::is_same_v<Dm, None> || std::is_same_v<Vm, None>) {
          return;  // no local balance without dissipation and shear production: theta stays
        } else {
          auto uc = [&](int ii, int jj) {
            const std::size_t w = std::size_t(ii) + NXF * std::size_t(jj);
            return 0.5 * (us_[w] + us_[w + 1]);
          };
          auto vc = [&](int ii, int jj) {
            const std::size_t s = cell(ii, jj);
            return 0.5 * (vs_[s] + vs_[s + std::size_t(nx)]);
          };
          for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
              const std::size_t c = cell(i, j);
              const double al = std::min(alpha_[c], a_cap);
              if (!(al > 1e-6)) {
                theta_[c] = 0.0;
                continue;
              }
              kinetic::State<double> st = unit_state(radial, al);
              st.beta = beta_[c];
              const double m1 = visc(st), gamma1 = diss(st), damp = -damping(st);
              double pi1 = 0;
              if constexpr (!std::is_same_v<K, None>) pi1 = kin(st);
              const std::size_t xw = std::size_t(i) + NXF * std::size_t(j);
              const double dudx = (us_[xw + 1] - us_[xw]) / dx_;
              const double dvdy = (vs_[c + std::size_t(nx)] - vs_[c]) / dy_;
              const int jm = std::max(j - 1, 0), jp = std::min(j + 1, ny - 1);
              const bool per = s_.periodic_x;
              const int im = per ? wrap_i(i - 1) : std::max(i - 1, 0), ip = per ? wrap_i(i + 1) : std::min(i + 1, nx - 1);
              const double span_x = per ? 2.0 : double(ip - im);
              const double dudy = (uc(i, jp) - uc(i, jm)) / (dy_ * double(jp - jm));
              const double dvdx = (vc(ip, j) - vc(im, j)) / (dx_ * span_x);
              const double b = 0.5 * (dudy + dvdx), tr = dudx + dvdy;
              const double sigma = 2.0 * std::max(dudx * dudx + dvdy * dvdy + 2 * b * b - tr * tr / 3.0, 0.0);
              const double lin = pi1 * tr + damp;
              // (bulk off: the former expression, evaluated in the same order, so bit-identical)
              const double disc = bulk ? lin * lin + 4 * gamma1 * (m1 * sigma + lam1_[c] * tr * tr)
                                       : lin * lin + 4 * gamma1 * m1 * sigma;
              const double x = (-lin + std::sqrt(disc)) / (2 * gamma1);
              theta_[c] = std::min(x * x, s_.theta_max);
            }
        }
      },
      s_.closures.base.radial, s_.closures.base.kinetic_pressure, s_.closures.base.dissipation,
      s_.closures.shear_viscosity);
}

}  // namespace ktgf::solver::tfm
