#pragma once
// Kernel gradient correction of the pressure term ([sph] kernel_correction; Bonet & Lok 1999;
// for water waves, Schulze et al. 2025, arXiv:2511.10064): between fluid particles the pressure
// term takes the corrected gradient 1/2 (L_a + L_b) grad_a W_ab in place of grad_a W_ab, with
//   L_a = M_a^-1,  M_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab,
// which makes the gradient of any linear field exact on a disordered particle set; the pair term
// stays antisymmetric, so momentum is still conserved. Plain SPH's zeroth-order error there
// damps waves whatever dx at fixed h/dx (Colagrossi et al. 2013, Phys. Rev. E 87, 023302).
// L'_a = I (the plain gradient) where
//  - a wall particle lies within the support (the dummy layers along a sloping bed made the
//    shoreline's thin wedge of water blow up with the correction), and
//  - the support is truncated: blended by the smallest eigenvalue lambda of M_a (about 1 inside
//    the fluid, 0.83 and more with 0.2 dx of disorder, 0.84 on the second row of a lattice and
//    0.50 on its top row, Wendland C2 with h = 1.5 dx):
//      L'_a = I + w (L_a - I),  w = clamp((lambda - 0.55) / 0.25, 0, 1),
//    so the top row keeps the plain gradient and L' never scales a gradient by more than 1/0.55.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace tf::sph {

// The blended L'_a of every fluid particle, a symmetric 2x2 matrix.
struct CorrectionMatrices {
  std::vector<double> xx, xy, yy;
};

// Sets L'_a from the particle's moment matrix M_a (mxx, mxy, myy; moment_matrix.hpp, summed over
// the fluid and the walls): the plain gradient (I, as L.assign leaves it) with wall_near, else
// the blend above. The pass that sums M_a is compute_moment_corrections (moment_corrections.hpp).
inline void set_correction(CorrectionMatrices& L, std::size_t a, double mxx, double mxy, double myy, bool wall_near) {
  if (wall_near) return;
  const double lambda = 0.5 * (mxx + myy) - std::hypot(0.5 * (mxx - myy), mxy);
  const double weight = std::clamp((lambda - 0.55) / 0.25, 0.0, 1.0);
  if (weight == 0.0) return;
  const double det = mxx * myy - mxy * mxy;
  L.xx[a] = 1.0 + weight * (myy / det - 1.0);
  L.xy[a] = weight * (-mxy / det);
  L.yy[a] = 1.0 + weight * (mxx / det - 1.0);
}

}  // namespace tf::sph
