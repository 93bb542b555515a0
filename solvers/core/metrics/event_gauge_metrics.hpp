#pragma once
// The measures of one gauge of a transient run (a solitary wave, the lab's solitary waves on the
// composite beach, a focused group): the highest water, the first crest, and the error against
// the gauge's reference where it has one. One layout for every transient reference kind, so that
// metrics.csv and metrics.json have one set of columns; a number a kind does not give is NaN.
#include <limits>
#include <string>

#include "core/metrics/sampled_signal.hpp"

namespace tf {

// What a gauge is measured against.
enum class GaugeRole {
  measured,  // a laboratory record (composite beach G4..G10)
  theory,    // solitary-wave theory at a constant-depth gauge
  linear,    // the linear focused-wave prediction, before breaking
  wall,      // the gauge on the wall: its maximum is the run-up
  none,      // no reference: the gauge compares the solvers with each other
};
const char* to_string(GaugeRole role);

struct EventGaugeMetrics {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::string gauge;
  double x = 0;  // m
  GaugeRole role = GaugeRole::none;
  Interval window{nan, nan};  // s, where the measures below are taken
  // Highest elevation of the run in the window and its time; the reference's; the signed error
  // (max_m - max_ref_m) / max_ref_m.
  double max_m = nan, t_max_s = nan;
  double max_ref_m = nan, t_max_ref_s = nan, max_error = nan;
  // A laboratory record held at its gauge's range at the top (record_clipping.hpp): max_ref_m is
  // a lower bound and max_error is NaN.
  bool max_ref_clipped = false;
  // The run's first crest (first excursion above half its own maximum, signal_extrema.hpp): its
  // top, and its arrival time (the top's time for lab gauges, the half-height midpoint for the
  // solitary theory gauges); the reference's arrival, and arrival_s - arrival_ref_s.
  double crest_m = nan;
  double arrival_s = nan, arrival_ref_s = nan, arrival_error_s = nan;
  // Lab gauges: the record's first crest by the same rule, and (crest_m - crest_ref_m) /
  // crest_ref_m. Near a wall a record's maximum can be the reflected wave's while the run's is
  // the incident one's; the first crests set incident against incident. No error where that
  // crest reaches the clipping level (a lower bound).
  double crest_ref_m = nan, crest_error = nan;
  // Wave height and its signed error: solitary, the crest above still water against the target
  // H; focused, the largest zero-up-crossing height in the window against the linear one's.
  double height_m = nan, height_ref_m = nan, height_error = nan;
  // RMS(run - reference) over the window / scale (the scale is stated per kind); for solitary
  // gauges nrmse is against the first-order (Boussinesq) profile, nrmse_third_order against
  // Grimshaw's.
  double nrmse = nan, nrmse_third_order = nan;
};

}  // namespace tf
