#pragma once
#include "ktgf/solids_pressure/solids_pressure.hpp"

namespace ktgf::solids_pressure {

// Lun et al. (1984): kinetic + collisional pressure p_s = rho_s alpha_s theta [1 + 4 eta alpha_s g0],
// eta = (1+e)/2, i.e. rho_s alpha_s theta [1 + 2(1+e) alpha_s g0]. MFiX (gt_pde_lun), Fluent
// (lun-et-al) and OpenFOAM (Lun) write the same law.
struct Lun {
  static constexpr std::array<kinetic::StateInput, 5> inputs{
      {{"alpha_s"}, {"rho_s"}, {"theta"}, {"e"}, {"g0"}}};
  static constexpr ModelMeta meta{
      "solids_pressure/lun", "Lun et al.",
      R"(p_s = \rho_s \alpha_s \Theta\left[1 + 2(1+e)\alpha_s g_0\right])",
      {"C. K. K. Lun, S. B. Savage, D. J. Jeffrey, N. Chepurniy", 1984,
       "Kinetic theories for granular flow: inelastic particles in Couette flow and slightly inelastic "
       "particles in a general flowfield",
       "J. Fluid Mech. 140, 223-256", "10.1017/S0022112084000586"},
      {}, {}, "Kinetic part rho_s alpha_s theta, collisional part 2(1+e) rho_s alpha_s^2 g0 theta."};
  template <class T> T kinetic(const Args<T>& s) const noexcept { return s.rho_s * s.alpha_s * s.theta; }
  template <class T> T collisional(const Args<T>& s) const noexcept {
    // alpha_s (alpha_s g0): finite dual slope at alpha_s = 0 also for Lun's g0 (see alpha_g0)
    return T(2) * (T(1) + s.e) * s.rho_s * s.alpha_s * radial_distribution::alpha_g0(s.alpha_s, s.g0) * s.theta;
  }
  template <class T> T operator()(const Args<T>& s) const noexcept { return kinetic(s) + collisional(s); }
};

// Syamlal, Rogers & O'Brien (1993), MFIX theory guide: p_s = K1 alpha_s^2 theta, K1 = 2(1+e) rho_s g0 -
// the collisional part only (Fluent's syamlal-obrien solids pressure is the same). The current MFiX
// code adds the kinetic part rho_s alpha_s theta (i.e. uses the Lun law); not followed. Consequently
// p_s / (alpha_s rho_s theta) -> 0 as alpha_s -> 0 (no ideal-gas limit; documented in the tests).
struct SyamlalRogersOBrien {
  static constexpr std::array<kinetic::StateInput, 5> inputs{
      {{"alpha_s"}, {"rho_s"}, {"theta"}, {"e"}, {"g0"}}};
  static constexpr ModelMeta meta{
      "solids_pressure/syamlal_rogers_obrien", "Syamlal-Rogers-O'Brien",
      R"(p_s = 2(1+e)\rho_s \alpha_s^2 g_0 \Theta)",
      {"M. Syamlal, W. Rogers, T. J. O'Brien", 1993, "MFIX Documentation: Theory Guide",
       "U.S. DOE/METC-94/1004 (DE94000087), Morgantown, WV", "10.2172/10145548"},
      {}, {},
      "Collisional part only, as published (K1 eps_s^2 Theta); current MFiX adds rho_s eps_s Theta. No "
      "dilute ideal-gas limit."};
  Lun lun{};
  template <class T> T operator()(const Args<T>& s) const noexcept { return lun.collisional(s); }
};

}  // namespace ktgf::solids_pressure
