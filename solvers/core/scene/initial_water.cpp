#include "core/scene/initial_water.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tf {

double initial_surface_y(const Scene& scene, double x) {
  const InitialSurface& s = scene.initial_surface;
  const double length = scene.flume.x_end();
  return scene.flume.still_water_level + s.amplitude * std::cos(s.mode * std::numbers::pi * x / length);
}

double initial_water_area(const Scene& scene) {
  const Flume& f = scene.flume;
  const double x0 = std::max(0.0, f.x_begin()), x1 = std::min(f.water_x_max, f.x_end());
  constexpr int kSegments = 20000;  // midpoint rule: the bed is piecewise linear, y_s smooth
  const double step = (x1 - x0) / kSegments;
  double area = 0;
  for (int i = 0; i < kSegments; ++i) {
    const double x = x0 + (i + 0.5) * step;
    area += std::max(0.0, initial_surface_y(scene, x) - f.bed_y(x)) * step;
  }
  return area;
}

}  // namespace tf
