// Shared fixtures and generic checks for the kinetic-theory closures that take a kinetic::State
// (Garzo-Dufty and GTSH viscosities, conductivity, dissipation): one state builder (d_p = 0.5 mm glass in
// air) and the generic properties every such model must have — finite and non-negative over a grid of
// extreme inputs, batch == scalar bit for bit, d/d theta by dual number == central difference, float
// close to double. The model-specific physics (limits, published values) stays in each family's test.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <span>
#include <vector>

#include "ktgf/core/batch.hpp"
#include "ktgf/kinetic/state.hpp"
#include "support/closure_checks.hpp"

namespace ktgf::test::kin {

/// Carnahan-Starling g0 = (1 - a/2)/(1 - a)^3.
inline double cs(double a) { return (1 - a / 2) / std::pow(1 - a, 3); }

/// alpha_s = a, theta = th [m^2/s^2], restitution e, g0; rho_s = 2500 kg/m^3, d_p = 5e-4 m,
/// mu_g = 1.8e-5 Pa s, rho_g = 1.2 kg/m^3, slip 0 (beta 0: the gas-free forms unless a test sets beta).
template <class T> kinetic::State<T> state(T a, T th, T e, T g0) {
  kinetic::State<T> s;
  s.alpha_s = a; s.rho_s = T(2500); s.d_p = T(5e-4); s.theta = th; s.e = e; s.g0 = g0;
  s.mu_g = T(1.8e-5); s.rho_g = T(1.2); s.slip = T(0);
  return s;
}

/// The hand-value state of the kinetic families' tests (their hand calculations are written for it):
/// alpha_s = a [1], restitution e [1], g0 [1], theta [m^2/s^2]; rho_s = 2500 kg/m^3, d_p = 5e-4 m,
/// l_char = 0.05 m (for the mean-free-path limiters), alpha_max = 0.64.
inline kinetic::State<double> hand_state(double a = 0.4, double e = 0.9, double g0 = 3.0, double theta = 0.01) {
  kinetic::State<double> s;
  s.alpha_s = a; s.rho_s = 2500; s.d_p = 5e-4; s.theta = theta; s.e = e; s.g0 = g0;
  s.l_char = 0.05; s.alpha_max = 0.64;
  return s;
}

/// m / dilute(state) at alpha_s = a (default 1e-9), g0 = 1, restitution e, on the hand-value state:
/// the dilute Chapman-Enskog ratio (1 where the source has that limit).
template <class M, class Dilute> double dilute_ratio(const M& m, Dilute dilute, double e, double a = 1e-9) {
  const auto s = hand_state(a, e, 1.0);
  return m(s) / dilute(s);
}

/// Finite and >= 0 for alpha_s in [0, 0.6], theta in [1e-8, 1e3], e in [0, 1], slip 0 and 2 m/s.
template <class M> void expect_finite_non_negative_over_grid(const M& m) {
  for (double a : {0.0, 1e-6, 0.05, 0.2, 0.4, 0.6})
    for (double th : {1e-8, 1e-4, 1.0, 1e3})
      for (double e : {0.0, 0.3, 0.7, 1.0})
        for (double slip : {0.0, 2.0}) {
          auto s = state(a, th, e, cs(a));
          s.slip = slip;
          const double v = m(s);
          EXPECT_TRUE(std::isfinite(v)) << a << " " << th << " " << e << " " << slip;
          EXPECT_GE(v, 0.0) << a << " " << th << " " << e << " " << slip;
        }
}

/// batch() over random (alpha_s, theta, e) states with the given slip equals the scalar call exactly.
template <class M> void expect_batch_bit_identical(const M& m, double slip, std::size_t n = 300) {
  const auto a = lin_samples(0.0, 0.6, n);
  const auto th = log_samples(1e-8, 1e3, n);
  const auto e = lin_samples(0.0, 1.0, n, 11);
  std::vector<kinetic::State<double>> s;
  for (std::size_t i = 0; i < n; ++i) {
    s.push_back(state(a[i], th[i], e[i], cs(a[i])));
    s.back().slip = slip;
  }
  std::vector<double> out(n);
  batch(m, std::span<const kinetic::State<double>>(s), std::span<double>(out));
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], m(s[i])) << i;
}

/// d m / d theta (dual number) against a central difference at alpha_s = a, e = 0.85, slip 1 m/s.
template <class M>
void expect_theta_derivative_matches(const M& m, double a, std::initializer_list<double> thetas, double rel_tol = 1e-6) {
  for (double th : thetas)
    EXPECT_TRUE(derivative_matches(
        [&](Dual<double> t) {
          auto s = state<Dual<double>>(a, t, 0.85, cs(a));
          s.slip = 1.0;
          return m(s);
        },
        th, rel_tol));
}

/// float within 2e-5 of double at alpha_s = 0.3, theta = 0.1, e = 0.8 (float has ~6e-8 per operation).
template <class M> void expect_float_agrees(const M& m, double slip) {
  auto sd = state(0.3, 0.1, 0.8, cs(0.3));
  auto sf = state<float>(0.3f, 0.1f, 0.8f, float(cs(0.3)));
  sd.slip = slip;
  sf.slip = float(slip);
  EXPECT_LT(rel_diff(m(sf), m(sd)), 2e-5);
}

}  // namespace ktgf::test::kin
