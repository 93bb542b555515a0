#pragma once
// The terms of the weakly-compressible SPH equations, one small function per term, written for
// a pair (a, b) with r = x_a - x_b, r2 = |r|^2 and F = (1/r) dW/dr, so grad_a W_ab = r F.
// The loops that call them (fluid_rates.hpp, wall_pressure.hpp) own the neighbours and threads.
namespace tf::sph::terms {

// Linear equation of state (paper eq. 8): p = c0^2 (rho - rho0), background pressure 0.
inline double pressure(double rho, double rho0, double c0_sq) { return c0_sq * (rho - rho0); }
inline double density(double p, double rho0, double c0_sq) { return rho0 + p / c0_sq; }

// Continuity (paper eq. 4): drho_a/dt += rho_a V_b (v_a - v_b) . grad_a W_ab.
inline double continuity(double rho_a, double V_b, double v_dot_r, double F) {
  return rho_a * V_b * v_dot_r * F;
}

// Density diffusion (delta-SPH, Antuono et al. 2012, paper eq. 4):
//   drho_a/dt += delta h c0 psi_ab (r_ba . grad_a W) / |r|^2 V_b  with psi_ab = 2 psi'
//   = -2 delta h c0 psi' F V_b, where psi' = (rho_b - rho_a) minus what the policy subtracts
// (density_diffusion.hpp: the renormalised gradient for Antuono, the hydrostatic part for
// Fourtakas et al. 2019).
inline double diffusion(double two_delta_h_c0, double psi, double F, double V_b) {
  return -two_delta_h_c0 * psi * F * V_b;
}

// Symmetric pressure term (paper eq. 5): dv_a/dt += -(p_a + p_b) / rho_a V_b grad_a W_ab;
// returns the factor of r (inv_rho_a = 1 / rho_a, computed once per particle).
inline double pressure_force(double p_a, double p_b, double inv_rho_a, double V_b, double F) {
  return -(p_a + p_b) * inv_rho_a * V_b * F;
}

// The same term against a dummy wall particle, with the pair pressure floored at zero: a wall
// pushes fluid but never pulls it (WCSPH suction at a wall makes separating water cling to it,
// e.g. the film a collapsing column leaves on the end wall, until it is crushed into the wall).
// A holding wall ([sph] wall_suction) pulls a particle that touches it and does not close on it
// (holds = true, fluid_rates.hpp): the suction under a structure the water is drawn away from.
inline double wall_pressure_force(double p_a, double p_w, double inv_rho_a, double V_w, double F, bool holds) {
  const double sum = p_a + p_w;
  return -(sum > 0.0 || holds ? sum : 0.0) * inv_rho_a * V_w * F;
}

// Monaghan (1992) artificial viscosity, for approaching pairs only (v_ab . r_ab < 0):
//   Pi_ab = -alpha c0 mu_ab / rho_ab,  mu_ab = h v_ab . r_ab / (r^2 + eta^2),  eta^2 = 0.01 h^2
//   dv_a/dt += -m_b Pi_ab grad_a W_ab;  returns the factor of r.
inline double artificial_viscosity(double alpha_c0_h, double v_dot_r, double r2, double eta2,
                                   double rho_mean, double m_b, double F) {
  if (v_dot_r >= 0.0) return 0.0;
  const double Pi = -alpha_c0_h * v_dot_r / ((r2 + eta2) * rho_mean);
  return -m_b * Pi * F;
}

// Laminar viscosity (Morris, Fox, Zhu 1997): dv_a/dt += m_b (mu_a + mu_b) / (rho_a rho_b)
//   (r . grad_a W) / (r^2 + eta^2) v_ab;  returns the factor of v_ab.
inline double laminar_viscosity(double two_mu, double m_b, double rho_a, double rho_b, double r2,
                                double eta2, double F) {
  return two_mu * m_b / (rho_a * rho_b) * r2 * F / (r2 + eta2);
}

}  // namespace tf::sph::terms
