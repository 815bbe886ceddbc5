// Multigrid-preconditioned CG (MG-PCG) for the symmetric positive-definite 5-point operator
// Stencil5 of the 2D two-fluid bed (pressure equation and solids-fraction correction).
//
// Hierarchy (aggregation-based algebraic multigrid on the structured grid):
//   - aggregates are 2 x 2 blocks of cells (a trailing odd cell joins the last pair, so any nx, ny
//     work, not only powers of two); where the mean coupling in one direction is weaker than
//     1/`semi_ratio` of the other (anisotropic cells or coefficients) the level is semi-coarsened
//     along the strong direction only;
//   - prolongation P is piecewise constant on the aggregates, restriction is P^T and the coarse
//     operator is the Galerkin product A_c = P^T A P. For a 5-point operator this is again a
//     symmetric 5-point operator (the coupling between two aggregates is the sum of the fine
//     couplings across their common edge; the diagonal is the aggregate's row sum plus its
//     external couplings), an M-matrix if A is one, SPD if A is SPD. Galerkin coarsening follows
//     the coefficients through jumps of many decades (packed bed vs freeboard) without any
//     geometric averaging rule;
//   - coarsest level (<= `coarsest_cells` cells, or no direction left to coarsen): banded Cholesky
//     (bandwidth the shorter grid side), i.e. solved directly.
// Cycle: red-black Gauss-Seidel, `nu` sweeps red->black before the coarse correction and `nu`
// sweeps black->red after it (the adjoint order), coarse correction x += omega P e_c with e_c from
// `gamma` cycles of the next level (gamma = 1: V-cycle, 2: W-cycle; one cycle below a
// semi-coarsened level). With the adjoint post-smoother
// the cycle is a symmetric linear operator M ~ A^-1 for every omega, gamma: a valid CG
// preconditioner (positive definite for the convergent cycle; tested). The constant over-correction
// omega > 1 is the classic remedy of piecewise-constant aggregation, whose coarse correction is too
// small by a factor ~2 for smooth errors (Braess 1995; Blaheta 1986).
//
// All levels are stored with a one-cell halo of zeros, so every loop is branch-free; the CG vectors
// of the finest level use the same padded layout.
// x-periodic operators (Stencil5::periodic_x): the wrap coupling of a row is stored as the west
// coupling of its first cell and the east coupling of its last, and the x-halo of a periodic level
// holds copies of the opposite column (refreshed before every sweep and operator application).
// Aggregation pairs cells as before; the wrap edge couples the last and the first aggregate (folded
// into the diagonal when one aggregate is left). With an odd number of columns the two wrap
// neighbours of a row share a colour and are updated Jacobi-wise within that half-sweep (the cycle
// stays symmetric). The coarsest direct solve orders cells row by row (bandwidth nx, which holds
// the wrap coupling).
#pragma once
#include <cstddef>
#include <vector>

namespace ktgf::solver::tfm {

struct Stencil5;  // grid2d.hpp (which includes this header for its solver member)

/// Solver of the 2D bed's SPD systems (pressure, solids-fraction correction): Grid2DSetup choice.
enum class PressureSolver { multigrid, mic0 };

struct MultigridOptions {
  int nu = 1;                 ///< red-black sweeps before and after the coarse correction [1]
  int gamma = 2;              ///< coarse cycles per fully coarsened level: 1 V-cycle, 2 W-cycle [1]
  double omega = 1.4;         ///< coarse-correction scale (over-correction of constant aggregates) [1]
  int coarsest_cells = 200;   ///< direct solve at or below this many cells [1]
  int max_levels = 16;        ///< hierarchy depth limit [1]
  double semi_ratio = 4.0;    ///< semi-coarsen when one direction's mean coupling is this much weaker [1]
};

/// MG-PCG with the Pcg5 interface: x is the warm start; stops at ||r|| <= tol max(||b||, abs_floor).
/// Returns the iterations. The hierarchy is rebuilt from `a` on every solve (the operator changes
/// every step); `setup` + `precondition` are public for tests and benchmarks.
class MultigridPcg5 {
 public:
  MultigridPcg5() = default;
  explicit MultigridPcg5(MultigridOptions o) : opt_(o) {}

  int solve(const Stencil5& a, const std::vector<double>& b, std::vector<double>& x, double tol,
            int max_iter = 2000, double abs_floor = 0.0);
  double last_residual = 0;

  /// Build the hierarchy of `a`.
  void setup(const Stencil5& a);
  /// z = M r, one cycle from zero (after setup); plain (unpadded) vectors of nx*ny.
  void precondition(const std::vector<double>& r, std::vector<double>& z);
  [[nodiscard]] std::size_t levels() const { return lv_.size(); }
  /// Grid size of level l (0 = finest).
  [[nodiscard]] int level_nx(std::size_t l) const { return lv_[l].nx; }
  [[nodiscard]] int level_ny(std::size_t l) const { return lv_[l].ny; }
  [[nodiscard]] const MultigridOptions& options() const { return opt_; }

 private:
  struct Level {
    int nx = 0, ny = 0, sx = 0;  // sx: padded row stride nx + 2
    bool px = false;             // x-periodic: halo columns mirror the opposite side
    std::vector<double> diag, inv, cw, ce, cs, cn;  // padded; couplings enter with a minus sign
    std::vector<double> x, b, r;
    std::vector<int> mapx, mapy;  // fine i (j) -> aggregate index on the next level
    [[nodiscard]] std::size_t at(int i, int j) const { return std::size_t(j + 1) * std::size_t(sx) + std::size_t(i + 1); }
    [[nodiscard]] std::size_t padded() const { return std::size_t(nx + 2) * std::size_t(ny + 2); }
  };

  void allocate(Level& l, int nx, int ny);
  void coarsen(std::size_t l);
  void factor_coarsest();
  void solve_coarsest();
  void sweep(Level& l, int colour) const;
  void residual(Level& l) const;
  void apply_padded(const Level& l, const std::vector<double>& x, std::vector<double>& y) const;
  /// Periodic level: copy the columns nx-1 and 0 into the west and east halo of v.
  void wrap_halo(const Level& l, std::vector<double>& v) const;
  void cycle(std::size_t l, bool from_zero);

  MultigridOptions opt_{};
  std::vector<Level> lv_;
  // coarsest: band Cholesky, lower band L(k, k - d) at chol_[k * (bw_ + 1) + d]
  int bw_ = 0;
  bool transposed_ = false;
  std::vector<double> chol_, cb_;
  // CG vectors (padded finest layout)
  std::vector<double> x_, r_, z_, p_, q_;
};

}  // namespace ktgf::solver::tfm
