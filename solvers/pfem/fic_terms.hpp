#pragma once
// The element terms of the velocity-pressure scheme (Onate, Franci, Carbonell 2014, eqs. 10-11
// and Appendix A), for one linear triangle with lumped mass M_i = A / 3:
//
// momentum, pressure frozen at p_k (eq. 10, updated Lagrangian), in time the theta rule of
// the velocity, rho M (v - v_n) / dt = theta F(v, p) + (1 - theta) rho M a_n with F the forces
// and a_n the last step's acceleration (theta = 1/2: the trapezoidal rule, Kratos' K + 2 M / dt,
// second order and free of numerical damping; theta = 1: backward Euler, which damps a wave of
// frequency w by about pi w dt / 2 per period):
//   (rho M / (theta dt) + K) v = rho M v_n / (theta dt) + (1 - theta) / theta rho M a_n
//                                + M rho g + Q p_k,
//   and after the step a = ((v - v_n) / dt - (1 - theta) a_n) / theta;
//   K_ij = mu A grad N_i . grad N_j (the viscous term in its Laplacian form, valid for
//   div v = 0), (Q p)_i = integral of p div N_i = A pbar grad N_i;
//   on a contact edge (free surface meeting a wall) the gradient form, contact_edge_terms below;
//
// FIC-stabilised continuity (eq. 11, on the momentum residual):
//   R_i = M_i (p - p_n)_i / (K_bulk dt) + integral N_i div v
//         + tau integral grad N_i . (grad p - rho (g - a_n)) = 0,
//   integral N_i div v = (A / 3) div_e v, a_n the element's mean acceleration of the last step
//   (the inertia of the residual, lagged one step so the Jacobian stays as it is); the term
//   vanishes for still water and for water accelerating under its own pressure gradient;
//   tau = h^2 dt / (rho |u| dt h + rho h^2 + 8 mu dt), h the mean edge length, about dt / rho
//   for slow flow. Kratos drops the inertia, tau grad N . (grad p - rho g) (pfem.md), which in
//   a wave is -tau rho grad N . a, an error of first order in dt that damped the waves: U15 at
//   dx = 0.2 m lost 51, 32 and 23 % of its height by 40 m at dt = 0.02, 0.01 and 0.005 s, and
//   7 % with the inertia at 0.01 s (the flat-bottom solitary wave: -3.4 %, then +0.06 %);
//   on the free surface, the FIC boundary term below instead of p = 0 (p = 0 on the surface
//   nodes drops their continuity rows, and the standing wave then lost 4.6 % of its area in
//   2.6 s, the short U15 3.5 % in 15 s);
//
// each pressure update is the Newton step J dp = -R with the Jacobian of R through the
// lumped momentum step, v = v_n + ... + theta dt M_rho^-1 (f + Q p):
//   J = M / (K_bulk dt) + tau L + theta dt D M_rho^-1 D^T (+ the free-surface term's diagonal),
//   L_ij = A grad N_i . grad N_j, D = Q^T, the Schur complement (a two-ring stencil) assembled
//   per velocity node k: theta dt / (rho m_k) d_i . d_j, d_i = sum over triangles e holding i
//   and k of (A_e / 3) grad N_k.
// The viscous part of the momentum matrix (mu dt / (rho h^2), 1e-5 for water) is left out of
// J: it only slows the convergence by that much.
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "pfem/p1_triangle.hpp"
#include "pfem/sparse_pattern.hpp"

namespace tf::pfem {

struct FluidConstants {
  double rho = 1000, mu = 1e-3, bulk = 2.1e9;
  Vec2 g{0, -9.81};
};

inline double fic_tau(double h, double speed, double dt, const FluidConstants& f) {
  return h * h * dt / (f.rho * speed * dt * h + f.rho * h * h + 8.0 * f.mu * dt);
}

inline double laplacian(const P1Triangle& e, int i, int j) { return e.area * e.grad_N[i].dot(e.grad_N[j]); }

// The last step's velocity and acceleration of an element's nodes, and the theta rule's step.
struct MomentumHistory {
  std::array<Vec2, 3> v_n, a_n;
  double dt = 0, theta = 0.5;
};

// The acceleration the theta rule gives a node that moved from v_n to v in dt.
inline Vec2 theta_rule_acceleration(const Vec2& v, const Vec2& v_n, const Vec2& a_n, double dt, double theta) {
  return ((v - v_n) / dt - (1.0 - theta) * a_n) / theta;
}

// Momentum: local matrix and right-hand side (x and y columns).
inline void momentum_terms(const P1Triangle& e, const MomentumHistory& n, const std::array<double, 3>& p_k,
                           const FluidConstants& f, LocalMatrix& K, std::array<Vec2, 3>& rhs) {
  const double m = e.area / 3.0;
  const double inertia = f.rho * m / (n.theta * n.dt);
  const double pbar = (p_k[0] + p_k[1] + p_k[2]) / 3.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) K[3 * i + j] = f.mu * laplacian(e, i, j) + (i == j ? inertia : 0.0);
    rhs[i] = inertia * n.v_n[i] + (1.0 / n.theta - 1.0) * f.rho * m * n.a_n[i] + m * f.rho * f.g +
             e.area * pbar * e.grad_N[i];
  }
}

