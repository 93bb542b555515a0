#pragma once
// Density-diffusion policies for the delta-SPH continuity term (sph_terms.hpp: diffusion). Each
// gives psi'_ab, the density difference that diffuses, for a fluid pair with r = x_a - x_b; the
// term acts between fluid particles only. One interface, three choices (SphDiffusion):
//  - NoDiffusion: psi' = 0.
//  - Antuono et al. (2012): psi' = (rho_b - rho_a) - 1/2 (<grad rho>_a + <grad rho>_b) . (x_b - x_a)
//    with the renormalised gradients <grad rho>^L of set_renormalised_gradient (an extra
//    neighbour pass per step, compute_moment_corrections).
//  - Fourtakas et al. (2019): psi' = (rho_b - rho_a) - (rho^H_b - rho^H_a), the hydrostatic
//    difference rho^H_b - rho^H_a = rho0 g (y_a - y_b) / c0^2 for the linear equation of state.
// The default is Fourtakas: like Antuono it leaves the hydrostatic density field untouched (the
// plain Molteni-Colagrossi difference would diffuse it and pull fluid off the bed and the walls
// over long wave runs), but it needs no extra pass or 2x2 inversion per particle: the force loop
// stays a single neighbour sweep, which is what the speed target needs.
#include <cmath>
#include <cstddef>

namespace tf::sph {

struct NoDiffusion {
  static constexpr bool active = false;
  double psi(std::size_t, std::size_t, double, double, double, double) const { return 0.0; }
};

struct FourtakasDiffusion {
  static constexpr bool active = true;
  double hydro;  // rho0 g / c0^2
  double psi(std::size_t, std::size_t, double rho_a, double rho_b, double, double ry) const {
    return (rho_b - rho_a) - hydro * ry;
  }
};

struct AntuonoDiffusion {
  static constexpr bool active = true;
  const double* gx;  // renormalised density gradient per fluid particle
  const double* gy;
  double psi(std::size_t a, std::size_t b, double rho_a, double rho_b, double rx, double ry) const {
    return (rho_b - rho_a) + 0.5 * ((gx[a] + gx[b]) * rx + (gy[a] + gy[b]) * ry);
  }
};

// <grad rho>^L_a = L_a sum_b (rho_b - rho_a) grad_a W_ab V_b with the renormalisation matrix
// L_a = M_a^-1 (moment_matrix.hpp; Randles & Libersky 1996; Antuono et al. 2012), V_b = m_b / rho_b
// as evaluate_rates sets it, from M_a (mxx, mxy, myy) and the sum (bx, by); left zero where the
// matrix is near singular (isolated particles). The sums (compute_moment_corrections,
// moment_corrections.hpp) run over the fluid and the wall neighbours, the walls with their
// extrapolated densities (wall_pressure.hpp, set before): the dummy walls fill the kernel, so M_a
// stays well conditioned in thin water beside a wall. Over the fluid alone it did not: composite
// case A at dx 0.025 m went unstable 1.7 s in, at the shoreline on the wall
// (benchmarks/composite_beach).
inline void set_renormalised_gradient(double mxx, double mxy, double myy, double bx, double by, double& gx,
                                      double& gy) {
  const double det = mxx * myy - mxy * mxy;
  if (std::abs(det) < 1e-6 * (mxx * myy + 1e-300)) return;
  gx = (myy * bx - mxy * by) / det;
  gy = (mxx * by - mxy * bx) / det;
}

}  // namespace tf::sph
