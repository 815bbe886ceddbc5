// Family `radial_distribution`: the radial distribution function at contact g0 of a
// monodisperse solids phase.
//   Inputs: alpha_s [1] solids volume fraction, alpha_max [1] maximum packing (models that
//           do not use it ignore it).
//   Output: g0 [1]; g0 -> 1 as alpha_s -> 0.
// d g0 / d alpha_s: `g0_prime(model, args)` (exact, by the dual number) or a model's own
// analytic `prime()` where it defines one.
#pragma once
#include <array>
#include <span>
#include <string_view>

#include "ktgf/core/batch.hpp"
#include "ktgf/core/math.hpp"
#include "ktgf/core/model_info.hpp"

namespace ktgf::radial_distribution {

template <class T>
struct Args {
  T alpha_s;    ///< solids volume fraction [1]
  T alpha_max;  ///< maximum packing [1]
};

struct Family {
  static constexpr std::string_view id = "radial_distribution";
  static constexpr std::string_view output = "g0";
  static constexpr std::string_view unit = "1";
  static constexpr std::array<std::string_view, 2> inputs{"alpha_s", "alpha_max"};
  template <class T> static constexpr Args<T> args(std::span<const T> x) noexcept { return {x[0], x[1]}; }
};

/// d g0 / d alpha_s by forward-mode differentiation of the model's own kernel.
template <class Model, class T>
T g0_prime(const Model& model, const Args<T>& a) noexcept {
  return model(Args<Dual<T>>{Dual<T>{a.alpha_s, T(1)}, Dual<T>{a.alpha_max, T(0)}}).d;
}

/// alpha_s * g0, the factor of every collisional term, with the product rule's alpha_s g0' term at its
/// limit where alpha_s is exactly 0. Every g0 of this family has g0' = O(alpha_s^(-2/3)) as alpha_s -> 0
/// (Lun's cube root is the strongest; the others are analytic at 0), so d(alpha_s g0)/d alpha_s =
/// g0 + alpha_s g0' -> g0(0). A dual-number Lun g0 at alpha_s = 0 carries its true slope g0' = +inf,
/// and the plain product would form 0 * inf = NaN (an exactly empty cell then poisons the solids-pressure
/// slope dp_s/dalpha_s of a solver). Plain scalars: the plain product (bit-identical).
template <class T> constexpr T alpha_g0(const T& alpha_s, const T& g0) noexcept { return alpha_s * g0; }
template <class T> constexpr Dual<T> alpha_g0(const Dual<T>& alpha_s, const Dual<T>& g0) noexcept {
  return {alpha_g0(alpha_s.v, g0.v), alpha_s.d * g0.v + (alpha_s.v == T(0) ? T(0) : alpha_s.v * g0.d)};
}

template <class Model, class T>
inline void batch(const Model& model, std::span<const T> alpha_s, std::span<const T> alpha_max,
                  std::span<T> g0) noexcept {
  batch_apply<Args>(model, g0, alpha_s, alpha_max);
}

}  // namespace ktgf::radial_distribution
