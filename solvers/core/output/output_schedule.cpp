#include "core/output/output_schedule.hpp"

#include <algorithm>

namespace tf {

bool Schedule::due(double t) {
  if (t < next_ - 1e-9 * every_) return false;
  while (next_ <= t + 1e-9 * every_) next_ += every_;
  return true;
}

SnapshotSchedule::SnapshotSchedule(const OutputRates& o, double start, double end) {
  if (o.snapshot_interval_s > 0)
    for (double t = start; t <= end + 1e-9; t += o.snapshot_interval_s) times_.push_back(t);
  times_.insert(times_.end(), o.snapshot_times.begin(), o.snapshot_times.end());
  std::sort(times_.begin(), times_.end());
}

bool SnapshotSchedule::due(double t) {
  bool any = false;
  for (; k_ < times_.size() && times_[k_] <= t + 1e-9; ++k_) any = true;
  return any;
}

RunSchedules::RunSchedules(const Scene& scene)
    : gauges(scene.time.start, scene.output.gauge_hz),
      probes(scene.time.start, scene.output.probe_hz),
      series(scene.time.start, scene.output.series_hz),
      snapshots(scene.output, scene.time.start, scene.time.end) {}

void RunSchedules::pass(double t) {
  gauges.due(t);
  probes.due(t);
  series.due(t);
  snapshots.due(t);
}

}  // namespace tf
