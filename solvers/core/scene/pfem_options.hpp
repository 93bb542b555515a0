#pragma once
// Numerics of the PFEM solver, read from a scene's [pfem] table. Every field has a documented
// default (benchmarks/README.md lists them); parse_pfem_options validates each value.
#include <string>

namespace tf {

class TomlTable;

enum class RemeshPolicy { every_step, on_quality };
enum class PfemLinearSolver { cholmod, eigen_cg };

struct PfemOptions {
  double alpha_shape = 1.25;          // keep triangles with circumradius < alpha * local spacing
  double bulk_modulus = 2.1e9;        // Pa, water
  double velocity_tolerance = 1e-5;   // ||dv|| / ||v|| to stop the step's iterations
  double pressure_tolerance = 1e-5;   // ||dp|| / ||p||
  int max_iterations = 7;
  double courant = 0.5;               // node displacement per step over local spacing
  double dt_max = 1e-3;               // s
  double dt_floor = 1e-7;             // s; a step that fails below this: unstable
  int stall_steps = 1000;             // > 0: unstable when this many steps together took under 1 %
                                      // of the steps allowed (stall_watch.hpp); 0: off
  double theta = 0.5;                 // the velocity's theta rule: 0.5 trapezoidal (second order,
                                      // Kratos), 1 backward Euler (damps waves), fic_terms.hpp
  RemeshPolicy remesh = RemeshPolicy::every_step;   // or on_quality: only when the mesh needs it
  double remesh_displacement = 0.25;  // on_quality: remesh once a node has moved this many
                                      // spacings since the last remesh
  PfemLinearSolver linear_solver = PfemLinearSolver::cholmod;  // the pressure system's solver
  double max_area_drift = 0.05;       // relative fluid-area change: above this, unstable
  int factorisation_reuse = 4;        // > 0: the pressure factorisation serves up to this many
                                      // later steps while the nodes are unchanged; 0: every step
  double contact_gap = 0;             // > 0: new triangles reach at most this many spacings
                                      // outside the previous mesh (alpha_filter.hpp); 0: off
  bool contact_gap_walls = true;      // the gap also where the water meets a wall (bed, end
                                      // walls, paddle, obstacles); false: where it meets itself
};

PfemOptions parse_pfem_options(TomlTable& table);

const char* to_string(RemeshPolicy r);
const char* to_string(PfemLinearSolver s);

}  // namespace tf
