#pragma once
#include <array>

#include "ktgf/kinetic/gtsh.hpp"
#include "ktgf/shear_viscosity/shear_viscosity.hpp"

namespace ktgf::shear_viscosity {

// Garzo, Tenneti, Subramaniam & Hrenya (2012), eqs. (7.3)-(7.9) with the gas inputs of section 8:
//   mu_s = eta_k [1 + (4/5) phi chi (1+e)] + (3/5) lambda,   lambda = eta0 (128/(5 pi)) phi^2 chi (1+e)(1 - a2/16),
//   eta_k = n T [1 - (2/5)(1+e)(1-3e) phi chi] / (nu_eta - zeta0/2 + xi/(2 theta) + gamma/m),
//   nu_eta = nu0 (chi/4)(3-e)(1+e)(1 + 7 a2/16), zeta0 = nu0 (5/12) chi (1-e^2)(1 + 3 a2/16),
//   gamma/m = R_diss/tau_st, xi = d |U|^2 S*/(6 tau_st^2 sqrt(pi theta)), tau_st = rho_s d^2/(18 mu_g),
//   a2 from eqs. 6.22-6.25, 8.10 (kinetic/gtsh.hpp).
// The gas enters through mu_g (drag on fluctuations, R_diss) and slip (xi, a2), not through the mean
// drag beta. Without gas (mu_g -> 0) it is the Garzo-Dufty form with a2 = c*/2, except the Sonine
// correction of nu_eta: GTSH (1 + 7 a2/16), GD99 as coded in MFiX (1 - c*/64): mu_s differs by < 1 % for
// e >= 0.9, 3 % at e = 0.5, 12 % at e = 0 (tested); equal at e = 1.
// MFiX (gt_pde_gtsh) differences: see kinetic/gtsh.hpp (R_diss, S* for phi < 0.1; nu_eta 0.7375 in one
// revision; a2 cut-off at Re_T < 2e-4).
struct Gtsh {
  double eps_m = kinetic::gtsh::default_eps_m;
  static constexpr auto inputs = kinetic::gtsh::inputs;
  static constexpr InputValidity validity[] = {{"alpha_s", {0.0, 0.5}}};
  static constexpr ParamInfo params[] = {kinetic::gtsh::eps_m_param};
  static constexpr ModelMeta meta{
      "shear_viscosity/gtsh", "Garzo-Tenneti-Subramaniam-Hrenya (gas-solid Enskog)",
      R"(\mu_s = \eta_k\left[1+\tfrac45\alpha_s g_0(1+e)\right]+\tfrac35\lambda,\;)"
      R"(\eta_k = \frac{\rho_s\alpha_s\theta\left[1-\tfrac25(1+e)(1-3e)\alpha_s g_0\right]}{\nu_\eta-\zeta_0/2+\xi/(2\theta)+\gamma/m})",
      kinetic::gtsh::citation,
      validity,
      params,
      "Gas effects via mu_g (gamma = 3 pi mu_g d R_diss, Stokes R_diss of Sangani et al. 1996) and slip (xi with "
      "S* of Wylie et al. 2003, a2). beta is not read. Validity: the DNS/theory comparison of GTSH covers "
      "alpha_s <= 0.5. MFiX differences listed in kinetic/gtsh.hpp."};

  template <class T> T bulk(const Args<T>& s, const T& a) const noexcept {
    return kinetic::garzo_dufty::eta0(s) * kinetic::garzo_dufty::bulk_star(s.alpha_s, s.g0, s.e, T(2) * a);
  }
  /// Kinetic part eta_k.
  template <class T> T kinetic_part(const Args<T>& s) const noexcept {
    return kinetic::gtsh::eta_k(s, kinetic::gtsh::a2(s), eps_m);
  }
  template <class T> T operator()(const Args<T>& s) const noexcept {
    const T a = kinetic::gtsh::a2(s);
    return kinetic::gtsh::eta_k(s, a, eps_m) * (T(1) + T(0.8) * s.alpha_s * s.g0 * (T(1) + s.e)) + T(0.6) * bulk(s, a);
  }
};

}  // namespace ktgf::shear_viscosity
