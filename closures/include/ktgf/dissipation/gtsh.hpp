#pragma once
#include <array>

#include "ktgf/dissipation/dissipation.hpp"
#include "ktgf/kinetic/gtsh.hpp"

namespace ktgf::dissipation {

// Garzo, Tenneti, Subramaniam & Hrenya (2012), eq. (6.26), zeroth order: gamma_s = (3/2) n T zeta0,
//   zeta0 = (4/3) sqrt(pi) (1-e^2) chi (1 + 3 a2/16) n d^2 sqrt(theta)  (= nu0 (5/12) chi (1-e^2)(1 + 3a2/16)),
// the Garzo-Dufty form with c* = 2 a2(gas). The drag dissipation 3 n gamma theta and the slip source are
// fluctuation_exchange/gtsh. The first-order div u term (eqs. 7.25-7.29) is dissipation/gtsh_first_order.
// MFiX: EDT_s_ip (calc_gtsh_energy_dissipation_ss) times (3/2) rop_s theta in source_granular_energy_gd.
struct Gtsh {
  static constexpr auto inputs = kinetic::gtsh::inputs;
  static constexpr InputValidity validity[] = {{"alpha_s", {0.0, 0.5}}};
  static constexpr ModelMeta meta{
      "dissipation/gtsh", "Garzo-Tenneti-Subramaniam-Hrenya collisional dissipation (zeroth order)",
      R"(\gamma_s = \frac{12(1-e^2) g_0}{d_p\sqrt\pi}\rho_s\alpha_s^2\theta^{3/2}\left(1+\frac{3}{16}a_2\right))",
      kinetic::gtsh::citation,
      validity,
      {},
      "Collisional part only (zeroth order, a2 with gas). Gas drag dissipation and slip production: "
      "fluctuation_exchange/gtsh. First-order (div u) cooling-rate term of eqs. 7.25-7.29: dissipation/gtsh_first_order."};
  template <class T> T operator()(const Args<T>& s) const noexcept {
    return kinetic::garzo_dufty::collisional_dissipation(s, T(2) * kinetic::gtsh::a2(s));
  }
};

// GTSH (2012) first-order cooling rate, eqs. (7.25)-(7.29): zeta = zeta0 + zeta_U div u, zeta_U = rho10 + rho11
// (kinetic::gtsh::zeta_u, as MFiX calc_gtsh_energy_dissipation_ss codes it incl. W. Fullmer's correction).
// Returned as the coefficient of div u in the dissipation: gamma_s = gamma_s0 + C_U div u,
//   C_U = (3/2) n T zeta_U = (3/2) rho_s alpha_s theta zeta_U  [Pa]   (MFiX: EDvel_sM_ip times (3/2) rop_s theta).
// rho10 = -2 (1-e^2) phi chi is Garzo-Dufty's (and Lun et al. 1984's -3(1-e^2) rho_s alpha_s^2 g0 theta div u);
// the kinetic part rho11 is small (gas-free: < 0.6 % of rho10) and differs from GD99's (MFiX GD_99 zeta1) by up to
// a factor 2-9 (documented in the tests), so the gas-free zeta_U agrees with GD99's to 1.1 %. Zero at e = 1.
// Negative for e < 1 (compression, div u < 0, adds dissipation).
struct GtshFirstOrder {
  double eps_m = kinetic::gtsh::default_eps_m;
  static constexpr auto inputs = kinetic::gtsh::inputs;
  static constexpr InputValidity validity[] = {{"alpha_s", {0.0, 0.5}}};
  static constexpr ParamInfo params[] = {kinetic::gtsh::eps_m_param};
  static constexpr ModelMeta meta{
      "dissipation/gtsh_first_order", "GTSH first-order (div u) dissipation coefficient C_U",
      R"(\gamma_s = \gamma_{s0} + C_U\nabla\cdot u,\;C_U = \tfrac32\rho_s\alpha_s\theta\,\zeta_U,\;\zeta_U = -2(1-e^2)\alpha_s g_0 + \rho_{11})",
      kinetic::gtsh::citation,
      validity,
      params,
      "Output C_U [Pa]: the coefficient of div u_s in the collisional dissipation (gamma_s0 = dissipation/gtsh). "
      "Eqs. 7.25-7.29 as MFiX transcribes them (paper not re-read); the gas enters through a2, gamma and xi in "
      "rho11's denominator."};
  template <class T> T operator()(const Args<T>& s) const noexcept {
    return T(1.5) * s.rho_s * s.alpha_s * s.theta * kinetic::gtsh::zeta_u(s, eps_m);
  }
};

}  // namespace ktgf::dissipation
