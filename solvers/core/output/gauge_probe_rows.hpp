#pragma once
// The gauge and probe rows of a run, written when their schedules are due; shared by both
// solvers' drivers. Sim provides surface_elevation(x) and runup_elevation() (m above still
// water, scene.hpp's Gauge) and probe_pressure(probe) (Pa).
#include <vector>

#include "core/output/output_schedule.hpp"
#include "core/output/run_folder.hpp"
#include "core/scene/scene.hpp"

namespace tf {

template <class Sim>
void write_gauge_and_probe_rows(const Scene& scene, const Sim& sim, double t, Schedule& gauges,
                                Schedule& probes, RunFolder& folder) {
  std::vector<double> row;
  if (gauges.due(t)) {
    row.assign(1, t);
    for (const auto& g : scene.gauges) row.push_back(g.on_right_wall ? sim.runup_elevation() : sim.surface_elevation(g.x));
    folder.gauges().write_row(row);
  }
  if (probes.due(t)) {
    row.assign(1, t);
    for (const auto& p : scene.probes) row.push_back(sim.probe_pressure(p));
    folder.probes().write_row(row);
  }
}

}  // namespace tf