// Continuity: local element part of J (compressibility and tau L) and local residual R; returns
// the element's tau.
inline double continuity_terms(const P1Triangle& e, double h, const std::array<Vec2, 3>& v,
                               const std::array<Vec2, 3>& a_n, const std::array<double, 3>& p_k,
                               const std::array<double, 3>& p_n, double dt, const FluidConstants& f, LocalMatrix& J,
                               std::array<double, 3>& R) {
  const double m = e.area / 3.0;
  double div_v = 0;
  Vec2 grad_p = Vec2::Zero(), ubar = Vec2::Zero(), abar = Vec2::Zero();
  for (int j = 0; j < 3; ++j) {
    div_v += e.grad_N[j].dot(v[j]);
    grad_p += p_k[j] * e.grad_N[j];
    ubar += v[j] / 3.0;
    abar += a_n[j] / 3.0;
  }
  const double tau = fic_tau(h, ubar.norm(), dt, f);
  const Vec2 residual = grad_p - f.rho * (f.g - abar);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) J[3 * i + j] = tau * laplacian(e, i, j) + (i == j ? m / (f.bulk * dt) : 0.0);
    R[i] = m * (p_k[i] - p_n[i]) / (f.bulk * dt) + m * div_v + tau * e.area * e.grad_N[i].dot(residual);
  }
  return tau;
}

// FIC free-surface term of one element edge (i, j) on the free surface, k the element's third
// node (the boundary term M_b of the stabilised continuity, Onate, Franci, Carbonell 2014; Kratos
// scales it as tau 4 A / h^2): on the edge, of length l and height h_n = 1 / |grad N_k|, lumped to
// its fluid nodes,
//   J_ii += beta, R_i += beta p_i, beta = tau (2 / h_n) (l / 2):
// it pulls the surface pressure weakly to 0 while the surface nodes keep their continuity rows.
// The acceleration part of Kratos' boundary right-hand side, tau rho (l / 2) a_i . n, is left
// out: taken from the current iterate, it kept the iterations from converging (the standing wave
// needed 7 times more steps at 7.9 iterations each).
inline void free_surface_terms(const P1Triangle& e, int k, double tau, const std::array<Vec2, 3>& x,
                               const std::array<double, 3>& p_k, const std::array<std::uint8_t, 3>& fluid,
                               LocalMatrix& J, std::array<double, 3>& R) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const double beta = tau * 2.0 * e.grad_N[k].norm() * 0.5 * (x[i] - x[j]).norm();
  for (const int a : {i, j}) {
    if (!fluid[a]) continue;
    J[3 * a + a] += beta;
    R[a] += beta * p_k[a];
  }
}

// Contact edge (i, j) of an element, k its third node: a free-surface edge from a fluid node to
// the wall node where the water meets the wall, the chord over the unresolved wedge of water at
// a shoreline or a waterline. The divergence form integral of p div N_i has no boundary term,
// i.e. it takes the edge as traction-free, but the wall node's pressure is that of the water
// around it (rho g d at a beach node d below still water), so it pushed the fluid node out across
// the chord with (l / 6) (2 p_i + p_j) (a 1:50 beach at rest: the shoreline node reached 0.3 m/s
// in 0.5 s and the thin layer tore apart). On a contact edge the momentum takes the gradient
// form, continuous pressure across the chord:
//   rhs_a -= integral over the edge of N_a p n = (l / 6) (2 p_a + p_b) n,
// n the edge's outward normal; hydrostatic water is then at rest up to the shoreline. Only a
// surface facing up (n_y > 0) has water in the wedge under it: a void under the water at a
// corner (the paddle's foot) or the underside of a jet leaving a wall keeps the traction-free form.
inline void contact_edge_terms(const P1Triangle& e, int k, const std::array<Vec2, 3>& x,
                               const std::array<double, 3>& p_k, std::array<Vec2, 3>& rhs) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const Vec2 n = -e.grad_N[k].normalized();  // grad N_k points from the edge towards node k
  if (n.y() <= 0) return;
  const double l = (x[i] - x[j]).norm();
  rhs[i] -= l * (2.0 * p_k[i] + p_k[j]) / 6.0 * n;
  rhs[j] -= l * (p_k[i] + 2.0 * p_k[j]) / 6.0 * n;
}

// Schur-complement block of velocity node k (patch[0] == k, patch its pressure nodes, around
// the triangles holding k): out (patch.size()^2, row-major) = dt / (rho m_k) d_i . d_j, with
// dt = theta dt of the momentum step.
inline void schur_block(std::span<const std::int32_t> patch, std::span<const std::int32_t> around,
                        const std::vector<Triangle>& triangles, const std::vector<P1Triangle>& geo, double dt,
                        const FluidConstants& f, std::span<double> out, std::vector<Vec2>& d) {
  const std::int32_t k = patch[0];
  d.assign(patch.size(), Vec2::Zero());
  double m_k = 0;
  for (const auto e : around) {
    const Triangle& t = triangles[e];
    const int local_k = t[0] == k ? 0 : (t[1] == k ? 1 : 2);
    const Vec2 dk = geo[e].area / 3.0 * geo[e].grad_N[local_k];
    m_k += geo[e].area / 3.0;
    for (const auto i : t)
      d[std::find(patch.begin(), patch.end(), i) - patch.begin()] += dk;
  }
  const double scale = dt / (f.rho * m_k);
  const std::size_t m = patch.size();
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < m; ++b) out[a * m + b] = scale * d[a].dot(d[b]);
}

}  // namespace tf::pfem
