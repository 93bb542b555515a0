#pragma once
// What both solvers' solitary-wave validations share (issues 3 and 4): on a flat bottom, the
// crest between two gauges travels at sqrt(g (h + H)) within 2 % and keeps its height within 5 %.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "core/scene/scene.hpp"

namespace tf::validation {

struct Crest {
  double t, eta;
};

// The crest of a gauge series: the largest sample refined by a parabola through its neighbours.
inline Crest crest(const std::vector<double>& t, const std::vector<double>& eta) {
  const auto k = static_cast<std::size_t>(std::max_element(eta.begin(), eta.end()) - eta.begin());
  if (k == 0 || k + 1 >= eta.size()) return {t[k], eta[k]};
  const double a = eta[k - 1], b = eta[k], c = eta[k + 1];
  const double denom = a - 2 * b + c;
  const double s = denom != 0 ? 0.5 * (a - c) / denom : 0.0;  // offset in samples
  const double dt = s > 0 ? t[k + 1] - t[k] : t[k] - t[k - 1];
  return {t[k] + s * dt, b - 0.25 * (a - c) * s};
}

// t and the two gauges' series eta[0], eta[1] of a run of the scene (two gauges on the flat).
inline void expect_solitary_keeps_speed_and_height(const Scene& scene, const std::vector<double>& t,
                                                   const std::vector<std::vector<double>>& eta) {
  ASSERT_EQ(scene.gauges.size(), 2u);
  ASSERT_EQ(eta.size(), 2u);
  const double h = scene.flume.still_water_level - scene.flume.bed_y(0);
  const double distance = scene.gauges[1].x - scene.gauges[0].x;
  const Crest first = crest(t, eta[0]), second = crest(t, eta[1]);
  // H: the wave's own crest height (the mean of the two gauges), which sets its celerity.
  const double H = 0.5 * (first.eta + second.eta);
  const double speed = distance / (second.t - first.t);
  const double theory = std::sqrt(scene.fluid.gravity * (h + H));
  std::cout << "crest heights " << first.eta << " m at t = " << first.t << " s and " << second.eta << " m at t = "
            << second.t << " s over " << distance / h << " depths; crest speed " << speed << " m/s, sqrt(g (h + H)) "
            << theory << " m/s, error " << (speed / theory - 1) * 100 << " %; height change "
            << (second.eta / first.eta - 1) * 100 << " %\n";
  const double H_target = std::get<SolitaryPaddle>(scene.paddle).height;
  std::cout << "(with the paddle's target H = " << H_target << " m: sqrt(g (h + H)) = "
            << std::sqrt(scene.fluid.gravity * (h + H_target)) << " m/s)\n";
  EXPECT_NEAR(speed / theory, 1.0, 0.02);
  EXPECT_LT(std::abs(second.eta / first.eta - 1), 0.05);
}

}  // namespace tf::validation
