#include "core/scene/run_size.hpp"

#include <unistd.h>

#include <cmath>
#include <sstream>

#include "core/scene/initial_water.hpp"
#include "core/scene/input_error.hpp"

namespace tf {
namespace {

double physical_memory_bytes() {
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace

double bytes_per_fluid_point(const std::string& solver) { return solver == "pfem" ? 3000.0 : 250.0; }

double estimated_fluid_points(const Scene& scene, double dx) { return initial_water_area(scene) / (dx * dx); }

void check_run_fits_memory(const Scene& scene, const std::string& solver, double dx,
                           const std::string& where) {
  const double memory = physical_memory_bytes(), per_point = bytes_per_fluid_point(solver);
  const double points = estimated_fluid_points(scene, dx);
  if (!(memory > 0) || points * per_point <= memory) return;
  std::ostringstream e;
  e.precision(3);
  e << "expected a dx whose " << solver << " run fits this machine's " << memory / 1e9
    << " GB of memory: dx = " << dx << " m makes about " << points
    << " fluid points (initial water area " << points * dx * dx << " m2 / dx^2), about "
    << points * per_point / 1e9 << " GB at " << static_cast<long>(per_point)
    << " bytes a point; dx >= " << std::sqrt(points * per_point / memory) * dx << " m fits";
  throw InputError(scene.file, 0, where, e.str());
}

}  // namespace tf
