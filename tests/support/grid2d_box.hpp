// 2D two-fluid tests: a closed box of nx x ny cells, width w x height h [m], with the granular
// temperature transported (the theta-equation tests' common set-up; each test adds its own terms).
#pragma once
#include <vector>

#include "ktgf/solver/tfm/grid2d.hpp"

namespace ktgf::test {

inline solver::tfm::Grid2DSetup theta_box(int nx, int ny, double w, double h) {
  solver::tfm::Grid2DSetup s;
  s.nx = nx;
  s.ny = ny;
  s.width = w;
  s.height = h;
  s.theta_mode = solver::tfm::ThetaMode::transport;
  return s;
}

// The small bubbling beds' start: the lower half of the rows at alpha_s = 0.55 - 0.01 ((7 i + 3 j) mod 5)
// (a seeded perturbation of 0.51 ... 0.55, so that bubbles do not start symmetric), empty above.
inline std::vector<double> bubbling_fill(const solver::tfm::Grid2D& g) {
  std::vector<double> a(std::size_t(g.nx() * g.ny()), 0.0);
  for (int j = 0; j < g.ny() / 2; ++j)
    for (int i = 0; i < g.nx(); ++i) a[g.cell(i, j)] = 0.55 - 0.01 * ((i * 7 + j * 3) % 5);
  return a;
}

}  // namespace ktgf::test
