#pragma once
#include "ktgf/radial_distribution/radial_distribution.hpp"

namespace ktgf::radial_distribution {

// Lun et al. (1984) / Sinclair & Jackson (1989) / Ding & Gidaspow (1990) form:
//   g0 = [1 - (alpha_s/alpha_max)^(1/3)]^-1,
// g0 -> 1 as alpha_s -> 0, simple-pole divergence at alpha_s = alpha_max. OpenFOAM's SinclairJackson
// and MFiX's legacy G_0 write the same law. (Its dilute slope is infinite: g0 ~ 1 + (a/a_max)^(1/3);
// a dual number at alpha_s = 0 carries g0' = +inf, so collisional terms form alpha_s g0 by alpha_g0.)
struct Lun {
  static constexpr ModelMeta meta{
      "radial_distribution/lun", "Lun / Sinclair-Jackson",
      R"(g_0 = \left[1 - \left(\frac{\alpha_s}{\alpha_{max}}\right)^{1/3}\right]^{-1})",
      {"C. K. K. Lun, S. B. Savage, D. J. Jeffrey, N. Chepurniy", 1984,
       "Kinetic theories for granular flow: inelastic particles in Couette flow and slightly inelastic "
       "particles in a general flowfield",
       "J. Fluid Mech. 140, 223-256", "10.1017/S0022112084000586"},
      {}, {},
      "Also called Sinclair-Jackson (AIChE J. 35, 1473, 1989) or Ding-Gidaspow (AIChE J. 36, 523, 1990). "
      "Requires alpha_s < alpha_max (registry constraint)."};
  template <class T> T operator()(const Args<T>& a) const noexcept {
    return T(1) / (T(1) - cbrt(a.alpha_s / a.alpha_max));
  }
  /// Analytic d g0 / d alpha_s = g0^2 (alpha_s/alpha_max)^(1/3) / (3 alpha_s); infinite at alpha_s = 0.
  template <class T> T prime(const Args<T>& a) const noexcept {
    const T c = cbrt(a.alpha_s / a.alpha_max);
    const T g = T(1) / (T(1) - c);
    return g * g * c / (T(3) * a.alpha_s);
  }
};

// Gidaspow (1994) variant: g0 = (3/5) [1 - (alpha_s/alpha_max)^(1/3)]^-1 (holds the Lun law).
// Its dilute limit is 3/5, not 1 (documented and tested); Fluent's and OpenFOAM's "Gidaspow"
// radial distribution use the same 3/5 factor.
struct Gidaspow {
  static constexpr ModelMeta meta{
      "radial_distribution/gidaspow", "Gidaspow (3/5 Lun)",
      R"(g_0 = \frac{3}{5}\left[1 - \left(\frac{\alpha_s}{\alpha_{max}}\right)^{1/3}\right]^{-1})",
      {"D. Gidaspow", 1994, "Multiphase Flow and Fluidization: Continuum and Kinetic Theory Descriptions",
       "Academic Press, Boston, ch. 9", ""},
      {}, {},
      "Non-unit dilute limit g0(0) = 3/5 by construction (not a hard-sphere contact value at low alpha_s). "
      "Requires alpha_s < alpha_max."};
  Lun lun{};
  template <class T> T operator()(const Args<T>& a) const noexcept { return T(0.6) * lun(a); }
  template <class T> T prime(const Args<T>& a) const noexcept { return T(0.6) * lun.prime(a); }
};

}  // namespace ktgf::radial_distribution
