// Eigen's preconditioned conjugate gradients (the matrices are symmetric positive definite),
// warm-started from X, with an incomplete-Cholesky preconditioner in AMD ordering.
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/OrderingMethods>

#include <stdexcept>

#include "pfem/linear_solver.hpp"

namespace tf::pfem {
namespace {

template <class Preconditioner>
class EigenCgSolver final : public SpdSolver {
public:
  explicit EigenCgSolver(double tolerance) { cg_.setTolerance(tolerance); }

  void analyze(const SparseMatrix&) override {}

  void factorize(const SparseMatrix& A) override {
    matrix_ = A;  // the solver keeps a reference to the matrix it was given
    cg_.compute(matrix_);
    if (cg_.info() != Eigen::Success) throw std::runtime_error("preconditioner failed (matrix not positive definite)");
  }

  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) override {
    if (X.rows() != B.rows() || X.cols() != B.cols()) X = Eigen::MatrixXd::Zero(B.rows(), B.cols());
    for (Eigen::Index c = 0; c < B.cols(); ++c) {
      Eigen::VectorXd x = cg_.solveWithGuess(B.col(c), X.col(c));
      if (cg_.info() != Eigen::Success) throw std::runtime_error("conjugate gradients did not converge");
      X.col(c) = x;
    }
  }

private:
  SparseMatrix matrix_;
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Preconditioner> cg_;
};

}  // namespace

std::unique_ptr<SpdSolver> make_eigen_cg_solver(double tolerance) {
  return std::make_unique<EigenCgSolver<Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>>(tolerance);
}

}  // namespace tf::pfem
