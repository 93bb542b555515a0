#include "core/output/numerics_json.hpp"

namespace tf {

nlohmann::json to_json(const SphOptions& o) {
  return {
      {"kernel", to_string(o.kernel)},
      {"h_over_dx", o.h_over_dx},
      {"alpha", o.alpha},
      {"laminar_viscosity", o.laminar_viscosity},
      {"diffusion", to_string(o.diffusion)},
      {"delta", o.delta},
      {"c0", o.c0 ? nlohmann::json(*o.c0) : nlohmann::json(nullptr)},
      {"cfl", o.cfl},
      {"force_cfl", o.force_cfl},
      {"wall", to_string(o.wall)},
      {"shifting", to_string(o.shifting)},
      {"shifting_coefficient", o.shifting_coefficient},
      {"wall_suction", o.wall_suction},
      {"kernel_correction", o.kernel_correction},
      {"max_density_deviation", o.max_density_deviation},
      {"dt_floor", o.dt_floor},
      {"max_mass_drift", o.max_mass_drift},
  };
}

nlohmann::json to_json(const PfemOptions& o) {
  return {
      {"alpha_shape", o.alpha_shape},
      {"bulk_modulus", o.bulk_modulus},
      {"velocity_tolerance", o.velocity_tolerance},
      {"pressure_tolerance", o.pressure_tolerance},
      {"max_iterations", o.max_iterations},
      {"courant", o.courant},
      {"dt_max", o.dt_max},
      {"dt_floor", o.dt_floor},
      {"stall_steps", o.stall_steps},
      {"theta", o.theta},
      {"remesh", to_string(o.remesh)},
      {"remesh_displacement", o.remesh_displacement},
      {"linear_solver", to_string(o.linear_solver)},
      {"max_area_drift", o.max_area_drift},
      {"factorisation_reuse", o.factorisation_reuse},
      {"contact_gap", o.contact_gap},
      {"contact_gap_walls", o.contact_gap_walls},
  };
}

}  // namespace tf
