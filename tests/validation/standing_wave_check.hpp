#pragma once
// What both solvers' standing-wave validations share: the linear period of a closed tank's
// sloshing mode, w^2 = g k tanh(k h) with k = mode pi / L, the zero crossings of a gauge
// series by linear interpolation, and the check of every gauge's period within 2 % of it.
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/scene/scene.hpp"

namespace tf::validation {

inline double standing_wave_period(const Scene& scene) {
  const double L = scene.flume.x_end(), h = scene.flume.still_water_level - scene.flume.bed_y(0);
  const double k = scene.initial_surface.mode * std::numbers::pi / L;
  return 2 * std::numbers::pi / std::sqrt(scene.fluid.gravity * k * std::tanh(k * h));
}

inline std::vector<double> zero_crossings(const std::vector<double>& t, const std::vector<double>& v) {
  std::vector<double> out;
  for (std::size_t k = 1; k < v.size(); ++k)
    if ((v[k - 1] < 0) != (v[k] < 0)) out.push_back(t[k - 1] + (t[k] - t[k - 1]) * v[k - 1] / (v[k - 1] - v[k]));
  return out;
}

// t and every gauge's series eta[g] of a run of the scene.
inline void expect_standing_wave_period(const Scene& scene, const std::vector<double>& t,
                                        const std::vector<std::vector<double>>& eta) {
  const double period = standing_wave_period(scene);
  for (std::size_t g = 0; g < scene.gauges.size(); ++g) {
    const auto crossings = zero_crossings(t, eta[g]);
    ASSERT_GE(crossings.size(), 4u) << scene.gauges[g].name;
    const double measured = 2 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    std::cout << "gauge " << scene.gauges[g].name << ": period " << measured << " s over " << crossings.size() - 1
              << " half periods, linear theory " << period << " s, error " << (measured / period - 1) * 100 << " %\n";
    EXPECT_NEAR(measured / period, 1.0, 0.02) << scene.gauges[g].name;
  }
}

}  // namespace tf::validation
