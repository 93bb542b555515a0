#include "core/scene/pfem_options.hpp"

#include "core/scene/named_choice.hpp"

namespace tf {
namespace {
constexpr NameTable<RemeshPolicy, 2> kRemesh{{{RemeshPolicy::every_step, "every_step"},
                                              {RemeshPolicy::on_quality, "on_quality"}}};
constexpr NameTable<PfemLinearSolver, 2> kSolvers{{{PfemLinearSolver::cholmod, "cholmod"},
                                                   {PfemLinearSolver::eigen_cg, "eigen_cg"}}};
}  // namespace

PfemOptions parse_pfem_options(TomlTable& t) {
  PfemOptions o;
  o.alpha_shape = t.positive_or("alpha_shape", o.alpha_shape);
  if (o.alpha_shape < 1.0 || o.alpha_shape > 3.0)
    t.fail("alpha_shape", "expected an alpha-shape factor from 1.0 to 3.0");
  o.bulk_modulus = t.positive_or("bulk_modulus", o.bulk_modulus);
  o.velocity_tolerance = t.positive_or("velocity_tolerance", o.velocity_tolerance);
  o.pressure_tolerance = t.positive_or("pressure_tolerance", o.pressure_tolerance);
  o.max_iterations = static_cast<int>(t.integer_or("max_iterations", o.max_iterations, 1, 100));
  o.courant = t.positive_or("courant", o.courant);
  o.dt_max = t.positive_or("dt_max", o.dt_max);
  o.dt_floor = t.positive_or("dt_floor", o.dt_floor);
  if (o.dt_floor >= o.dt_max) t.fail("dt_floor", "expected a dt floor below dt_max");
  o.stall_steps = static_cast<int>(t.integer_or("stall_steps", o.stall_steps, 0, 1000000));
  o.theta = t.positive_or("theta", o.theta);
  if (o.theta < 0.5 || o.theta > 1.0)
    t.fail("theta", "expected a time-integration weight from 0.5 (trapezoidal) to 1 (backward Euler)");
  o.remesh = read_choice(t, "remesh", kRemesh, o.remesh);
  o.remesh_displacement = t.positive_or("remesh_displacement", o.remesh_displacement);
  if (o.remesh_displacement > 1.0)
    t.fail("remesh_displacement", "expected a fraction of the node spacing, above 0 and at most 1");
  o.linear_solver = read_choice(t, "linear_solver", kSolvers, o.linear_solver);
  o.max_area_drift = t.positive_or("max_area_drift", o.max_area_drift);
  o.factorisation_reuse = static_cast<int>(t.integer_or("factorisation_reuse", o.factorisation_reuse, 0, 100));
  o.contact_gap = t.non_negative_or("contact_gap", o.contact_gap);
  if (o.contact_gap > 1.0) t.fail("contact_gap", "expected a fraction of the node spacing from 0 (off) to 1");
  o.contact_gap_walls = t.flag_or("contact_gap_walls", o.contact_gap_walls);
  if (!o.contact_gap_walls && o.contact_gap == 0)
    t.fail("contact_gap_walls", "expected contact_gap > 0 beside it: without a gap it changes nothing");
  t.finish();
  return o;
}

const char* to_string(RemeshPolicy r) { return name_of(r, kRemesh); }
const char* to_string(PfemLinearSolver s) { return name_of(s, kSolvers); }

}  // namespace tf
