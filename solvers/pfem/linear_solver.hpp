#pragma once
// Sparse symmetric positive definite solves behind one interface (PfemOptions::linear_solver
// picks the pressure solver; the momentum needs none, pfem_simulation.cpp):
// CHOLMOD's supernodal Cholesky (cholmod_solver.cpp, the only file that includes cholmod.h) or
// Eigen's conjugate gradients with an incomplete-Cholesky preconditioner (eigen_solver.cpp).
#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/scene/pfem_options.hpp"
#include "pfem/sparse_pattern.hpp"

namespace tf::pfem {

class SpdSolver {
public:
  virtual ~SpdSolver() = default;
  // A new sparsity pattern: symbolic analysis (fill-reducing ordering) where the method has one.
  virtual void analyze(const SparseMatrix& A) = 0;
  // New values on the analysed pattern. Throws std::runtime_error when A is not positive definite.
  virtual void factorize(const SparseMatrix& A) = 0;
  // Solves A X = B column by column; X on entry is the initial guess of iterative methods.
  // Throws std::runtime_error when the solve fails.
  virtual void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) = 0;
};

std::unique_ptr<SpdSolver> make_cholmod_solver();
std::unique_ptr<SpdSolver> make_eigen_cg_solver(double relative_tolerance = 1e-10);
std::unique_ptr<SpdSolver> make_spd_solver(PfemLinearSolver kind);

}  // namespace tf::pfem
