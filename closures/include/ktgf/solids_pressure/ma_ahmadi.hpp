#pragma once
#include "ktgf/solids_pressure/solids_pressure.hpp"

namespace ktgf::solids_pressure {

// Ma & Ahmadi (1988), nearly elastic (and frictional) particles, as written in the Fluent Theory Guide
// (eq. 16.5-65, ref. [213]):  p_s = alpha_s rho_s theta [(1 + 4 alpha_s g0) + 1/2 (1+e)(1 - e + 2 mu_fric)].
// The inelastic/friction term is not multiplied by alpha_s g0, so p_s / (alpha_s rho_s theta) -> 1 +
// (1+e)(1-e+2 mu_fric)/2 as alpha_s -> 0 (= 1 only for e = 1, mu_fric = 0; documented in the tests).
// The paper itself could not be consulted here; transcription from the Fluent guide (MFiX's
// gt_pde_ahmadi writes the mu_fric = 0 form, see CaoAhmadi).
struct MaAhmadi {
  static constexpr std::array<kinetic::StateInput, 5> inputs{
      {{"alpha_s"}, {"rho_s"}, {"theta"}, {"e"}, {"g0"}}};
  static constexpr ParamInfo params[] = {
      {"mu_fric", "1", 0.0, {0.0, 1.0}, "particle surface friction coefficient (0 = smooth spheres)"}};
  static constexpr ModelMeta meta{
      "solids_pressure/ma_ahmadi", "Ma-Ahmadi",
      R"(p_s = \alpha_s\rho_s\Theta\left[(1 + 4\alpha_s g_0) + \tfrac{1}{2}(1+e)(1 - e + 2\mu_{fric})\right])",
      {"D. Ma, G. Ahmadi", 1988,
       "A kinetic model for rapid granular flows of nearly elastic particles including interstitial fluid effects",
       "Powder Technol. 56(3), 191-207", "10.1016/0032-5910(88)80032-2"},
      {}, params,
      "Transcribed from the Fluent Theory Guide eq. 16.5-65 (paper not consulted). Dilute ratio "
      "p_s/(alpha_s rho_s theta) -> 1 + (1+e)(1-e+2 mu_fric)/2. Collisional term uses 4 alpha_s g0 "
      "(elastic-limit coefficient, independent of e)."};
  double mu_fric = 0.0;
  template <class T> T operator()(const Args<T>& s) const noexcept {
    const T corr = T(0.5) * (T(1) + s.e) * (T(1) - s.e + T(2 * mu_fric));
    return s.alpha_s * s.rho_s * s.theta * (T(1) + T(4) * radial_distribution::alpha_g0(s.alpha_s, s.g0) + corr);
  }
};

// Cao & Ahmadi (1995): the smooth-sphere (mu_fric = 0) Ma-Ahmadi pressure,
//   p_s = rho_s alpha_s theta [(1 + 4 alpha_s g0) + (1 - e^2)/2], as in MFiX gt_pde_ahmadi.
struct CaoAhmadi {
  static constexpr std::array<kinetic::StateInput, 5> inputs = MaAhmadi::inputs;
  static constexpr ModelMeta meta{
      "solids_pressure/cao_ahmadi", "Cao-Ahmadi",
      R"(p_s = \alpha_s\rho_s\Theta\left[(1 + 4\alpha_s g_0) + \tfrac{1}{2}(1-e^2)\right])",
      {"J. Cao, G. Ahmadi", 1995, "Gas-particle two-phase turbulent flow in a vertical duct",
       "Int. J. Multiphase Flow 21(6), 1203-1228", "10.1016/0301-9322(95)00023-V"},
      {}, {},
      "Ma-Ahmadi with mu_fric = 0 (MFiX gt_pde_ahmadi writes the same; paper not consulted). Dilute ratio "
      "p_s/(alpha_s rho_s theta) -> 1 + (1-e^2)/2."};
  MaAhmadi ma{};
  template <class T> T operator()(const Args<T>& s) const noexcept { return ma(s); }
};

}  // namespace ktgf::solids_pressure
