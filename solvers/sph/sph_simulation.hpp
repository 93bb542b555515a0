#pragma once
// One SPH run in memory: particles, neighbour grids, clock, and the step. Leapfrog in
// kick-drift-kick form, one rate evaluation per step (second order for the conservative part):
//   v^{n+1/2} = v^n + dt/2 a^n,  rho^{n+1/2} = rho^n + dt/2 (drho/dt)^n,  x^{n+1} = x^n + dt v^{n+1/2}
//   rates at n+1 from x^{n+1} and the predicted v, rho (v^n + dt a^n, rho^n + dt drho^n),
//   v^{n+1} = v^{n+1/2} + dt/2 a^{n+1},  rho^{n+1} = rho^{n+1/2} + dt/2 (drho/dt)^{n+1}.
// dt (paper eq. 9 plus a force criterion):
//   dt = min(CFL 2h / (c0 + |v|max), force_cfl sqrt(h / |a|max), 0.05 2h^2 / nu).
// With [sph] shifting = "lind" the drift adds the particle shift of particle_shifting.hpp, from
// the sums of the rate evaluation at x^n: x^{n+1} = x^n + dt v^{n+1/2} + delta r^n.
#include <memory>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/scene.hpp"
#include "sph/cell_grid.hpp"
#include "sph/kernel_correction.hpp"
#include "sph/particle_shifting.hpp"
#include "sph/particles.hpp"
#include "sph/rate_parameters.hpp"
#include "sph/sph_numerics.hpp"
#include "sph/stability_guard.hpp"

namespace tf {
class PaddleLaw;
class RestartReader;
class RestartWriter;
}

namespace tf::sph {

struct Diagnostics {
  double fluid_amount = 0;  // sum m / rho, m2 per metre of width
  double kinetic = 0;       // J per metre of width
  double potential = 0;     // sum m g y, J per metre of width
  double front_x = 0;       // largest fluid x + dx/2, m
  double max_speed = 0;     // m/s
};

class SphSimulation {
public:
  // paddle: the paddle's law, or null for a fixed left wall.
  SphSimulation(const Scene& scene, std::unique_ptr<PaddleLaw> paddle);
  ~SphSimulation();

  // Advances by one adaptive step, never past the scene's end time nor past t_stop (a step that
  // would pass it ends exactly on it: output samples fall on their uniform grid). Returns the
  // reason if a stability guard fired (the state is then the failed one).
  std::optional<std::string> step(double t_stop = std::numeric_limits<double>::infinity());

  double time() const { return t_; }  // scene clock
  double dt() const { return dt_; }   // of the last step
  double next_dt() const { return next_dt_; }  // the criteria's step size at time()
  long steps() const { return steps_; }
  bool finished() const { return t_ >= scene_.time.end - 1e-12; }

  const Scene& scene() const { return scene_; }
  const SphNumerics& numerics() const { return numerics_; }
  const FluidParticles& fluid() const { return fluid_; }
  const WallParticles& walls() const { return walls_; }
  double paddle_position() const;

  // Free-surface elevation above still water at x (gauges.cpp).
  double surface_elevation(double x) const;
  // Run-up on the right wall above still water (gauges.cpp): the highest fluid particle within
  // kRunupBandSpacings (1.5) dx of the wall plus dx/2 (the top of its lattice cell, where the
  // fluid fraction of a flat surface falls to 1/2); the bed's elevation at the wall when none is
  // there.
  double runup_elevation() const;
  // Pressure at a probe point on its face (probes.cpp), Pa.
  double probe_pressure(const PressureProbe& probe) const;
  Diagnostics diagnostics() const;

  // The state a restart file keeps (core/output/restart_file.hpp): particles, clock, paddle,
  // the last step's rates and the guard's reference; restore() reads it back into a simulation
  // made from the same scene, which then steps on as the saved one would (sph_restart.cpp).
  void save(RestartWriter& out) const;
  void restore(const RestartReader& in);
  // restore() for a branch (core/output/run_branch.hpp): the state of a run of the same flume
  // and dx, which goes on under this scene's options; the walls hold as this scene says ([sph]
  // wall_suction). Throws std::runtime_error naming the file when the state is not of this
  // scene's particles (spacing, smoothing length, sound speed, wall layers, particle counts,
  // fixed wall positions) or lacks what this scene's options need (particle shifting's sums).
  void branch_from(const RestartReader& in);

private:
  template <class Self, class Visit>
  static void visit_state(Self& self, Visit&& visit);
  void sort_particles();
  void evaluate_rates();
  double choose_dt() const;
  std::string where_unstable() const;  // the first offending particle, for the reason

  Scene scene_;
  std::unique_ptr<PaddleLaw> paddle_;
  SphNumerics numerics_;
  RateParameters rp_;
  ShiftingParameters shift_params_;
  StabilityGuard guard_;
  FluidParticles fluid_;
  WallParticles walls_;
  CellGrid fluid_grid_, wall_grid_;
  std::vector<std::uint32_t> order_;
  std::vector<double> scratch_, grad_x_, grad_y_;
  CorrectionMatrices correction_;  // [sph] kernel_correction
  ParticleShifts shifts_;
  RateExtremes extremes_;
  double t_ = 0, dt_ = 0, next_dt_ = 0;
  double paddle_x_ = 0, paddle_v_ = 0, paddle_a_ = 0;
  long steps_ = 0;
};

}  // namespace tf::sph
