#pragma once
// One PFEM run in memory (issue 4; pfem.md). Each step:
//   1. remesh: node removal/insertion on the last mesh (node_regularisation.hpp), Delaunay
//      triangulation of all nodes, alpha-shape filter, boundary and free-surface detection;
//      every step (remesh = "every_step") or when the last mesh no longer fits the nodes
//      (remesh = "on_quality": mesh_fitness.hpp, or a node that regularisation would remove);
//   2. dt = min(dt_max, courant h / |v|max, time left);
//   3. iterate (at least twice, at most max_iterations): momentum for v with p frozen (the
//      theta rule in time, trapezoidal by default; a Jacobi step on the momentum matrix's
//      diagonal, which dominates it), node update x = x_n + dt/2 (v_n + v), a
//      Newton step of continuity for p (fic_terms.hpp), until
//      ||dv|| / ||v|| < velocity_tolerance and ||dp|| / ||p|| < pressure_tolerance (with floors
//      for water at rest: g dt and rho g h per node); the pressure matrix is factorised at the
//      first iteration and reused (modified Newton on the residuals), with factorisation_reuse
//      also by later steps while the nodes are unchanged; a step that does not converge
//      is undone and retried with dt / 2, down to dt_floor; the converged step stores each
//      node's acceleration for the next (isolated nodes: g; wall nodes: their law's);
//   4. stability guards: NaN, a node out of the flume, the fluid area off its initial value by
//      more than max_area_drift, a stall (the last stall_steps steps together under 1 % of the
//      steps allowed them: stall_watch.hpp).
// Wall nodes carry prescribed velocities (zero, or the paddle's); the free-surface nodes keep
// their continuity rows with the FIC free-surface term (fic_terms.hpp) pulling their pressure
// to 0; isolated nodes fly ballistically (v += g dt) with p = 0. The size field is
// uniform (h = dx).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/scene.hpp"
#include "pfem/alpha_filter.hpp"
#include "pfem/fic_terms.hpp"
#include "pfem/linear_solver.hpp"
#include "pfem/mesh_boundary.hpp"
#include "pfem/node_regularisation.hpp"
#include "pfem/nodes.hpp"
#include "pfem/sparse_pattern.hpp"
#include "pfem/stall_watch.hpp"

namespace tf {
class PaddleLaw;
class RestartReader;
class RestartWriter;
}

namespace tf::pfem {

struct Diagnostics {
  double fluid_area = 0;  // m2 per metre of width
  double kinetic = 0;     // J per metre of width (lumped mass rho A / 3 per node)
  double potential = 0;   // J per metre of width
  double front_x = 0;     // largest x of a meshed fluid node, m
  double max_speed = 0;   // of the fluid nodes, m/s
};

struct CostSplit {  // wall-clock seconds spent so far
  double remesh = 0, assembly = 0, solve = 0;
};

class PfemSimulation {
public:
  // paddle: the paddle's law, or null for a fixed left wall; threads: OpenMP threads of the
  // element loops.
  PfemSimulation(const Scene& scene, std::unique_ptr<PaddleLaw> paddle, int threads = 1);
  ~PfemSimulation();

  // Advances by one step, never past the scene's end. Returns the reason if a stability guard
  // fired (the state is then the failed one).
  std::optional<std::string> step();

  double time() const { return t_; }
  double dt() const { return dt_; }
  long steps() const { return steps_; }
  bool finished() const { return t_ >= scene_.time.end - 1e-12; }
  const Scene& scene() const { return scene_; }
  const NodeSet& nodes() const { return nodes_; }
  const FluidMesh& mesh() const { return mesh_; }
  double spacing() const { return h_; }

  int last_iterations() const { return last_iterations_; }
  long total_iterations() const { return total_iterations_; }
  long retries() const { return retries_; }
  long remeshes() const { return remeshes_; }  // including the initial mesh
  long factorisations() const { return factorisations_; }  // of the pressure system
  double last_remesh_area_change() const { return remesh_area_change_; }
  // Sum of every remesh's area change since the start (the rest of the drift is the steps').
  double total_remesh_area_change() const { return remesh_area_change_total_; }
  double initial_area() const { return area0_; }
  const CostSplit& cost() const { return cost_; }

  // Free-surface elevation above still water at x: the highest crossing of the vertical line
  // with a free-surface edge (the bed's elevation where the line meets none).
  double surface_elevation(double x) const;
  // Run-up on the right wall above still water: the highest fluid node of the mesh within
  // kRunupBandSpacings (1.5) h of the wall (a free-surface node: nodes move with the water); the
  // bed's elevation at the wall when none is there. Wall nodes do not count: one joins the mesh
  // up to a spacing above the water it touches.
  double runup_elevation() const;
  // Pressure at the probe point by linear interpolation in the triangle holding it (0 when no
  // triangle is within a spacing of it: dry).
  double probe_pressure(const PressureProbe& probe) const;
  Diagnostics diagnostics() const;

  // The state a restart file keeps (core/output/restart_file.hpp): nodes, mesh, clock, step
  // cap, stall window, counters and the matrix of the pressure factorisation still in reuse;
  // restore() reads it back into a simulation made from the same scene and factorises that
  // matrix again (pfem_restart.cpp), so a restart taken at any step gives the same run.
  void save(RestartWriter& out) const;
  void restore(const RestartReader& in);

private:
  template <class Self, class Visit>
  static void visit_state(Self& self, Visit&& visit);
  void restore_factorisation(const RestartReader& in);  // after the nodes
  void remesh();
  bool mesh_needs_rebuild() const;
  void prepare_pressure_system();  // patches_, pressure_pattern_ and its analysis, once per mesh
  bool iterate(double dt);  // true when converged
  void place_walls(double t, NodeSet& nodes) const;
  double allowed_dt() const;  // min(dt_max, courant h / |v|max, time left)
  double paddle_x() const;  // the paddle's position now, 0 without one
  // Behind the paddle (at paddle_at) or the flume's ends, under the bed or inside an obstacle.
  bool outside_water_domain(const Vec2& x, double paddle_at) const;
  std::optional<std::string> check_guards() const;

  Scene scene_;
  std::unique_ptr<PaddleLaw> paddle_;
  FluidConstants fluid_;
  AlphaRules alpha_;
  RegularisationRules regularisation_;
  double h_ = 0;
  NodeSet nodes_;
  std::vector<std::uint8_t> wall_;
  FluidMesh mesh_;
  SparsePattern pressure_pattern_;                 // continuity with the Schur blocks
  Cliques around_, patches_;                       // triangles of each node; free velocity nodes' patches
  bool pressure_pattern_current_ = false;          // patches_ and pressure_pattern_ are of mesh_
  int factor_age_ = -1;                            // steps since the pressure factorisation; -1: none
  SparseMatrix factor_matrix_;                     // the matrix it factorised (for restarts)
  std::vector<std::uint8_t> factor_fixed_p_;       // the fixed pressures it was built with
  double factor_dt_ = 0;                           // and its dt
  static constexpr int kStaleIterations = 6;       // iterations on an earlier step's factorisation
  std::unique_ptr<SpdSolver> pressure_solver_;
  double t_ = 0, dt_ = 0, dt_cap_ = 0, area0_ = 0, remesh_area_change_ = 0,
         remesh_area_change_total_ = 0;
  std::vector<Vec2> x_remeshed_;  // node positions at the last remesh
  StallWatch stall_;
  long steps_ = 0, total_iterations_ = 0, retries_ = 0, remeshes_ = 0, factorisations_ = 0;
  int last_iterations_ = 0;
  int threads_ = 1;
  CostSplit cost_;
};

}  // namespace tf::pfem
