// Family `solids_pressure`: solids pressure p_s (kinetic + collisional where the source has both).
//   Args: ktgf::kinetic::State<T> (see kinetic/state.hpp for fields and units); each model
//   lists the fields it reads in `static constexpr std::array<kinetic::StateInput, N> inputs`.
//   Output: p_s [Pa].
#pragma once
#include <span>
#include <string_view>

#include "ktgf/core/batch.hpp"
#include "ktgf/core/math.hpp"
#include "ktgf/core/model_info.hpp"
#include "ktgf/kinetic/state.hpp"
#include "ktgf/radial_distribution/radial_distribution.hpp"

namespace ktgf::solids_pressure {

template <class T>
using Args = kinetic::State<T>;

struct Family {
  static constexpr std::string_view id = "solids_pressure";
  static constexpr std::string_view output = "p_s";
  static constexpr std::string_view unit = "Pa";
};

/// Batch form over an array of states: out[i] = model(states[i]).
template <class Model, class T>
inline void batch(const Model& model, std::span<const kinetic::State<T>> states, std::span<T> out) noexcept {
  batch_apply<Args>(model, out, states);
}

/// Elasticity modulus d p_s / d alpha_s including d g0 / d alpha_s, with g0 taken from the radial
/// distribution model `rdf` (g0 = Dual{g0, g0'}; s.g0 is ignored). Finite at alpha_s = 0 for every g0,
/// also Lun's with g0'(0) = +inf: the models form alpha_s g0 with radial_distribution::alpha_g0.
template <class Model, class Radial, class T>
T dp_dalpha(const Model& model, const Radial& rdf, const kinetic::State<T>& s) noexcept {
  return kinetic::d_dalpha<radial_distribution::Args>(model, rdf, s);
}

/// d p_s / d theta at fixed alpha_s and g0.
template <class Model, class T> T dp_dtheta(const Model& model, const kinetic::State<T>& s) noexcept {
  return kinetic::d_dtheta(model, s);
}

}  // namespace ktgf::solids_pressure
