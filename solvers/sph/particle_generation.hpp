#pragma once
// Initial particles on one lattice of spacings dx and dy (points at (i + 1/2) dx from the
// paddle's face at the start, x = paddle_x0, and (j + 1/2) dy from the bed at x = 0, dy the
// spacing nearest dx that fills the still depth there with whole rows), so fluid and dummy wall particles interlock without gaps or overlaps:
// - fluid: below the still level (plus the initial sloshing mode, if any), above the bed, behind
//   water_x_max, outside the obstacles (each lattice point is fluid or solid by its side of the
//   surface, so no gap opens along a slope); hydrostatic density rho = rho0 + rho0 g (eta_s(x) - y) / c0^2 and mass rho dx dy;
// - dummy walls: every lattice point inside a solid within wall_layers dx of its surface: bed
//   (extended past both ends), right wall, obstacles, and the paddle (moving with its law,
//   or fixed when the paddle law is "fixed").
#include "sph/particles.hpp"
#include "sph/sph_numerics.hpp"

namespace tf {
struct Scene;
}

namespace tf::sph {

struct InitialParticles {
  FluidParticles fluid;
  WallParticles walls;
};

// paddle_x0: the paddle's position at the start (0 for a fixed wall; the measured trajectory of
// the composite beach starts at -0.145 m, and the water must start there too).
InitialParticles generate_particles(const Scene& scene, const SphNumerics& numerics,
                                    bool paddle_moves, double paddle_x0 = 0.0);

}  // namespace tf::sph
