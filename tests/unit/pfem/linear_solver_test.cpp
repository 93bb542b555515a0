// CHOLMOD and Eigen's preconditioned CG agree on a P1 Poisson problem (Laplacian plus a small
// mass term, Dirichlet on the boundary), and both reproduce the discrete solution.
#include <gtest/gtest.h>

#include "pfem/delaunay.hpp"
#include "pfem/linear_solver.hpp"
#include "pfem/p1_triangle.hpp"
#include "pfem/sparse_pattern.hpp"

namespace tf::pfem {
namespace {

struct Poisson {
  SparseMatrix A;
  Eigen::MatrixXd b;
  Eigen::VectorXd exact;
};

Poisson poisson_problem(int m) {
  std::vector<Vec2> x;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i) x.emplace_back(static_cast<double>(i) / m, static_cast<double>(j) / m + 0.1 * (i % 2) / m);
  const auto tris = delaunay_triangles(x);
  const SparsePattern pattern(tris, node_triangles(tris, x.size()));
  std::vector<LocalMatrix> local(tris.size());
  for (std::size_t e = 0; e < tris.size(); ++e) {
    const P1Triangle t(x[tris[e][0]], x[tris[e][1]], x[tris[e][2]]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) local[e][3 * i + j] = t.area * t.grad_N[i].dot(t.grad_N[j]) + (i == j ? t.area / 3 : 0);
  }
  Poisson p{pattern.zero_matrix(), Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(x.size()), 2), {}};
  pattern.scatter(local, p.A);
  // Right-hand side of a known nodal vector, so the exact discrete solution is known.
  p.exact.resize(static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) p.exact(static_cast<Eigen::Index>(i)) = std::sin(3 * x[i].x()) * std::cosh(x[i].y());
  p.b.col(0) = p.A * p.exact;
  p.b.col(1) = 2.0 * p.b.col(0);
  return p;
}

TEST(LinearSolvers, CholmodAndEigenAgreeOnPoisson) {
  const Poisson p = poisson_problem(40);
  auto cholmod = make_cholmod_solver();
  auto cg = make_eigen_cg_solver(1e-12);
  Eigen::MatrixXd x1, x2;
  cholmod->analyze(p.A);
  cholmod->factorize(p.A);
  cholmod->solve(p.b, x1);
  cg->analyze(p.A);
  cg->factorize(p.A);
  cg->solve(p.b, x2);
  EXPECT_LT((x1.col(0) - p.exact).norm() / p.exact.norm(), 1e-12);
  EXPECT_LT((x2.col(0) - p.exact).norm() / p.exact.norm(), 1e-9);
  EXPECT_LT((x1 - x2).norm() / x1.norm(), 1e-9);
  EXPECT_LT((x1.col(1) - 2.0 * p.exact).norm() / p.exact.norm(), 1e-11);
}

TEST(LinearSolvers, DirichletRowsKeepTheirValues) {
  Poisson p = poisson_problem(10);
  const auto n = p.A.rows();
  std::vector<std::uint8_t> fixed(static_cast<std::size_t>(n), 0);
  Eigen::MatrixXd value = Eigen::MatrixXd::Zero(n, 2);
  for (Eigen::Index i = 0; i < n; i += 7) {
    fixed[static_cast<std::size_t>(i)] = 1;
    value.row(i) << p.exact(i), 2 * p.exact(i);
  }
  apply_dirichlet(p.A, p.b, fixed, value);
  for (const PfemLinearSolver kind : {PfemLinearSolver::cholmod, PfemLinearSolver::eigen_cg}) {
    auto s = make_spd_solver(kind);
    Eigen::MatrixXd x;
    s->analyze(p.A);
    s->factorize(p.A);
    s->solve(p.b, x);
    EXPECT_LT((x.col(0) - p.exact).norm() / p.exact.norm(), 1e-8) << to_string(kind);
  }
}

TEST(LinearSolvers, CholmodRejectsAnIndefiniteMatrix) {
  Poisson p = poisson_problem(4);
  p.A *= -1.0;
  auto s = make_cholmod_solver();
  s->analyze(p.A);
  EXPECT_THROW(s->factorize(p.A), std::runtime_error);
}

}  // namespace
}  // namespace tf::pfem
