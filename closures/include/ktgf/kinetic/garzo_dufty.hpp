// Reduced (dimensionless) transport coefficients of the Enskog kinetic theory of Garzo & Dufty
// (1999) for a monodisperse granular gas of smooth inelastic hard spheres (d = 3), in the standard
// first Sonine approximation around the homogeneous cooling state. Every family model
// (solids_pressure, shear_viscosity, bulk_viscosity, conductivity, dissipation) of
// `garzo_dufty` builds on these; a formula exists once, here.
//
//   V. Garzo, J. W. Dufty, "Dense fluid transport for inelastic hard spheres",
//   Phys. Rev. E 59 (1999) 5895-5911, doi:10.1103/PhysRevE.59.5895.
//
// Notation (paper -> here): phi = alpha_s, chi = g0, alpha = e, T = m theta (m = rho_s pi d^3/6),
// n m = rho_s alpha_s. Scales: eta0 = (5/(16 d^2)) sqrt(m T / pi) = (5/96) rho_s d sqrt(pi theta)
// (the dilute elastic Chapman-Enskog viscosity), nu0 = p / eta0 = (96/5)(alpha_s/d) sqrt(theta/pi),
// kappa0 = (15/4) eta0 / m (per unit grad T), i.e. (15/4) eta0 per unit grad theta.
//
// The coefficients as written below were checked against MFiX's KT_TYPE = 'GD_99' code
// (calc_mu_s.f gt_pde_gd_99, kintheory_mod.f calc_gd_99_energy_dissipation_ss; MFiX 2016-21) and
// against the GTSH (2012) expressions, which reduce to them without gas: GTSH's a2 (its eq. 6.25
// at zero gas) equals c*/2 identically, and its zeta0, bulk viscosity, kappa_k numerator and
// collisional conductivity coincide term by term with c* = 2 a2 (see tests/closures/*/test_gtsh*).
#pragma once
#include "ktgf/core/math.hpp"
#include "ktgf/kinetic/state.hpp"
#include "ktgf/radial_distribution/radial_distribution.hpp"

