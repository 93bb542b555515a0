// SparsePattern against Eigen's own assembly from triplets: the same nonzeros, and the slots of
// the triangles and of the extra cliques add each local entry where setFromTriplets puts it.
#include <gtest/gtest.h>

#include "pfem/delaunay.hpp"
#include "pfem/sparse_pattern.hpp"

namespace tf::pfem {
namespace {

struct Mesh {
  std::vector<Vec2> x;
  std::vector<Triangle> triangles;
  Cliques around, patches;
};

// A perturbed 8 x 6 lattice with the node patches of every third node.
Mesh lattice_mesh() {
  Mesh m;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 8; ++i) m.x.emplace_back(i + 0.2 * (j % 2), j + 0.1 * ((i * 7) % 3));
  m.triangles = delaunay_triangles(m.x);
  std::vector<std::uint8_t> include(m.x.size());
  for (std::size_t k = 0; k < include.size(); k += 3) include[k] = 1;
  m.around = node_triangles(m.triangles, m.x.size());
  m.patches = node_patches(m.triangles, m.around, include);
  return m;
}

TEST(SparsePattern, MatchesEigenTripletAssembly) {
  const Mesh m = lattice_mesh();
  const auto n = static_cast<int>(m.x.size());
  const SparsePattern pattern(m.triangles, m.around, m.patches);
  std::vector<Eigen::Triplet<double>> triplets;
  for (int i = 0; i < n; ++i) triplets.emplace_back(i, i, 0.5);
  std::vector<LocalMatrix> local(m.triangles.size());
  for (std::size_t e = 0; e < m.triangles.size(); ++e)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        local[e][3 * a + b] = 1.0 + static_cast<double>(e) + 0.1 * a + 0.01 * b;
        triplets.emplace_back(m.triangles[e][a], m.triangles[e][b], local[e][3 * a + b]);
      }
  std::vector<double> extra;
  for (std::size_t c = 0; c < m.patches.size(); ++c) {
    ASSERT_EQ(extra.size(), pattern.extra_offset(c));
    for (const auto i : m.patches[c])
      for (const auto j : m.patches[c]) {
        extra.push_back(1e-3 * static_cast<double>(c + 1) + 1e-5 * i - 1e-6 * j);
        triplets.emplace_back(i, j, extra.back());
      }
  }
  SparseMatrix expected(n, n);
  expected.setFromTriplets(triplets.begin(), triplets.end());

  SparseMatrix A = pattern.zero_matrix();
  ASSERT_EQ(A.nonZeros(), expected.nonZeros());
  for (int i = 0; i < n; ++i) A.coeffRef(i, i) += 0.5;
  pattern.scatter(local, A);
  pattern.scatter_extra(extra, A);
  for (int j = 0; j <= n; ++j) EXPECT_EQ(A.outerIndexPtr()[j], expected.outerIndexPtr()[j]);
  for (Eigen::Index k = 0; k < expected.nonZeros(); ++k) {
    EXPECT_EQ(A.innerIndexPtr()[k], expected.innerIndexPtr()[k]) << k;
    EXPECT_DOUBLE_EQ(A.valuePtr()[k], expected.valuePtr()[k]) << k;
  }
}

TEST(SparsePattern, AssembledDiagonalIsTheScatteredMatrixDiagonal) {
  const Mesh m = lattice_mesh();
  const SparsePattern pattern(m.triangles, m.around);
  std::vector<LocalMatrix> local(m.triangles.size());
  for (std::size_t e = 0; e < m.triangles.size(); ++e)
    for (int k = 0; k < 9; ++k) local[e][k] = 1.0 + 0.5 * static_cast<double>(e) + 0.1 * k;
  SparseMatrix A = pattern.zero_matrix();
  pattern.scatter(local, A);
  const std::vector<double> d = assembled_diagonal(m.triangles, local, m.x.size());
  ASSERT_EQ(d.size(), m.x.size());
  for (int i = 0; i < A.rows(); ++i) EXPECT_DOUBLE_EQ(d[static_cast<std::size_t>(i)], A.coeff(i, i)) << i;
}

TEST(SparsePattern, EveryColumnSortedWithItsDiagonal) {
  const Mesh m = lattice_mesh();
  const SparseMatrix A = SparsePattern(m.triangles, m.around).zero_matrix();
  for (int j = 0; j < A.cols(); ++j) {
    bool diagonal = false;
    for (int k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k) {
      if (k > A.outerIndexPtr()[j]) EXPECT_LT(A.innerIndexPtr()[k - 1], A.innerIndexPtr()[k]);
      diagonal = diagonal || A.innerIndexPtr()[k] == j;
    }
    EXPECT_TRUE(diagonal) << j;
  }
}

}  // namespace
}  // namespace tf::pfem
