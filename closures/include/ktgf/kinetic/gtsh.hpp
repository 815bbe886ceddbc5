// Gas-phase ingredients and reduced coefficients of the Enskog kinetic theory for monodisperse
// gas-solid flows of Garzo, Tenneti, Subramaniam & Hrenya (GTSH):
//
//   V. Garzo, S. Tenneti, S. Subramaniam, C. M. Hrenya, "Enskog kinetic theory for monodisperse
//   gas-solid flows", J. Fluid Mech. 712 (2012) 129-168, doi:10.1017/jfm.2012.404.
//
// The gas acts on the particles through (i) a viscous drag on the fluctuations, gamma = 3 pi mu_g d R_diss
// (eq. 8.1), with the dissipation factor R_diss of Sangani et al. (1996) (Stokes flow, lubrication
// cut-off eps_m = 0.01); (ii) a Langevin source from the slip-driven gas fluctuations,
// xi = d |U|^2 S*(phi) / (6 tau_st^2 sqrt(pi theta)) (eq. 8.2), tau_st = m/(3 pi mu_g d), with
// S* = R_d^2 / (chi (1 + 3.5 sqrt(phi) + 5.9 phi)) (eqs. 8.3, 8.5, Wylie, Koch & Ladd 2003) and the
// Stokes-flow mean drag R_d (eq. 8.6, Koch & Hill 2001 form); (iii) the resulting shift of the
// fourth cumulant a2 (eqs. 6.22-6.25 with zeta* of eq. 8.10).
//
// Transcribed from the paper as quoted in MFiX's KT_TYPE = 'GTSH' code (calc_mu_s.f gt_pde_gtsh,
// kintheory_mod.f calc_gtsh_energy_dissipation_ss / G_gtsh / R_d / S_star / K_phi, by S. Benyahia,
// MFiX 2016 and 21.3), whose comments give the paper's equation numbers. Where the MFiX releases
// differ we follow the 2012 paper (see notes of each family model):
//   - K(phi) Re_T inertial correction of R_diss: absent in the paper; MFiX 2016 sets it to 0
//     "for compatibility with GTSH JFM (2012)", MFiX 21.3 adds Yi et al. (2013)'s K(phi). Not used here.
//   - R_diss and S* for phi < 0.1: MFiX 2016 switches to 1 + 3 sqrt(phi/2) and S* = 1 there (jumps
//     of +50 % and +140 % at phi = 0.1); we use the full expressions everywhere (as MFiX 21.3 does).
//   - nu_eta: one MFiX revision wrote (1 + 0.7375 a2), later ones (1 + 0.4375 a2) = (1 + 7 a2/16),
//     the standard first-Sonine value; we use 7/16.
//   - A2: MFiX 21.3 sets a2 = 0 for Re_T < 2e-4 "to avoid singularities"; the expression below is
//     rearranged so that it is finite everywhere and tends to its true limit (0) instead.
#pragma once
#include <array>
#include <cmath>

#include "ktgf/core/math.hpp"
#include "ktgf/kinetic/garzo_dufty.hpp"
#include "ktgf/kinetic/state.hpp"

