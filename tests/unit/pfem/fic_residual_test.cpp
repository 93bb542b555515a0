// The FIC stabilising term of the continuity (fic_terms.hpp) acts on the momentum residual
// grad p - rho (g - a): it vanishes for water at rest under hydrostatic pressure and for water
// accelerating uniformly under the matching pressure gradient, and only then.
#include <cmath>

#include <gtest/gtest.h>

#include "pfem/fic_terms.hpp"

namespace tf::pfem {
namespace {

// R of one triangle with a uniform velocity (div v = 0), p_n = p (no compressibility term),
// the pressure linear with gradient grad_p and every node's last acceleration a.
std::array<double, 3> residual(const Vec2& grad_p, const Vec2& a) {
  const FluidConstants f;
  const std::array<Vec2, 3> x{Vec2(0, 0), Vec2(0.1, 0), Vec2(0.02, 0.09)};
  const P1Triangle e(x[0], x[1], x[2]);
  std::array<double, 3> p;
  for (int k = 0; k < 3; ++k) p[k] = 5000 + grad_p.dot(x[k]);
  const std::array<Vec2, 3> v{Vec2(0.2, 0.1), Vec2(0.2, 0.1), Vec2(0.2, 0.1)};
  LocalMatrix J;
  std::array<double, 3> R;
  continuity_terms(e, 0.1, v, {a, a, a}, p, p, 0.01, f, J, R);
  return R;
}

TEST(FicResidual, VanishesForHydrostaticWaterAtRest) {
  const FluidConstants f;
  for (const double r : residual(f.rho * f.g, Vec2::Zero())) EXPECT_NEAR(r, 0.0, 1e-12);
}

TEST(FicResidual, VanishesForWaterAcceleratingUnderItsPressureGradient) {
  const FluidConstants f;
  const Vec2 a(1.5, -0.8);  // e.g. water in a wave's trough accelerating up and forward
  for (const double r : residual(f.rho * (f.g - a), a)) EXPECT_NEAR(r, 0.0, 1e-12);
  // The same pressure taken as if the water were at rest leaves a residual: the term then
  // acts on the wave's own acceleration (tau of order dt / rho), which damped the waves.
  double sum = 0;
  for (const double r : residual(f.rho * (f.g - a), Vec2::Zero())) sum += std::abs(r);
  EXPECT_GT(sum, 1e-4);  // tau about 1e-5, A grad N about 0.05, rho a about 1700
}

}  // namespace
}  // namespace tf::pfem
