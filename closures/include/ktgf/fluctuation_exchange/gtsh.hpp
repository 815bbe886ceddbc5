#pragma once
#include <array>

#include "ktgf/fluctuation_exchange/fluctuation_exchange.hpp"
#include "ktgf/kinetic/gtsh.hpp"

namespace ktgf::fluctuation_exchange {

// Garzo, Tenneti, Subramaniam & Hrenya (2012), energy balance eq. (4.9) with eqs. (8.1)-(8.2):
// the gas (i) drags the particle fluctuations, a sink -3 n gamma theta = -(3/2) rho_s alpha_s theta (2 gamma/m)
//   = -54 alpha_s mu_g R_diss theta / d_p^2 (R_diss = 1: Gidaspow's -3 beta_Stokes theta), and (ii) drives
// them through slip-induced gas fluctuations, a source (3/2) rho_s alpha_s xi
//   = 81 alpha_s mu_g^2 |U|^2 S* / (rho_s d_p^3 sqrt(pi theta))  (S* -> 1/g0 as alpha_s -> 0: Koch-Sangani 1999's 81 ...).
// Sign convention: positive = source to the solids fluctuations. MFiX: Sgama_lhs = 3 NU_PM G_gtsh and
// Spsi_rhs = 1.5 ROP_s xsi_gtsh in source_granular_energy_gd.
struct GtshDragDissipation {
  double eps_m = kinetic::gtsh::default_eps_m;
  static constexpr auto inputs = kinetic::gtsh::inputs;
  static constexpr InputValidity validity[] = {{"alpha_s", {0.0, 0.5}}};
  static constexpr ParamInfo params[] = {kinetic::gtsh::eps_m_param};
  static constexpr ModelMeta meta{
      "fluctuation_exchange/gtsh_drag_dissipation", "GTSH viscous (drag) dissipation of fluctuations",
      R"(\phi_{gs} = -3 n \gamma\theta = -\frac{54\,\alpha_s\mu_g R_{diss}\theta}{d_p^2},\;R_{diss}=1+3\sqrt{\alpha_s/2}+\tfrac{135}{64}\alpha_s\ln\alpha_s+11.26\alpha_s(1-5.1\alpha_s+16.57\alpha_s^2-21.77\alpha_s^3)-\alpha_s g_0\ln\epsilon_m)",
      kinetic::gtsh::citation,
      validity,
      params,
      "Non-positive (a sink). R_diss of Sangani et al. (1996), Stokes flow, as in GTSH (2012); MFiX 21.3 adds a "
      "K(phi) Re_T inertial term (Yi et al. 2013), MFiX 2016 uses 1 + 3 sqrt(phi/2) below phi = 0.1."};
  template <class T> T operator()(const Args<T>& s) const noexcept {
    return -T(3) * s.rho_s * s.alpha_s * s.theta * kinetic::gtsh::gamma_over_m(s, eps_m);
  }
};

struct GtshSlipProduction {
  static constexpr auto inputs = kinetic::gtsh::inputs;
  static constexpr InputValidity validity[] = {{"alpha_s", {0.0, 0.5}}};
  static constexpr ModelMeta meta{
      "fluctuation_exchange/gtsh_slip_production", "GTSH production of fluctuations by gas-particle slip",
      R"(\phi_{gs} = \tfrac32\rho_s\alpha_s\xi = \frac{81\,\alpha_s\mu_g^2|u_s-u_g|^2 S^*}{\rho_s d_p^3\sqrt{\pi\theta}},\;S^*=\frac{R_d^2}{g_0(1+3.5\sqrt{\alpha_s}+5.9\alpha_s)})",
      kinetic::gtsh::citation,
      validity,
      {},
      "Non-negative (a source). S* from Wylie, Koch & Ladd (2003) with GTSH's R_d (eq. 8.6); MFiX 2016 sets S* = 1 "
      "below alpha_s = 0.1. Diverges as theta^-1/2 at theta -> 0 with slip (non-finite at theta = 0)."};
  template <class T> T operator()(const Args<T>& s) const noexcept {
    if (!(s.alpha_s > 0.0)) return T(0);
    return T(1.5) * s.rho_s * s.alpha_s * kinetic::gtsh::xi(s);
  }
};

struct Gtsh {
  double eps_m = kinetic::gtsh::default_eps_m;
  static constexpr auto inputs = kinetic::gtsh::inputs;
  static constexpr InputValidity validity[] = {{"alpha_s", {0.0, 0.5}}};
  static constexpr ParamInfo params[] = {kinetic::gtsh::eps_m_param};
  static constexpr ModelMeta meta{
      "fluctuation_exchange/gtsh", "GTSH gas-particle exchange (slip production + drag dissipation)",
      R"(\phi_{gs} = \tfrac32\rho_s\alpha_s\xi - 3n\gamma\theta)",
      kinetic::gtsh::citation,
      validity,
      params,
      "Sum of fluctuation_exchange/gtsh_slip_production and gtsh_drag_dissipation; positive = source to the solids "
      "fluctuations. Either sign."};
  template <class T> T operator()(const Args<T>& s) const noexcept {
    return GtshSlipProduction{}(s) + GtshDragDissipation{eps_m}(s);
  }
};

}  // namespace ktgf::fluctuation_exchange
