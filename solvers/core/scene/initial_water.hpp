#pragma once
// The water a scene starts with, as both solvers lay it out: its free surface, and its area
// (what the run's point count scales with).
#include "core/scene/scene.hpp"

namespace tf {

// Initial free surface y_s(x): the still level plus the sloshing mode of Scene::initial_surface,
// y_s = still_water_level + a cos(mode pi x / L), L the flume's end.
double initial_surface_y(const Scene& scene, double x);

// Area between the bed and y_s over the water's span (0 < x < water_x_max), m2 per metre of
// width; obstacles are not taken out, so it bounds the fluid's area from above.
double initial_water_area(const Scene& scene);

}  // namespace tf
