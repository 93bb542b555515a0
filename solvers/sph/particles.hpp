#pragma once
// Particle data as one array per field (structure of arrays). Fluid and wall particles are two
// sets, each sorted by cell on its own grid, so the force loop visits fluid-fluid and fluid-wall
// pairs in separate branch-free passes.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tf::sph {

struct FluidParticles {
  std::vector<double> x, y;      // position, m
  std::vector<double> vx, vy;    // velocity (predicted during the rate evaluation), m/s
  std::vector<double> rho;       // density, kg/m3
  std::vector<double> p;         // pressure from the equation of state, Pa
  std::vector<double> V;         // volume m / rho, m2 per metre of width
  std::vector<double> m;         // mass per unit width, kg/m
  std::vector<double> vhx, vhy;  // half-step velocity of the leapfrog
  std::vector<double> rhoh;      // half-step density of the leapfrog
  std::vector<double> ax, ay;    // acceleration, m/s2
  std::vector<double> drho;      // density rate, kg/m3/s

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Reorders the fields that carry state across a step (new index i takes old index order[i]);
  // p, V, ax, ay and drho are recomputed after every sort and are left as they are.
  void permute(const std::vector<std::uint32_t>& order, std::vector<double>& scratch);
};

enum class WallMotion : std::uint8_t { fixed, paddle };

struct WallParticles {
  std::vector<double> x, y;
  std::vector<double> m;          // rho0 dx^2
  std::vector<double> p, rho;     // extrapolated from the fluid (Adami et al. 2012)
  std::vector<double> V;          // m / rho
  std::vector<double> ux, uy;     // the wall's own (prescribed) velocity
  std::vector<double> vx, vy;     // velocity the fluid sees in the viscous terms: the wall's own
                                  // (free slip) or the no-slip extrapolation 2 u_w - v~ (Adami)
  std::vector<WallMotion> motion;
  std::vector<std::uint8_t> holds;  // 1: a wall of [sph] wall_suction (fluid_rates.hpp)

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  void permute(const std::vector<std::uint32_t>& order, std::vector<double>& scratch);
};

}  // namespace tf::sph
