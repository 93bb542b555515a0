#pragma once
// Constants of the rate evaluation, fixed for a run (the scene's options turned into numbers).
namespace tf::sph {

struct RateParameters {
  double rho0 = 1000;
  double c0_sq = 0;
  double gravity = 9.81;
  double alpha_c0_h = 0;      // alpha c0 h of the artificial viscosity
  double eta2 = 0;            // 0.01 h^2, keeps 1/r^2 finite
  double two_delta_h_c0 = 0;  // 2 delta h c0 of the density diffusion
  double two_mu = 0;          // 2 mu of the laminar viscosity (fluid and no-slip walls)
  double wall_laminar = 0;    // 1 when the laminar term acts on walls (no slip), else 0
  double holding_sq = 0;      // (1.25 dx)^2 when a wall holds ([sph] wall_suction), else 0: a
                              // fluid particle this close to a holding wall particle touches it
};

// Largest fluid speed and acceleration of the last evaluation, for the time step.
struct RateExtremes {
  double max_speed = 0;
  double max_accel = 0;
};

}  // namespace tf::sph