namespace ktgf::kinetic::garzo_dufty {

inline constexpr Citation citation{"V. Garzo, J. W. Dufty", 1999, "Dense fluid transport for inelastic hard spheres",
                                   "Phys. Rev. E 59(5), 5895-5911", "10.1103/PhysRevE.59.5895"};

/// c*(e): fourth cumulant (Sonine coefficient) of the homogeneous cooling state, c* = 2 a2
/// (van Noije & Ernst 1998). 32 (1-e)(1-2e^2) / (81 - 17e + 30 e^2 (1-e)).
template <class T> T c_star(const T& e) noexcept {
  return T(32) * (T(1) - e) * (T(1) - T(2) * e * e) / (T(81) - T(17) * e + T(30) * e * e * (T(1) - e));
}

/// p* = p / (n T) = 1 + 2 (1+e) phi chi.
template <class T> T p_star(const T& phi, const T& chi, const T& e) noexcept {
  return T(1) + T(2) * (T(1) + e) * radial_distribution::alpha_g0(phi, chi);  // finite dual slope at phi = 0
}

/// zeta0* = zeta0 / nu0 = (5/12) chi (1 - e^2)(1 + 3 c*/32): cooling rate of the HCS.
template <class T> T zeta0_star(const T& chi, const T& e, const T& c) noexcept {
  return T(5.0 / 12.0) * chi * (T(1) - e * e) * (T(1) + T(3.0 / 32.0) * c);
}

/// nu_eta* = chi (1 - (1-e)^2/4)(1 - c*/64): collision frequency of the shear viscosity.
template <class T> T nu_eta_star(const T& chi, const T& e, const T& c) noexcept {
  return chi * (T(1) - T(0.25) * sq(T(1) - e)) * (T(1) - c / T(64));
}

/// gamma* = kappa_bulk / eta0 = (128/(5 pi)) phi^2 chi (1+e)(1 - c*/32): reduced bulk viscosity.
template <class T> T bulk_star(const T& phi, const T& chi, const T& e, const T& c) noexcept {
  return T(128.0 / (5.0 * pi)) * phi * phi * chi * (T(1) + e) * (T(1) - c / T(32));
}

/// eta_k* = [1 - (2/5)(1+e)(1-3e) phi chi] / (nu_eta* - zeta0*/2): kinetic shear viscosity.
template <class T> T eta_k_star(const T& phi, const T& chi, const T& e, const T& c) noexcept {
  return (T(1) - T(0.4) * (T(1) + e) * (T(1) - T(3) * e) * phi * chi) /
         (nu_eta_star(chi, e, c) - T(0.5) * zeta0_star(chi, e, c));
}

/// eta* = eta_k* [1 + (4/5) phi chi (1+e)] + (3/5) gamma*: total reduced shear viscosity.
template <class T> T eta_star(const T& phi, const T& chi, const T& e) noexcept {
  const T c = c_star(e);
  return eta_k_star(phi, chi, e, c) * (T(1) + T(0.8) * phi * chi * (T(1) + e)) + T(0.6) * bulk_star(phi, chi, e, c);
}

/// nu_kappa* = (chi/3)(1+e)[1 + (33/16)(1-e) + (19 - 3e) c*/1024]: collision frequency of the heat flux.
template <class T> T nu_kappa_star(const T& chi, const T& e, const T& c) noexcept {
  return chi / T(3) * (T(1) + e) * (T(1) + T(33.0 / 16.0) * (T(1) - e) + (T(19) - T(3) * e) * c / T(1024));
}

/// kappa_k* = (2/3)[1 + (1+p*) c*/2 + (3/5) phi chi (1+e)^2 (2e - 1 + ((1+e)/2 - 5/(3(1+e))) c*)]
///            / (nu_kappa* - 2 zeta0*): kinetic conductivity.
template <class T> T kappa_k_star(const T& phi, const T& chi, const T& e, const T& c) noexcept {
  const T ps = p_star(phi, chi, e);
  const T num = T(1) + T(0.5) * (T(1) + ps) * c +
                T(0.6) * phi * chi * sq(T(1) + e) *
                    (T(2) * e - T(1) + (T(0.5) * (T(1) + e) - T(5) / (T(3) * (T(1) + e))) * c);
  return T(2.0 / 3.0) * num / (nu_kappa_star(chi, e, c) - T(2) * zeta0_star(chi, e, c));
}

/// kappa* = kappa_k* [1 + (6/5) phi chi (1+e)] + (256/(25 pi)) phi^2 chi (1+e)(1 + 7 c*/32).
template <class T> T kappa_star(const T& phi, const T& chi, const T& e) noexcept {
  const T c = c_star(e);
  return kappa_k_star(phi, chi, e, c) * (T(1) + T(1.2) * phi * chi * (T(1) + e)) +
         T(256.0 / (25.0 * pi)) * phi * phi * chi * (T(1) + e) * (T(1) + T(7.0 / 32.0) * c);
}

/// mu* (Dufour-type coefficient of the heat flux, q = -kappa grad T - mu grad n, mu = (T kappa0/n) mu*):
///   mu_k* = 2 [ zeta0* kappa_k* (1 + phi dln chi/dphi) + (p*/3)(1 + phi dln p*/dphi) c*
///              - (4/5) phi chi (1 + (phi/2) dln chi/dphi)(1+e)(e(1-e) + (4/3 + e(1-e)) c*/4) ]
///          / (2 nu_kappa* - 3 zeta0*),      mu* = mu_k* [1 + (6/5) phi chi (1+e)].
/// `dchi` = d chi / d phi. (p*/3)(1 + phi dln p*/dphi) = p*/3 + (2/3)(1+e) phi (chi + phi dchi).
template <class T> T mu_star(const T& phi, const T& chi, const T& dchi, const T& e) noexcept {
  const T c = c_star(e);
  const T z = zeta0_star(chi, e, c);
  const T dlnchi = phi * dchi / chi;  // phi d ln chi / d phi
  const T num = z * kappa_k_star(phi, chi, e, c) * (T(1) + dlnchi) +
                (p_star(phi, chi, e) / T(3) + T(2.0 / 3.0) * (T(1) + e) * phi * (chi + phi * dchi)) * c -
                T(0.8) * phi * chi * (T(1) + T(0.5) * dlnchi) * (T(1) + e) *
                    (e * (T(1) - e) + T(0.25) * (T(4.0 / 3.0) + e * (T(1) - e)) * c);
  const T mu_k = T(2) * num / (T(2) * nu_kappa_star(chi, e, c) - T(3) * z);
  return mu_k * (T(1) + T(1.2) * phi * chi * (T(1) + e));
}

/// First-order cooling-rate coefficient zeta1 (zeta = zeta0 + zeta_U div u, zeta_U = zeta1, dimensionless
/// per unit div u): zeta1 = -(1-e)(p*-1) + (5/32)(1-e^2)(1 + 3c*/64) chi c_D*, with
///   c_D* = [(4/15) lambda* phi chi + (p*-1)(2/3 - e) c*] / [zeta0*/2 + nu_gamma* + (5c*/64)(1 + 3c*/64) chi (1-e^2)],
///   nu_gamma* = ((1+e)/48) chi [128 - 96e + 15e^2 - 15e^3 + (c*/64)(15e^3 - 15e^2 + 498e - 434)],
///   lambda*   = (3/8)[(1-e)(5e^2 + 4e - 1) + (c*/12)(159e + 3e^2 - 19e - 15e^3)](1+e)   (as MFiX writes it).
template <class T> T zeta1(const T& phi, const T& chi, const T& e) noexcept {
  const T c = c_star(e);
  const T ps1 = p_star(phi, chi, e) - T(1);
  const T nu_gamma = (T(1) + e) / T(48) * chi *
                     (T(128) - T(96) * e + T(15) * e * e - T(15) * cube(e) +
                      c / T(64) * (T(15) * cube(e) - T(15) * e * e + T(498) * e - T(434)));
  const T lambda = T(3.0 / 8.0) *
                   ((T(1) - e) * (T(5) * e * e + T(4) * e - T(1)) +
                    c / T(12) * (T(159) * e + T(3) * e * e - T(19) * e - T(15) * cube(e))) *
                   (T(1) + e);
  const T cd = (T(4.0 / 15.0) * lambda * phi * chi + ps1 * (T(2.0 / 3.0) - e) * c) /
               (T(0.5) * zeta0_star(chi, e, c) + nu_gamma +
                T(5.0 / 64.0) * c * (T(1) + T(3.0 / 64.0) * c) * chi * (T(1) - e * e));
  return -(T(1) - e) * ps1 + T(5.0 / 32.0) * (T(1) - e * e) * (T(1) + T(3.0 / 64.0) * c) * chi * cd;
}

/// eta0 = (5/96) rho_s d_p sqrt(pi theta) [Pa s] (dilute elastic viscosity, the scale of eta*).
template <class T> T eta0(const State<T>& s) noexcept { return dilute_viscosity(s); }

/// nu0 = p_kinetic / eta0 = (96/5)(alpha_s/d_p) sqrt(theta/pi) [s^-1].
template <class T> T nu0(const State<T>& s) noexcept {
  return T(96.0 / 5.0) * s.alpha_s / s.d_p * sqrt(s.theta / T(pi));
}

/// Collisional dissipation rate (zeroth order) (3/2) n T zeta0 = (3/2) rho_s alpha_s theta nu0 zeta0*(chi, e, c)
/// [W m^-3]; `c` is the Sonine coefficient (c* of the HCS for GD99, 2 a2 for GTSH).
template <class T> T collisional_dissipation(const State<T>& s, const T& c) noexcept {
  return T(1.5) * s.rho_s * s.alpha_s * s.theta * nu0(s) * zeta0_star(s.g0, s.e, c);
}

/// MFiX's optional gas modification of a dilute transport coefficient x0 (KT_TYPE GD_99 with
/// SWITCH = 1, after Gidaspow's treatment of the dilute viscosity): x0 n m chi theta /
/// (n m chi theta + k beta x0 / (rho_s alpha_s)), k = 2 for eta0, k = 1.2 for kappa0. Not in the paper.
/// Written multiplied through by rho_s alpha_s so that it stays finite as alpha_s -> 0; x0 when beta = 0.
template <class T> T mfix_gas_scaled(const State<T>& s, const T& x0, double k) noexcept {
  if (!(s.beta > 0.0) || !(x0 > 0.0)) return x0;
  const T w = sq(s.rho_s * s.alpha_s) * s.g0 * s.theta;
  return x0 * w / (w + T(k) * s.beta * x0);
}

/// d g0/d alpha_s of Carnahan-Starling, g0 = (1 - a/2)/(1 - a)^3: (5/2 - a)/(1 - a)^4.
template <class T> T carnahan_starling_dg0(const T& a) noexcept {
  return (T(2.5) - a) / sq(sq(T(1) - a));
}

}  // namespace ktgf::kinetic::garzo_dufty
