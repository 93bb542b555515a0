#pragma once
// When a run writes its outputs: series at fixed rates on the scene clock, snapshots at interval
// multiples and at listed times. Shared by both solvers' drivers.
#include <cstddef>
#include <vector>

#include "core/scene/scene.hpp"

namespace tf {

// Fires when the scene clock reaches the next multiple of 1 / rate_hz after start.
class Schedule {
public:
  Schedule(double start, double rate_hz) : next_(start), every_(1.0 / rate_hz) {}
  bool due(double t);

private:
  double next_, every_;
};

// Fires once the clock has passed each snapshot time (interval multiples and listed times).
class SnapshotSchedule {
public:
  SnapshotSchedule(const OutputRates& rates, double start, double end);
  bool due(double t);

private:
  std::vector<double> times_;
  std::size_t k_ = 0;
};

// The four schedules of a run's outputs, on the scene's rates from its start.
struct RunSchedules {
  explicit RunSchedules(const Scene& scene);
  Schedule gauges, probes, series;
  SnapshotSchedule snapshots;
  // Marks the samples up to t as written: a resumed run wrote them before its restart.
  void pass(double t);
};

}  // namespace tf
