// The contact slots of the DEM engine: each slot is a type chosen at compile time (the scene
// runner picks the instantiation once, outside the contact loop), with an explicit `None` that
// the engine removes by `if constexpr`. The damping of each normal law comes from the
// catalogue's contact_damping maps, never from a private formula.
#pragma once
#include <cmath>
#include <type_traits>

#include "ktgf/contact/cohesion.hpp"
#include "ktgf/contact/normal.hpp"
#include "ktgf/contact/rolling.hpp"
#include "ktgf/contact/tangential.hpp"
#include "ktgf/contact_damping/contact_damping.hpp"

namespace ktgf::solver::dem {

struct NoTangential {};
struct NoRolling {};
struct NoCohesion {};

/// Normal dashpot eta_n(m*, delta, R*) of a linear spring, from contact_damping::linear_damping_from_e.
/// The map is exactly proportional to sqrt(m*), so it is evaluated once per material pair
/// at m* = 1 kg and scaled per contact.
struct LinearDashpot {
  double c = 0;  ///< eta_n at m* = 1 kg [kg^1/2 s^-1]
  LinearDashpot() = default;
  LinearDashpot(const contact::Hooke& h, double e) : c(contact_damping::linear_damping_from_e(e, h.k_n, 1.0)) {}
  [[nodiscard]] double eta(double m_eff, double /*delta*/, double /*r_eff*/) const noexcept {
    return c * std::sqrt(m_eff);
  }
};

/// Tsuji dashpot of a Hertz contact, eta = alpha sqrt(m* k_h) delta^{1/4}, k_h = 4/3 E* sqrt(R*),
/// with alpha(e) from the catalogue's Hertz map (set by the caller).
struct TsujiDashpot {
  double alpha = 0;
  double k_h_per_sqrt_r = 0;  ///< 4/3 E*
  TsujiDashpot() = default;
  TsujiDashpot(const contact::Hertz& h, double alpha_e) : alpha(alpha_e), k_h_per_sqrt_r(4.0 / 3.0 * h.e_star) {}
  [[nodiscard]] double eta(double m_eff, double delta, double r_eff) const noexcept {
    return alpha * std::sqrt(m_eff * k_h_per_sqrt_r * std::sqrt(r_eff) * std::sqrt(delta));
  }
};

template <class Normal> struct dashpot_of;
template <> struct dashpot_of<contact::Hooke> { using type = LinearDashpot; };
template <> struct dashpot_of<contact::Hertz> { using type = TsujiDashpot; };
template <class Normal> using dashpot_t = typename dashpot_of<Normal>::type;

template <class Tangential> inline constexpr bool has_tangential = !std::is_same_v<Tangential, NoTangential>;
template <class Rolling> inline constexpr bool has_rolling = !std::is_same_v<Rolling, NoRolling>;
template <class Cohesion> inline constexpr bool has_cohesion = !std::is_same_v<Cohesion, NoCohesion>;
/// Rolling laws that keep a spring per contact (a rotation theta, in the pair history).
template <class Rolling> inline constexpr bool rolling_has_spring = std::is_same_v<Rolling, contact::Epsd>;
/// Tangential laws whose stiffness depends on the overlap (the books then carry the work the
/// stiffness change does on the spring, 0.5 dk |xi|^2).
template <class Tangential> inline constexpr bool tangential_stiffness_varies = std::is_same_v<Tangential, contact::Mindlin>;
/// Normal laws whose tangent stiffness depends on the overlap (EPSD's k_r follows it).
template <class Normal> inline constexpr bool normal_stiffness_varies = !std::is_same_v<Normal, contact::Hooke>;

/// The linear-history law a tangential slot acts with at overlap delta: itself for
/// linear_history, the law at k_t = 8 G* sqrt(R* delta) for mindlin (contact::Mindlin::at).
inline const contact::LinearHistory& tangential_law(const contact::LinearHistory& t, double, double) noexcept {
  return t;
}
inline contact::LinearHistory tangential_law(const contact::Mindlin& t, double delta, double r_eff) noexcept {
  return t.at(delta, r_eff);
}

/// The running energy books [J]. total() stays constant up to the time-integration error.
struct Books {
  double ke_trans = 0, ke_rot = 0, elastic = 0, potential = 0;
  double cohesive = 0;  ///< potential energy of the cohesion (van der Waals) pairs, <= 0
  /// diss_tangential: tangential dashpot, and the spring energy a contact still held when it
  /// ended; diss_rolling: rolling dashpot, plastic rolling, rolling spring at the end. Every term
  /// is the trapezoidal work of its force over the two half kicks it acts on (Engine::spring_book).
  double diss_normal = 0, diss_tangential = 0, diss_sliding = 0, diss_rolling = 0;
  double work_external = 0;  ///< work done on the particles by non-conservative body forces (drag)
  /// Energy put into tangential/rolling springs by a change of their stiffness (mindlin
  /// k_t(delta), epsd k_r(delta) on Hertz), 1/2 (k_{n+1} - k_n) xi_n . xi_{n+1} per step, and by
  /// their rotation with the contact plane [J]: those springs are not potentials, so this is work
  /// from outside the books' other terms.
  double work_stiffness = 0;
  [[nodiscard]] double dissipated() const noexcept {
    return diss_normal + diss_tangential + diss_sliding + diss_rolling;
  }
  [[nodiscard]] double total() const noexcept {
    return ke_trans + ke_rot + elastic + cohesive + potential + dissipated() - work_external - work_stiffness;
  }
};

}  // namespace ktgf::solver::dem
