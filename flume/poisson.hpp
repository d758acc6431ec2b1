// The pressure Poisson equation of the projection, as a 5-point symmetric operator, and its
// preconditioned conjugate-gradient solve.
//
//   sum over faces f of cell c:  k_f (p_c - p_nb) = b_c,   k_f = A_f len_f / (rho_f d_f)   (m^2 s^-1 kg^-1... )
//
// with A_f the face's open fraction, len_f its length, d_f the distance of the centres it joins
// and rho_f the face density: the discrete form of  -div((1/rho) grad p) = -div(u*)/dt  integrated
// over the cell. A face to an open boundary (p = 0 there) adds k_f to the diagonal only. A closed
// tank gives a singular operator (constants in its null space): the right-hand side is made
// consistent and the preconditioned search directions are kept at zero mean, so p keeps the mean
// of its initial guess.
//
// Preconditioners: "mg-cg" a geometric multigrid V-cycle (cell-centred, 2x2 aggregation, the
// coarse operator half the Galerkin product of the fine faces' coefficients, red-black Gauss-Seidel
// smoothing, symmetric so CG stays valid); "jacobi-cg"; "eigen-ic-cg" (Eigen's CG with its
// incomplete Cholesky, a reference).
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace flume {

template <class T>
struct BasicStencil {
  int nx = 0, ny = 0;
  std::vector<T> d;       // diagonal; 0 marks an inactive (solid) cell, left out of the system
  std::vector<T> e;       // coupling of c and c+1   (0 on the last column)
  std::vector<T> n;       // coupling of c and c+nx  (0 on the last row)
  bool singular = false;  // no face to a fixed pressure: constants are in the null space
  void resize(int nx_, int ny_);
  /// y = A x
  void apply(const T* x, T* y) const;
};
/// The operator the flume assembles and CG solves; the multigrid preconditioner may work on a
/// single-precision copy (BasicStencil<float>).
using Stencil = BasicStencil<double>;
extern template struct BasicStencil<double>;
extern template struct BasicStencil<float>;

/// The multigrid V-cycle of "mg-cg" (poisson.cpp), in single or double precision.
struct MultigridPreconditioner;

struct SolveStats {
  int iterations = 0;
  double residual = 0.0;  // ||b - A p|| / ||b||
  double seconds = 0.0;
  /// The residual stopped falling above the tolerance, within kFloorFactor of the round-off
  /// floor eps || |A| |p| + |b| || / ||b|| (`floor`): the solve is as good as doubles allow.
  bool at_floor = false;
  int restarts = 0;  // CG restarted from b - A p after a stall
  /// mg-cg: the solve stalled near the round-off floor with the single-precision V-cycle and went
  /// on with the double one (whose floor is lower)
  bool went_double = false;
  double floor = 0.0;
  bool finite = true;  // false: a NaN or Inf in b, p or A (the caller names the cell)
};

class PoissonSolver {
 public:
  /// kind: "mg-cg" (the V-cycle in single precision) | "mg-cg-double" (in double) | "jacobi-cg" |
  /// "eigen-ic-cg"; throws std::invalid_argument for another.
  explicit PoissonSolver(std::string kind);
  ~PoissonSolver();
  /// Solve A p = b to ||r|| <= tol ||b||; p holds the initial guess. b is made consistent first
  /// when A is singular. When CG's residual stops falling (no halving in stall_iterations()), b - A p
  /// is computed: within kFloorFactor x the round-off floor eps || |A| |p| + |b| || the solve is as
  /// good as doubles allow and is accepted (`at_floor`, for the caller to log: a tolerance that a
  /// large grid cannot reach is not the user's error); above it CG restarts from b - A p when its
  /// recursive residual has drifted more than 2x from it, and otherwise goes on (slow, not stuck);
  /// it throws std::runtime_error at max_iter. A
  /// non-finite residual returns at once with `finite` false.
  /// Iterations without a halving of the residual that make a stall: 10 with the multigrid
  /// preconditioner (it halves the residual every iteration or two), 200 with Jacobi (whose
  /// residual plateaus for tens of iterations on a density ratio of 1000).
  int stall_iterations() const { return mg_ ? 10 : 200; }
  static constexpr double kFloorFactor = 10.0;
  SolveStats solve(const Stencil& A, std::vector<double>& b, std::vector<double>& p, double tol, int max_iter);
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::unique_ptr<MultigridPreconditioner> mg_;
  // mg-cg: the double V-cycle a solve goes on with when it stalls near the round-off floor with the
  // single-precision one (built then, kept for later solves); `in_double_` for the solve under way
  std::unique_ptr<MultigridPreconditioner> mg_double_;
  bool in_double_ = false;
  std::vector<double> r_, z_, q_, s_;
  double active_ = 0;  // active cells of the operator being solved (singular case)
  void precondition(const Stencil& A, const double* r, double* z);
  /// r = b - A p (in A's range when singular); returns ||r||^2.
  double true_residual(const Stencil& A, const std::vector<double>& b, const std::vector<double>& p);
  /// eps || |A| |p| + |b| ||: what rounding leaves in b - A p however good p is.
  double round_off_floor(const Stencil& A, const std::vector<double>& b, const std::vector<double>& p) const;
};

}  // namespace flume
