// PfemSimulation's restart state (pfem_simulation.hpp): the nodes and the mesh whole, the
// clock, the step cap of a retry, the stall window, the counters the manifest reports and the
// pressure factorisation still in reuse (its age, fixed pressures and dt, and the matrix it
// factorised, in compressed columns), named once for both saving and loading. Not kept, since
// the next step makes them again: the node patches, the pressure pattern and its analysis, the
// triangles around each node (rebuilt by restore()). restore() factorises the kept matrix again:
// the same matrix on the same analysis gives the same factor, so the resumed run reuses what
// the run in one go would have reused.
#include <stdexcept>
#include <string>
#include <vector>

#include "core/output/restart_file.hpp"
#include "pfem/pfem_simulation.hpp"

namespace tf {

template <>
struct RestartRecord<Vec2> {
  static constexpr bool is_record = true;
  using Component = double;
  static constexpr std::size_t size = 2;
};

}  // namespace tf

namespace tf::pfem {

template <class Self, class Visit>
void PfemSimulation::visit_state(Self& self, Visit&& visit) {
  auto& n = self.nodes_;
  visit("node_x", n.x), visit("node_v", n.v), visit("node_a", n.a), visit("node_p", n.p);
  visit("node_kind", n.kind), visit("node_surface", n.surface), visit("node_wet", n.wet);
  visit("wall", self.wall_);
  auto& m = self.mesh_;
  visit("mesh_triangles", m.triangles), visit("mesh_in_mesh", m.in_mesh);
  visit("mesh_free_surface", m.free_surface), visit("mesh_free_surface_edges", m.free_surface_edges);
  visit("mesh_surface_edge_mask", m.surface_edge_mask), visit("x_remeshed", self.x_remeshed_);
  visit("time", self.t_), visit("dt", self.dt_), visit("dt_cap", self.dt_cap_), visit("area0", self.area0_);
  visit("remesh_area_change", self.remesh_area_change_);
  visit("remesh_area_change_total", self.remesh_area_change_total_);
  visit("steps", self.steps_), visit("total_iterations", self.total_iterations_);
  visit("retries", self.retries_), visit("remeshes", self.remeshes_);
  visit("factorisations", self.factorisations_), visit("last_iterations", self.last_iterations_);
  visit("factor_age", self.factor_age_), visit("factor_fixed_p", self.factor_fixed_p_);
  visit("factor_dt", self.factor_dt_);
  visit("cost_remesh", self.cost_.remesh), visit("cost_assembly", self.cost_.assembly);
  visit("cost_solve", self.cost_.solve);
  StallWatch::visit_state(self.stall_, visit);
}

void PfemSimulation::save(RestartWriter& out) const {
  visit_state(*this, RestartSave{out});
  const bool live = factor_age_ >= 0;
  const auto nnz = live ? static_cast<std::size_t>(factor_matrix_.nonZeros()) : 0;
  const int* outer = factor_matrix_.outerIndexPtr();
  const int cols = live ? static_cast<int>(factor_matrix_.cols()) + 1 : 0;
  out.put("factor_matrix_outer", std::vector<std::int32_t>(outer, outer + cols));
  out.put("factor_matrix_inner", std::vector<std::int32_t>(factor_matrix_.innerIndexPtr(),
                                                           factor_matrix_.innerIndexPtr() + nnz));
  out.put("factor_matrix_values", std::vector<double>(factor_matrix_.valuePtr(), factor_matrix_.valuePtr() + nnz));
}

void PfemSimulation::restore_factorisation(const RestartReader& in) {
  std::vector<std::int32_t> outer, inner;
  std::vector<double> values;
  in.get("factor_matrix_outer", outer), in.get("factor_matrix_inner", inner), in.get("factor_matrix_values", values);
  factor_matrix_ = SparseMatrix();
  if (factor_age_ < 0) return;
  const std::size_t n = nodes_.size();
  const auto bad = [&](const std::string& what) {
    return std::runtime_error(in.path().string() + ": its pressure factorisation " + what);
  };
  if (outer.size() != n + 1 || factor_fixed_p_.size() != n)
    throw bad("is not of its " + std::to_string(n) + " nodes");
  if (outer.front() != 0 || static_cast<std::size_t>(outer.back()) != inner.size() || inner.size() != values.size())
    throw bad("has column starts that do not match its entries");
  for (std::size_t j = 0; j < n; ++j)
    if (outer[j] > outer[j + 1]) throw bad("has column starts out of order");
  for (const std::int32_t i : inner)
    if (i < 0 || static_cast<std::size_t>(i) >= n) throw bad("names row " + std::to_string(i));
  const auto size = static_cast<Eigen::Index>(n);
  factor_matrix_ = Eigen::Map<const SparseMatrix>(size, size, static_cast<Eigen::Index>(values.size()), outer.data(),
                                                  inner.data(), values.data());
  pressure_solver_->analyze(factor_matrix_);
  pressure_solver_->factorize(factor_matrix_);
}

void PfemSimulation::restore(const RestartReader& in) {
  visit_state(*this, RestartLoad{in});
  const std::size_t n = nodes_.size();
  for (const std::size_t m : {nodes_.v.size(), nodes_.a.size(), nodes_.p.size(), nodes_.kind.size(),
                              nodes_.surface.size(), nodes_.wet.size(), wall_.size(), mesh_.in_mesh.size(),
                              mesh_.free_surface.size(), x_remeshed_.size()})
    if (m != n) throw std::runtime_error(in.path().string() + ": its node arrays differ in length");
  if (mesh_.surface_edge_mask.size() != mesh_.triangles.size())
    throw std::runtime_error(in.path().string() + ": its triangle arrays differ in length");
  for (const Triangle& t : mesh_.triangles)
    for (const std::int32_t i : t)
      if (i < 0 || static_cast<std::size_t>(i) >= n)
        throw std::runtime_error(in.path().string() + ": a triangle names node " + std::to_string(i) +
                                 " of " + std::to_string(n));
  around_ = node_triangles(mesh_.triangles, n);
  pressure_pattern_current_ = false;  // the next factorisation analyses the mesh's pattern again
  restore_factorisation(in);
}

}  // namespace tf::pfem
