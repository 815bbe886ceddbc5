#pragma once
#include <array>

#include "ktgf/conductivity/conductivity.hpp"
#include "ktgf/kinetic/gtsh.hpp"

namespace ktgf::conductivity {

// Garzo, Tenneti, Subramaniam & Hrenya (2012), eqs. (7.12)-(7.17), theta units (grad theta):
//   kappa_s = (15/4) eta0 { kappa_k* [1 + (6/5) phi chi (1+e)] + (256/(25 pi)) phi^2 chi (1+e)(1 + 7 a2/16) },
//   kappa_k* = (2/3) [1 + 2 a2 + (3/5) phi chi (1+e)^2 (2e - 1 + a2 (1+e))] / (nu_kappa/nu0 - 2 zeta0/nu0),
//   nu_kappa/nu0 = (chi/3)(1+e)[1 + (33/16)(1-e) + (947 - 579e) a2/256],  zeta0/nu0 = (5/12) chi (1-e^2)(1 + 3a2/16).
// The gas enters through a2 only: the R_diss temperature derivative term vanishes because R_diss (Stokes)
// does not depend on theta, and the xi and d zeta/dT terms cancel (MFiX gt_pde_gtsh comments). The
// numerator equals Garzo-Dufty's with c* = 2 a2 (identity checked in the tests); nu_kappa's a2 term differs
// ((947 - 579e) a2/256 vs GD99/MFiX (19 - 3e) c*/1024), so without gas kappa_s is below Garzo-Dufty's by up to
// 61 % at e = 0, 15 % at e = 0.5, 3 % at e = 0.9 (tested); equal at e = 1.
// MFiX: same (Kth_s = M_pm (KthK (...) + ...)); its dGama_dT term is set to zero there too.
struct Gtsh {
  static constexpr auto inputs = kinetic::gtsh::inputs;
  static constexpr InputValidity validity[] = {{"alpha_s", {0.0, 0.5}}};
  static constexpr ModelMeta meta{
      "conductivity/gtsh", "Garzo-Tenneti-Subramaniam-Hrenya (gas-solid Enskog)",
      R"(\kappa_s = \tfrac{15}{4}\eta_0\left\{\kappa_k^*\left[1+\tfrac65\alpha_s g_0(1+e)\right]+\tfrac{256}{25\pi}\alpha_s^2 g_0(1+e)\left(1+\tfrac{7}{16}a_2\right)\right\})",
      kinetic::gtsh::citation,
      validity,
      {},
      "Conductivity for grad theta (the paper's kappa for grad T times m). Gas effects through a2 only. The GTSH "
      "Dufour-type coefficient (eqs. 7.18-7.22) is conductivity/gtsh_dufour."};
  template <class T> T operator()(const Args<T>& s) const noexcept {
    const T a = kinetic::gtsh::a2(s);
    const T& phi = s.alpha_s;
    const T& chi = s.g0;
    const T& e = s.e;
    return T(3.75) * kinetic::garzo_dufty::eta0(s) *
           (kinetic::gtsh::kappa_k_star(phi, chi, e, a) * (T(1) + T(1.2) * phi * chi * (T(1) + e)) +
            T(256.0 / (25.0 * pi)) * phi * phi * chi * (T(1) + e) * (T(1) + T(7.0 / 16.0) * a));
  }
};

// GTSH (2012) Dufour-type coefficient, eqs. (7.18)-(7.22): q = -kappa grad T - mu grad n, mu = (T kappa0/n) mu*,
// mu* = kinetic::gtsh::mu_star (formula there). Returned, like conductivity/garzo_dufty_dufour, per unit grad alpha_s:
//   mu_phi = mu n/alpha_s = theta (15/4) eta0 mu*/alpha_s  [W m^-1],  q = -kappa_s grad theta - mu_phi grad alpha_s.
// The gas enters through a2, the drag-rate density derivative 2 phi d(gamma/m)/dphi (R_diss(phi, chi(phi))), the
// Langevin-source density derivative phi d xi/dphi (S*(phi, chi(phi))) and xi/theta in the denominator.
// Without gas its dilute form is Garzo-Dufty's: mu_k* = [zeta0* kappa_k* + (2/3) a2]/(nu_kappa* - (3/2) zeta0*) with
// c* = 2 a2 (tested); at finite density the a2 terms of MFiX's transcription differ from GD99's ((2/3) a2 vs
// (p*/3)(1 + phi dln p*/dphi) c*; (a2/6)(16 - 3e + 3e^2) vs -(a2/6)(4 + 3e - 3e^2)) and so does nu_kappa (see Gtsh):
// the gas-free difference from garzo_dufty_dufour is documented in the tests. mu_phi = 0 at e = 1 without gas.
// Needs d g0/d alpha_s: the State's dg0 (input dg0_dalpha) when given (>= 0), else Carnahan-Starling's (5/2-a)/(1-a)^4.
// MFiX differences (we follow the formulas, not these): (i) its phi dR_d/dphi for phi > 0.4 is 10(1+2phi)/(1-phi)^4,
// the derivative without the factor phi; (ii) it sets phi dS*/dphi = 0 below phi = 0.1 (its S* = 1 there, MFiX
// 2016); (iii) K(phi) = 0 as here. mu_phi = 0 at theta = 0 (the limit: mu_phi ~ theta).
struct GtshDufour {
  double eps_m = kinetic::gtsh::default_eps_m;
  static constexpr std::array<kinetic::StateInput, 9> inputs{{{"alpha_s"},
                                                               {"rho_s"},
                                                               {"d_p"},
                                                               {"theta"},
                                                               {"e"},
                                                               {"g0"},
                                                               {"mu_g"},
                                                               {"slip", true, 0.0},
                                                               {"dg0_dalpha", true, -1.0}}};
  static constexpr InputValidity validity[] = {{"alpha_s", {1e-12, 0.5}}};
  static constexpr ParamInfo params[] = {kinetic::gtsh::eps_m_param};
  static constexpr ModelMeta meta{
      "conductivity/gtsh_dufour", "Garzo-Tenneti-Subramaniam-Hrenya Dufour-type coefficient mu (grad alpha_s form)",
      R"(q = -\kappa_s\nabla\theta - \mu_\phi\nabla\alpha_s,\;\mu_\phi = \frac{\theta\,\tfrac{15}{4}\eta_0\,\mu^*}{\alpha_s},\;\mu^*=\mu_k^*\left[1+\tfrac65\alpha_s g_0(1+e)\right])",
      kinetic::gtsh::citation,
      validity,
      params,
      "Output mu_phi [W m^-1] multiplies grad alpha_s (= mu n/alpha_s for the paper's mu grad n); eqs. 7.18-7.22 as "
      "MFiX gt_pde_gtsh transcribes them (paper not re-read). dg0_dalpha optional (absent: Carnahan-Starling "
      "derivative). MFiX: phi dR_d/dphi lacks the factor phi above alpha_s = 0.4 and phi dS*/dphi = 0 below 0.1; "
      "here the exact derivatives of R_d and S*."};

  template <class T> T with_dg0(const Args<T>& s, const T& dg0) const noexcept {
    if (!(s.theta > 0.0)) return T(0);
    return s.theta * T(3.75) * kinetic::garzo_dufty::eta0(s) * kinetic::gtsh::mu_star(s, dg0, eps_m) / s.alpha_s;
  }
  template <class T> T operator()(const Args<T>& s) const noexcept {
    return with_dg0(s, s.dg0 >= 0.0 ? s.dg0 : kinetic::garzo_dufty::carnahan_starling_dg0(s.alpha_s));
  }
};

}  // namespace ktgf::conductivity
