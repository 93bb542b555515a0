// The theta rule of the PFEM momentum step (fic_terms.hpp): exact for a constant acceleration
// at every theta, and free of numerical damping at theta = 1/2 (the trapezoidal rule), while
// backward Euler (theta = 1) damps an oscillation by about pi w dt / 2 per period.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "pfem/fic_terms.hpp"

namespace tf::pfem {
namespace {

// One free triangle with no pressure and no viscosity: the momentum step of node i is
// v_i = rhs_i / K_ii.
std::array<Vec2, 3> free_step(const MomentumHistory& n, const FluidConstants& f) {
  const P1Triangle e(Vec2(0, 0), Vec2(0.1, 0), Vec2(0, 0.1));
  LocalMatrix K;
  std::array<Vec2, 3> rhs;
  momentum_terms(e, n, {0.0, 0.0, 0.0}, f, K, rhs);
  std::array<Vec2, 3> v;
  for (int i = 0; i < 3; ++i) v[i] = rhs[i] / K[3 * i + i];
  return v;
}

TEST(ThetaRule, FreeFallIsExactForEveryTheta) {
  FluidConstants f;
  f.mu = 0;
  for (const double theta : {0.5, 0.75, 1.0}) {
    const Vec2 v0(0.3, -0.2);
    const MomentumHistory n{{v0, v0, v0}, {f.g, f.g, f.g}, 0.01, theta};
    const auto v = free_step(n, f);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR((v[i] - (v0 + 0.01 * f.g)).norm(), 0.0, 1e-12) << "theta " << theta;
      EXPECT_NEAR((theta_rule_acceleration(v[i], v0, f.g, 0.01, theta) - f.g).norm(), 0.0, 1e-9);
    }
  }
}

// x'' = -w^2 x stepped as the PFEM step does: v by the theta rule with the force at the new
// position, x = x_n + dt (v_n + v) / 2. Returns the amplitude after `periods` periods.
double oscillator_amplitude(double theta, double w, double dt, int periods) {
  double x = 1, v = 0, a = -w * w * x;
  const int steps = static_cast<int>(std::lround(periods * 2 * std::numbers::pi / w / dt));
  for (int s = 0; s < steps; ++s) {
    // v = v_n + dt ((1 - theta) a_n + theta a), a = -w^2 (x_n + dt (v_n + v) / 2): linear in v.
    const double c = theta * dt * w * w;
    const double v_new = (v + dt * (1 - theta) * a - c * (x + 0.5 * dt * v)) / (1 + 0.5 * c * dt);
    const double x_new = x + 0.5 * dt * (v + v_new);
    a = theta_rule_acceleration(Vec2(v_new, 0), Vec2(v, 0), Vec2(a, 0), dt, theta).x();
    x = x_new;
    v = v_new;
  }
  return std::hypot(x, v / w);
}

TEST(ThetaRule, TrapezoidalKeepsTheAmplitudeBackwardEulerDampsIt) {
  const double w = 2 * std::numbers::pi / 3.01, dt = 0.01;  // U15's period and dt_max
  EXPECT_NEAR(oscillator_amplitude(0.5, w, dt, 10), 1.0, 1e-6);
  const double damped = oscillator_amplitude(1.0, w, dt, 10);
  EXPECT_NEAR(1.0 - damped, 1.0 - std::exp(-10 * std::numbers::pi * w * dt / 2), 0.005);
}

}  // namespace
}  // namespace tf::pfem
