#pragma once
// One gauge of a run against a laboratory record of the same gauge on the same clock (issue 6,
// composite beach; NTHMP practice), over the overlap of the run and the record:
//   maximum amplitude: the highest elevation of each, max_error = (run - lab) / lab; none
//                      where the record is clipped at its gauge's range (record_clipping.hpp):
//                      max_ref_clipped says so and max_ref_m is then a lower bound;
//   first crest:       the top of the first excursion above half the signal's own maximum
//                      (signal_extrema.hpp), each signal its own threshold, so that a wave
//                      smaller or larger than the lab's still has its first crest; arrival = the
//                      top's time, arrival_error_s = run - lab;
//   nrmse:             RMS(run - lab) / lab maximum, the lab record interpolated linearly onto
//                      the run's samples.
// And the run-up on a wall: the highest water on the wall above still water (the gauge on it).
#include <optional>
#include <string>

#include "core/metrics/event_gauge_metrics.hpp"

namespace tf {

EventGaugeMetrics compare_measured_gauge(SampledSignal run, SampledSignal lab, const std::string& gauge, double x);

// A gauge with no reference (role wall or none): over the whole run, its maximum and first crest.
EventGaugeMetrics unreferenced_gauge(SampledSignal run, const std::string& gauge, double x, GaugeRole role);

struct RunupMetrics {
  std::string gauge;
  double x = 0;                 // m
  double runup_m = 0;           // highest elevation above still water of the run
  double t_runup_s = 0;         // its time
  double runup_ref_m = 0;       // measured
  double runup_error = 0;       // (runup_m - runup_ref_m) / runup_ref_m
};
// nullopt when the gauge has no finite sample.
std::optional<RunupMetrics> compare_runup(SampledSignal wall, const std::string& gauge, double x, double measured_m);

}  // namespace tf
