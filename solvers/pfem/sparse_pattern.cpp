#include "pfem/sparse_pattern.hpp"

#include <algorithm>
#include <stdexcept>

namespace tf::pfem {
namespace {

// For every node: the indices of the cliques holding it, of count cliques whose nodes are
// nodes_of(c); and, when at is given, where the node stands in each of them (at[k] for the
// holder nodes[k]).
template <class NodesOf>
Cliques holders(std::size_t n, std::size_t count, const NodesOf& nodes_of, std::vector<std::int32_t>* at = nullptr) {
  Cliques h;
  h.start.assign(n + 1, 0);
  for (std::size_t c = 0; c < count; ++c)
    for (const auto i : nodes_of(c)) ++h.start[i + 1];
  for (std::size_t i = 0; i < n; ++i) h.start[i + 1] += h.start[i];
  h.nodes.resize(h.start[n]);
  if (at) at->resize(h.start[n]);
  std::vector<int> fill(h.start.begin(), h.start.end() - 1);
  for (std::size_t c = 0; c < count; ++c) {
    std::int32_t q = 0;
    for (const auto i : nodes_of(c)) {
      if (at) (*at)[fill[i]] = q++;
      h.nodes[fill[i]++] = static_cast<std::int32_t>(c);
    }
  }
  return h;
}

// Distinct nodes into list[0 ..): list[length] = i, kept (length + 1) unless seen[i] == mark
// already, and seen[i] = mark. Branch-free, as the test is unpredictable (about one node in
// three is new); list must hold every node offered.
class DistinctNodes {
public:
  DistinctNodes(std::vector<std::int32_t>& list, std::vector<std::int32_t>& seen, std::int32_t mark, std::size_t length)
      : list_(list), seen_(seen), mark_(mark), length_(length) {}
  void add(std::int32_t i) {
    list_[length_] = i;
    length_ += static_cast<std::size_t>(seen_[i] != mark_);
    seen_[i] = mark_;
  }
  std::size_t length() const { return length_; }

private:
  std::vector<std::int32_t>& list_;
  std::vector<std::int32_t>& seen_;
  std::int32_t mark_;
  std::size_t length_;
};

}  // namespace

Cliques node_triangles(const std::vector<Triangle>& triangles, std::size_t n) {
  return holders(n, triangles.size(), [&](std::size_t e) { return std::span<const std::int32_t>(triangles[e]); });
}

Cliques node_patches(const std::vector<Triangle>& triangles, const Cliques& around, const std::vector<std::uint8_t>& include) {
  const std::size_t n = around.size();
  Cliques p;
  std::vector<std::int32_t> seen(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    if (!include[k]) continue;
    const auto kk = static_cast<std::int32_t>(k);
    const std::size_t first = p.nodes.size();
    p.nodes.resize(first + 1 + 3 * around[k].size());
    DistinctNodes patch(p.nodes, seen, kk, first);
    patch.add(kk);
    for (const auto e : around[k])
      for (const auto i : triangles[e]) patch.add(i);
    p.nodes.resize(patch.length());
    p.start.push_back(static_cast<int>(patch.length()));
  }
  return p;
}

SparsePattern::SparsePattern(const std::vector<Triangle>& triangles, const Cliques& in_triangles, const Cliques& extra)
    : n_(in_triangles.size()) {
  // Column j: its diagonal and the nodes of every clique holding j, each once (marked by
  // seen[i] == j), sorted; then each clique's entries (i, j) take their slots from the
  // positions of the rows i in that column.
  std::vector<std::int32_t> at_in_extra;  // where node j stands in its holder in_extra.nodes[k]
  const Cliques in_extra = holders(n_, extra.size(), [&](std::size_t c) { return extra[c]; }, &at_in_extra);
  slots_.resize(triangles.size());
  extra_offset_.assign(extra.size() + 1, 0);
  for (std::size_t c = 0; c < extra.size(); ++c) extra_offset_[c + 1] = extra_offset_[c] + extra[c].size() * extra[c].size();
  extra_slots_.resize(extra_offset_.back());
  std::vector<std::int32_t> seen(n_, -1);
  std::vector<int> position(n_);
  std::vector<std::int32_t> column;
  outer_.assign(n_ + 1, 0);
  inner_.clear();
  for (std::size_t j = 0; j < n_; ++j) {
    const auto jj = static_cast<std::int32_t>(j);
    std::size_t offered = 1 + 3 * in_triangles[j].size();
    for (const auto c : in_extra[j]) offered += extra[c].size();
    column.resize(offered);
    DistinctNodes rows(column, seen, jj, 0);
    rows.add(jj);
    for (const auto e : in_triangles[j])
      for (const auto i : triangles[e]) rows.add(i);
    for (const auto c : in_extra[j])
      for (const auto i : extra[c]) rows.add(i);
    // The rows are distinct, so each one's place in the sorted column is the number of rows
    // below it: a branch-free rank sort, O(count^2) for about 19 rows, where a comparison sort's
    // branches are unpredictable.
    const std::size_t count = rows.length(), base = inner_.size();
    inner_.resize(base + count);
    for (std::size_t k = 0; k < count; ++k) {
      std::size_t rank = 0;
      for (std::size_t l = 0; l < count; ++l) rank += static_cast<std::size_t>(column[l] < column[k]);
      inner_[base + rank] = column[k];
      position[column[k]] = static_cast<int>(base + rank);
    }
    outer_[j + 1] = static_cast<int>(inner_.size());
    for (const auto e : in_triangles[j]) {
      const Triangle& t = triangles[e];
      const int b = static_cast<int>(std::find(t.begin(), t.end(), static_cast<std::int32_t>(j)) - t.begin());
      for (int a = 0; a < 3; ++a) slots_[e][3 * a + b] = position[t[a]];
    }
    for (int k = in_extra.start[j]; k < in_extra.start[j + 1]; ++k) {
      const auto c = static_cast<std::size_t>(in_extra.nodes[k]);
      const auto nodes_c = extra[c];
      const auto m = nodes_c.size(), q = static_cast<std::size_t>(at_in_extra[k]);
      for (std::size_t p = 0; p < m; ++p) extra_slots_[extra_offset_[c] + p * m + q] = position[nodes_c[p]];
    }
  }
}

SparseMatrix SparsePattern::zero_matrix() const {
  SparseMatrix A(static_cast<int>(n_), static_cast<int>(n_));
  A.resizeNonZeros(static_cast<Eigen::Index>(inner_.size()));
  std::copy(outer_.begin(), outer_.end(), A.outerIndexPtr());
  std::copy(inner_.begin(), inner_.end(), A.innerIndexPtr());
  std::fill_n(A.valuePtr(), inner_.size(), 0.0);
  return A;
}

void SparsePattern::scatter(const std::vector<LocalMatrix>& local, SparseMatrix& A) const {
  if (local.size() != slots_.size()) throw std::invalid_argument("scatter: one local matrix per triangle expected");
  double* values = A.valuePtr();
  for (std::size_t e = 0; e < slots_.size(); ++e)
    for (int k = 0; k < 9; ++k) values[slots_[e][k]] += local[e][k];
}

void SparsePattern::scatter_extra(std::span<const double> local, SparseMatrix& A) const {
  if (local.size() != extra_slots_.size()) throw std::invalid_argument("scatter_extra: wrong size of the local matrices");
  double* values = A.valuePtr();
  for (std::size_t k = 0; k < extra_slots_.size(); ++k) values[extra_slots_[k]] += local[k];
}

std::vector<double> assembled_diagonal(const std::vector<Triangle>& triangles, const std::vector<LocalMatrix>& local,
                                       std::size_t n) {
  if (local.size() != triangles.size()) throw std::invalid_argument("assembled_diagonal: one local matrix per triangle expected");
  std::vector<double> d(n, 0.0);
  for (std::size_t e = 0; e < triangles.size(); ++e)
    for (int k = 0; k < 3; ++k) d[triangles[e][k]] += local[e][4 * k];
  return d;
}

void fix_unknowns(SparseMatrix& A, const std::vector<std::uint8_t>& fixed) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  double* a = A.valuePtr();
  for (int j = 0; j < A.cols(); ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k)
      if (fixed[j] || fixed[inner[k]]) a[k] = (inner[k] == j) ? 1.0 : 0.0;
}

void apply_dirichlet(SparseMatrix& A, Eigen::MatrixXd& B, const std::vector<std::uint8_t>& fixed,
                     const Eigen::MatrixXd& value) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* a = A.valuePtr();
  for (int j = 0; j < A.cols(); ++j)
    if (fixed[j])
      for (int k = outer[j]; k < outer[j + 1]; ++k)
        if (!fixed[inner[k]]) B.row(inner[k]) -= a[k] * value.row(j);
  fix_unknowns(A, fixed);
  for (int i = 0; i < A.rows(); ++i)
    if (fixed[i]) B.row(i) = value.row(i);
}

}  // namespace tf::pfem
