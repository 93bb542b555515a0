#pragma once
// The gauges' free-surface series of a validation run, recorded from either solver's simulation
// (anything with scene(), time() and surface_elevation(x)).
#include <vector>

namespace tf::validation {

struct GaugeSeries {
  std::vector<double> t;
  std::vector<std::vector<double>> eta;  // eta[gauge][sample]

  template <class Simulation>
  void record(const Simulation& sim) {
    const auto& gauges = sim.scene().gauges;
    eta.resize(gauges.size());
    t.push_back(sim.time());
    for (std::size_t k = 0; k < gauges.size(); ++k) eta[k].push_back(sim.surface_elevation(gauges[k].x));
  }
};

}  // namespace tf::validation
