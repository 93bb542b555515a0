#pragma once
// The sparsity of a system with one unknown per node, in Eigen's compressed-column storage
// (both triangles stored; every node has its diagonal), built from cliques: sets of nodes
// coupled all to all (the triangles of the mesh; for the pressure Schur complement also the
// node patches). Each clique knows the value slots of its local matrix, so assembly is one
// scatter of precomputed local matrices (as Kratos and deal.II assemble).
#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "pfem/delaunay.hpp"

namespace tf::pfem {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using LocalMatrix = std::array<double, 9>;  // row-major, local node i, j

// Node lists in compressed form: clique c is nodes[start[c] .. start[c + 1]).
struct Cliques {
  std::vector<int> start{0};
  std::vector<std::int32_t> nodes;
  std::size_t size() const { return start.size() - 1; }
  std::span<const std::int32_t> operator[](std::size_t c) const {
    return {nodes.data() + start[c], static_cast<std::size_t>(start[c + 1] - start[c])};
  }
};

// For every node: the indices of the triangles holding it.
Cliques node_triangles(const std::vector<Triangle>& triangles, std::size_t nodes);
// For every node k with include[k]: the nodes of the triangles around it (k first), around the
// node_triangles of the same triangles.
Cliques node_patches(const std::vector<Triangle>& triangles, const Cliques& around, const std::vector<std::uint8_t>& include);

class SparsePattern {
public:
  SparsePattern() = default;
  // around: node_triangles(triangles, nodes).
  SparsePattern(const std::vector<Triangle>& triangles, const Cliques& around, const Cliques& extra = Cliques{});

  // A zeroed matrix of this pattern.
  SparseMatrix zero_matrix() const;
  // A += local matrices of every triangle (local[e] for triangle e).
  void scatter(const std::vector<LocalMatrix>& local, SparseMatrix& A) const;
  // A += local matrices of the extra cliques, stored one after the other (row-major m x m for
  // a clique of m nodes), as laid out by extra_offset.
  void scatter_extra(std::span<const double> local, SparseMatrix& A) const;
  std::size_t extra_offset(std::size_t c) const { return extra_offset_[c]; }

private:
  std::vector<int> outer_, inner_;
  std::vector<std::array<int, 9>> slots_;
  std::vector<int> extra_slots_;
  std::vector<std::size_t> extra_offset_;
  std::size_t n_ = 0;
};

// The diagonal of the matrix the local matrices assemble to (local[e] of triangle e), n nodes.
std::vector<double> assembled_diagonal(const std::vector<Triangle>& triangles, const std::vector<LocalMatrix>& local,
                                       std::size_t n);

// The rows and columns of the fixed unknowns become those of the identity: the Dirichlet
// conditions of a correction that is zero at them (A stays symmetric).
void fix_unknowns(SparseMatrix& A, const std::vector<std::uint8_t>& fixed);

// Dirichlet conditions in place: for every fixed unknown i the row and column of A become those
// of the identity and B(i, :) = value(i, :); the columns' products move to the right-hand side
// of the free rows, so A stays symmetric. Works on B with any number of columns.
void apply_dirichlet(SparseMatrix& A, Eigen::MatrixXd& B, const std::vector<std::uint8_t>& fixed,
                     const Eigen::MatrixXd& value);

}  // namespace tf::pfem