namespace ktgf::kinetic::gtsh {

inline constexpr Citation citation{"V. Garzo, S. Tenneti, S. Subramaniam, C. M. Hrenya", 2012,
                                   "Enskog kinetic theory for monodisperse gas-solid flows",
                                   "J. Fluid Mech. 712, 129-168", "10.1017/jfm.2012.404"};

/// The state inputs every GTSH model reads (mu_g: the gas acts through it; slip optional, 0 = no slip).
inline constexpr std::array<StateInput, 8> inputs{
    {{"alpha_s"}, {"rho_s"}, {"d_p"}, {"theta"}, {"e"}, {"g0"}, {"mu_g"}, {"slip", true, 0.0}}};

/// Lubrication cut-off eps_m of R_diss (GTSH section 8; MFiX kintheory EpM = 0.01).
inline constexpr double default_eps_m = 0.01;

/// The eps_m parameter as every GTSH model that uses R_diss lists it in its metadata.
inline constexpr ParamInfo eps_m_param{"eps_m", "1", default_eps_m, {1e-6, 0.5},
                                       "lubrication cut-off (gap / radius) in R_diss (Sangani et al. 1996; GTSH section 8)"};

/// R_diss(phi, chi) = 1 + 3 sqrt(phi/2) + (135/64) phi ln phi + 11.26 phi (1 - 5.1 phi + 16.57 phi^2
/// - 21.77 phi^3) - phi chi ln eps_m (Sangani, Mo, Tsao & Koch 1996; GTSH eq. 8.1 ff.).
template <class T> T r_diss(const T& phi, const T& chi, double eps_m = default_eps_m) noexcept {
  if (!(phi > 0.0)) return T(1);
  return T(1) + T(3) * sqrt(phi / T(2)) + T(135.0 / 64.0) * phi * log(phi) +
         T(11.26) * phi * (T(1) - T(5.1) * phi + T(16.57) * phi * phi - T(21.77) * cube(phi)) -
         phi * chi * T(std::log(eps_m));
}

/// R_d(phi): mean Stokes drag over the Stokes drag of one sphere (GTSH eq. 8.6):
/// (1 + 3 sqrt(phi/2) + (135/64) phi ln phi + 17.14 phi)/(1 + 0.681 phi - 8.48 phi^2 + 8.16 phi^3), phi <= 0.4;
/// 10 phi/(1 - phi)^3 + 0.7, phi > 0.4 (continuous to 0.1 % at 0.4).
template <class T> T r_d(const T& phi) noexcept {
  if (!(phi > 0.0)) return T(1);
  if (phi <= 0.4)
    return (T(1) + T(3) * sqrt(phi / T(2)) + T(135.0 / 64.0) * phi * log(phi) + T(17.14) * phi) /
           (T(1) + T(0.681) * phi - T(8.48) * phi * phi + T(8.16) * cube(phi));
  return T(10) * phi / cube(T(1) - phi) + T(0.7);
}

/// S*(phi) = R_d^2 / (chi (1 + 3.5 sqrt(phi) + 5.9 phi)) (GTSH eqs. 8.3, 8.5).
template <class T> T s_star(const T& phi, const T& chi) noexcept {
  const T root = (phi > 0.0) ? sqrt(phi) : T(0);
  return sq(r_d(phi)) / (chi * (T(1) + T(3.5) * root + T(5.9) * phi));
}

/// 1/tau_st = 3 pi mu_g d / m = 18 mu_g / (rho_s d^2) [s^-1] (Stokes relaxation rate).
template <class T> T inv_tau_st(const State<T>& s) noexcept { return T(18) * s.mu_g / (s.rho_s * s.d_p * s.d_p); }

/// gamma/m = 3 pi mu_g d R_diss / m = R_diss / tau_st [s^-1] (GTSH eq. 8.1 over the particle mass).
template <class T> T gamma_over_m(const State<T>& s, double eps_m = default_eps_m) noexcept {
  return inv_tau_st(s) * r_diss(s.alpha_s, s.g0, eps_m);
}

/// xi = d |U|^2 S* / (6 tau_st^2 sqrt(pi theta)) [m^2 s^-3] (GTSH eq. 8.2): the slip-driven Langevin source
/// (per unit mass and per 3/2); exactly 0 without slip or gas, +inf at theta = 0 with slip.
template <class T> T xi(const State<T>& s) noexcept {
  if (!(s.slip > 0.0) || !(s.mu_g > 0.0)) return T(0);
  return s.d_p * sq(s.slip) * sq(inv_tau_st(s)) * s_star(s.alpha_s, s.g0) / (T(6) * sqrt(T(pi) * s.theta));
}

/// xi / theta [s^-1]; 0 without slip or gas.
template <class T> T xi_over_theta(const State<T>& s) noexcept {
  if (!(s.slip > 0.0) || !(s.mu_g > 0.0)) return T(0);
  return xi(s) / s.theta;
}

/// a2: fourth cumulant of the steady homogeneous state with gas (GTSH eqs. 6.22-6.25 with 8.10):
///   a2 = (5 mu20 - mu40) / (mu41 - 5 (19/16 mu20 - 3/2 zeta*)),
///   mu20 = sqrt(2 pi) chi (1-e^2), mu40 = (9/2 + e^2) mu20,
///   mu41 = (207/32 + 15/16 e^2) mu20 + 2 sqrt(2 pi) chi (1+e)   [MFiX's /0-free form of eq. 6.24],
///   zeta* = (9/2) sqrt(2 pi) (rho_g/rho_s)^2 Re_m^2 S* / (phi (1-phi)^2 Re_T^4)
///         = (9/2) sqrt(2 pi) mu_g^2 |U|^2 S* / (rho_s^2 phi d^2 theta^2)   (rho_g and (1-phi) cancel).
/// Without gas or slip it equals the van Noije-Ernst value c*/2 of garzo_dufty::c_star (tested).
template <class T> T a2(const State<T>& s) noexcept {
  const T& e = s.e;
  const T num = (T(0.5) - e * e) * (T(1) - e * e);                                      // (5 mu20 - mu40)/(sqrt(2pi) chi)
  const T den0 = (T(17.0 / 32.0) + T(15.0 / 16.0) * e * e) * (T(1) - e * e) + T(2) * (T(1) + e);  // (mu41 - 95/16 mu20)/(...)
  const T z = sq(s.mu_g * s.slip / (s.rho_s * s.d_p)) * s_star(s.alpha_s, s.g0);        // zeta* phi theta^2 / (9/2 sqrt(2 pi))
  if (!(z > 0.0)) return num / den0;
  // a2 = num / (den0 + (15/2) zeta*/(sqrt(2 pi) chi)), multiplied through by chi phi theta^2
  const T w = s.g0 * s.alpha_s * s.theta * s.theta;
  return num * w / (den0 * w + T(7.5 * 4.5) * z);
}

/// nu_eta / nu0 = (chi/4)(3 - e)(1 + e)(1 + 7 a2/16) (GTSH eq. 7.8).
template <class T> T nu_eta_star(const T& chi, const T& e, const T& a) noexcept {
  return T(0.25) * chi * (T(3) - e) * (T(1) + e) * (T(1) + T(7.0 / 16.0) * a);
}

/// nu_kappa / nu0 = (chi/3)(1 + e)[1 + (33/16)(1 - e) + (947 - 579 e) a2 / 256] (GTSH eq. 7.16).
template <class T> T nu_kappa_star(const T& chi, const T& e, const T& a) noexcept {
  return chi / T(3) * (T(1) + e) * (T(1) + T(33.0 / 16.0) * (T(1) - e) + (T(947) - T(579) * e) * a / T(256));
}

/// Gas rate in the kinetic-viscosity denominator, g = xi/(2 theta) + gamma/m [s^-1]
/// (GTSH eq. 7.7: nu_eta - (zeta0 - xi/theta - 2 gamma/m)/2 = nu_eta - zeta0/2 + g).
template <class T> T viscous_gas_rate(const State<T>& s, double eps_m = default_eps_m) noexcept {
  return T(0.5) * xi_over_theta(s) + gamma_over_m(s, eps_m);
}

/// Kinetic shear viscosity eta_k [Pa s] (GTSH eq. 7.7):
///   eta_k = n T [1 - (2/5)(1+e)(1-3e) phi chi] / (nu_eta - zeta0/2 + xi/(2 theta) + gamma/m).
template <class T> T eta_k(const State<T>& s, const T& a, double eps_m = default_eps_m) noexcept {
  const T x = T(1) - T(0.4) * (T(1) + s.e) * (T(1) - T(3) * s.e) * s.alpha_s * s.g0;
  const T reduced = nu_eta_star(s.g0, s.e, a) - T(0.5) * garzo_dufty::zeta0_star(s.g0, s.e, T(2) * a);
  const T g = viscous_gas_rate(s, eps_m);
  const T eta0 = garzo_dufty::eta0(s);
  if (!(g > 0.0)) return eta0 * x / reduced;  // gas-free: n T / nu0 = eta0
  const T nu0 = garzo_dufty::nu0(s);
  return eta0 * x * nu0 / (nu0 * reduced + g);
}

/// kappa_k / kappa0 (GTSH eq. 7.14, theta units): (2/3)[1 + 2 a2 + (3/5) phi chi (1+e)^2 (2e - 1 + a2 (1+e))]
/// / (nu_kappa/nu0 - 2 zeta0/nu0); the gas enters through a2 only (the R_diss theta-derivative is zero for Stokes
/// R_diss, and xi's and d zeta/dT's terms cancel: MFiX gt_pde_gtsh).
template <class T> T kappa_k_star(const T& phi, const T& chi, const T& e, const T& a) noexcept {
  const T num = T(1) + T(2) * a + T(0.6) * phi * chi * sq(T(1) + e) * (T(2) * e - T(1) + a * (T(1) + e));
  return T(2.0 / 3.0) * num / (nu_kappa_star(chi, e, a) - T(2) * garzo_dufty::zeta0_star(chi, e, T(2) * a));
}

// ---- density derivatives of the gas ingredients (for the Dufour-type coefficient) --------------------
// Written as phi d/dphi (finite as phi -> 0); `dchi` = d chi/d phi, so chi's density dependence is included.

/// phi dR_diss/dphi (total derivative, chi = chi(phi)); 0 at phi = 0.
template <class T> T phi_dr_diss_dphi(const T& phi, const T& chi, const T& dchi, double eps_m = default_eps_m) noexcept {
  if (!(phi > 0.0)) return T(0);
  return T(1.5) * sqrt(phi / T(2)) + T(135.0 / 64.0) * phi * (log(phi) + T(1)) +
         T(11.26) * phi * (T(1) - T(10.2) * phi + T(49.71) * phi * phi - T(87.08) * cube(phi)) -
         phi * (chi + phi * dchi) * T(std::log(eps_m));
}

/// phi dR_d/dphi of r_d(phi) (both branches; MFiX's phi > 0.4 branch omits the factor phi, see conductivity notes).
template <class T> T phi_dr_d_dphi(const T& phi) noexcept {
  if (!(phi > 0.0)) return T(0);
  if (phi <= 0.4) {
    const T n = T(1) + T(3) * sqrt(phi / T(2)) + T(135.0 / 64.0) * phi * log(phi) + T(17.14) * phi;
    const T pdn = T(1.5) * sqrt(phi / T(2)) + T(135.0 / 64.0) * phi * (log(phi) + T(1)) + T(17.14) * phi;
    const T d = T(1) + T(0.681) * phi - T(8.48) * phi * phi + T(8.16) * cube(phi);
    const T pdd = phi * (T(0.681) - T(16.96) * phi + T(24.48) * phi * phi);
    return (pdn * d - n * pdd) / sq(d);
  }
  return T(10) * phi * (T(1) + T(2) * phi) / sq(sq(T(1) - phi));
}

/// phi dS*/dphi of s_star(phi, chi(phi)): 2 R_d (phi R_d')/(chi D) - R_d^2 [phi chi'/(chi^2 D) + phi D'/(chi D^2)],
/// D = 1 + 3.5 sqrt(phi) + 5.9 phi.
template <class T> T phi_ds_star_dphi(const T& phi, const T& chi, const T& dchi) noexcept {
  if (!(phi > 0.0)) return T(0);
  const T r = r_d(phi);
  const T d = T(1) + T(3.5) * sqrt(phi) + T(5.9) * phi;
  const T pdd = T(1.75) * sqrt(phi) + T(5.9) * phi;
  return T(2) * r * phi_dr_d_dphi(phi) / (chi * d) - r * r * (phi * dchi / (chi * chi * d) + pdd / (chi * d * d));
}

/// phi d xi/dphi at fixed theta, slip, mu_g, d_p [m^2 s^-3]; 0 without slip or gas.
template <class T> T phi_dxi_dphi(const State<T>& s, const T& dchi) noexcept {
  if (!(s.slip > 0.0) || !(s.mu_g > 0.0)) return T(0);
  return s.d_p * sq(s.slip) * sq(inv_tau_st(s)) * phi_ds_star_dphi(s.alpha_s, s.g0, dchi) /
         (T(6) * sqrt(T(pi) * s.theta));
}

/// Dufour-type coefficient mu* (GTSH eqs. 7.18-7.22 as MFiX gt_pde_gtsh codes them), mu = (T kappa0/n) mu*:
///   mu_k* nu0 = { kappa_k* [2 phi d(gamma/m)/dphi - (phi d xi/dphi)/theta + zeta0 (1 + phi dln chi/dphi)]
///                 + nu0 [(2/3) a2 + (4/5) phi chi (1+e)(1 + (phi/2) dln chi/dphi)(e(e-1) + (a2/6)(16 - 3e + 3e^2))] }
///               / (nu_kappa/nu0 - (3/2)(zeta0 - xi/theta)/nu0),     mu* = mu_k* [1 + (6/5) phi chi (1+e)].
/// Needs phi > 0 and theta > 0 (nu0 > 0). `dchi` = d chi/d phi.
template <class T> T mu_star(const State<T>& s, const T& dchi, double eps_m = default_eps_m) noexcept {
  const T a = a2(s);
  const T& phi = s.alpha_s;
  const T& chi = s.g0;
  const T& e = s.e;
  const T nu0 = garzo_dufty::nu0(s);
  const T z0 = garzo_dufty::zeta0_star(chi, e, T(2) * a);  // zeta0/nu0
  const T kk = kappa_k_star(phi, chi, e, a);
  const T dlnchi = phi * dchi / chi;
  const T xt = xi_over_theta(s);
  const T gas = T(2) * inv_tau_st(s) * phi_dr_diss_dphi(phi, chi, dchi, eps_m) -
                ((s.slip > 0.0 && s.mu_g > 0.0) ? phi_dxi_dphi(s, dchi) / s.theta : T(0));
  const T brace = kk * (gas + nu0 * z0 * (T(1) + dlnchi)) +
                  nu0 * (T(2.0 / 3.0) * a + T(0.8) * phi * chi * (T(1) + e) * (T(1) + T(0.5) * dlnchi) *
                                                (e * (e - T(1)) + a / T(6) * (T(16) - T(3) * e + T(3) * e * e)));
  const T den = nu0 * (nu_kappa_star(chi, e, a) - T(1.5) * z0) + T(1.5) * xt;
  return brace / den * (T(1) + T(1.2) * phi * chi * (T(1) + e));
}

/// First-order cooling-rate coefficient zeta_U (GTSH eqs. 7.25-7.29 as MFiX calc_gtsh_energy_dissipation_ss codes
/// them, with W. Fullmer's correction), dimensionless, zeta = zeta0 + zeta_U div u:
///   zeta_U = rho10 + rho11,  rho10 = -2 (1 - e^2) phi chi,
///   rho11 = (25/1024) phi chi^2 (1-e^2)(1 + 3 a2/128) [omega/10 - (1+e) nu0 (1/3 - e) a2/2]
///           / (nu_j + gamma/m + (3/2) xi/theta - (3/2) zeta0),
///   omega = (1+e) nu0 [(1-e^2)(5e-1) - (a2/6)(15e^3 - 3e^2 + 81e - 61)],
///   nu_j = ((1+e)/192) chi nu0 (241 - 177e + 30e^2 - 30e^3).
template <class T> T zeta_u(const State<T>& s, double eps_m = default_eps_m) noexcept {
  const T a = a2(s);
  const T& phi = s.alpha_s;
  const T& chi = s.g0;
  const T& e = s.e;
  const T rho10 = -T(2) * (T(1) - e * e) * phi * chi;
  const T omega = (T(1) + e) * ((T(1) - e * e) * (T(5) * e - T(1)) -
                                a / T(6) * (T(15) * cube(e) - T(3) * e * e + T(81) * e - T(61)));  // omega/nu0
  const T nuj = (T(1) + e) / T(192) * chi * (T(241) - T(177) * e + T(30) * e * e - T(30) * cube(e));  // nu_j/nu0
  const T z0 = garzo_dufty::zeta0_star(chi, e, T(2) * a);
  const T pre = T(25.0 / 1024.0) * phi * chi * chi * (T(1) - e * e) * (T(1) + T(3.0 / 128.0) * a);
  const T bracket = omega / T(10) - (T(1) + e) * (T(1.0 / 3.0) - e) * a / T(2);
  const T g = gamma_over_m(s, eps_m) + T(1.5) * xi_over_theta(s);
  if (!(g > 0.0)) return rho10 + pre * bracket / (nuj - T(1.5) * z0);  // gas-free: nu0 cancels
  const T nu0 = garzo_dufty::nu0(s);
  return rho10 + pre * nu0 * bracket / (nu0 * (nuj - T(1.5) * z0) + g);
}

}  // namespace ktgf::kinetic::gtsh
