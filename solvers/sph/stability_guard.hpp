#pragma once
// Stability guards: a run stops at once (status unstable) on the first of
//   - a NaN or Inf in the particle state,
//   - a fluid particle outside the flume (beyond its end walls or under its bed),
//   - a density outside rho0 (1 +- max_density_deviation),
//   - a time step below dt_floor,
//   - a drift of the fluid volume sum(m / rho) beyond max_mass_drift (relative to its start:
//     each particle's mass is exact in SPH, its density-implied volume is what drifts when
//     particles crowd into walls or the density field runs away).
// The integrator fills StepHealth in the loop that already visits every particle.
#include <cstddef>
#include <optional>
#include <string>

#include "core/scene/sph_options.hpp"
#include "sph/sph_numerics.hpp"

namespace tf::sph {

struct StepHealth {
  std::size_t non_finite = 0;
  std::size_t outside = 0;
  std::size_t density_out = 0;
  double worst_density_deviation = 0;  // largest |rho / rho0 - 1|
  double volume = 0;                   // sum m / rho, m2 per metre of width
};

class StabilityGuard {
public:
  StabilityGuard(const SphOptions& options, const SphNumerics& numerics)
      : options_(options), numerics_(numerics) {}
  void set_initial_volume(double v) { initial_volume_ = v; }
  double initial_volume() const { return initial_volume_; }
  // Inside the flume: between its end walls and above its bed's wall layers. The flume has no
  // lid: spray above the walls falls back and is not a failure (the neighbour grid clamps it
  // into its top row of cells).
  bool inside(double x, double y) const {
    return x >= numerics_.x_min && x <= numerics_.x_max && y >= numerics_.y_min;
  }
  // The reason to stop, or nothing.
  std::optional<std::string> verdict(const StepHealth& h, double dt) const;

private:
  SphOptions options_;
  SphNumerics numerics_;
  double initial_volume_ = 0;
};

}  // namespace tf::sph
