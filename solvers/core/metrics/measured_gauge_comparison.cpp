#include "core/metrics/measured_gauge_comparison.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/metrics/error_norms.hpp"
#include "core/metrics/record_clipping.hpp"
#include "core/metrics/signal_extrema.hpp"

namespace tf {
namespace {

// Maximum and first crest of the run in the window.
void run_events(SampledSignal run, EventGaugeMetrics& m) {
  if (const auto top = signal_maximum(run, m.window)) {
    m.max_m = top->value;
    m.t_max_s = top->t;
  }
  if (const auto crest = first_crest_above_half_maximum(run, m.window)) {
    m.crest_m = crest->top.value;
    m.arrival_s = crest->top.t;
  }
}

}  // namespace

EventGaugeMetrics unreferenced_gauge(SampledSignal run, const std::string& gauge, double x, GaugeRole role) {
  EventGaugeMetrics m;
  m.gauge = gauge;
  m.x = x;
  m.role = role;
  if (run.t.empty()) return m;
  m.window = {run.t.front(), run.t.back()};
  run_events(run, m);
  return m;
}

EventGaugeMetrics compare_measured_gauge(SampledSignal run, SampledSignal lab, const std::string& gauge, double x) {
  if (run.t.size() != run.v.size() || lab.t.size() != lab.v.size())
    throw std::invalid_argument("compare_measured_gauge: t and v differ in length");
  EventGaugeMetrics m;
  m.gauge = gauge;
  m.x = x;
  m.role = GaugeRole::measured;
  if (run.t.empty() || lab.t.empty()) return m;
  m.window = {std::max(run.t.front(), lab.t.front()), std::min(run.t.back(), lab.t.back())};
  if (!(m.window.length() > 0)) return m;
  run_events(run, m);
  if (const auto top = signal_maximum(lab, m.window)) {
    m.max_ref_m = top->value;
    m.t_max_ref_s = top->t;
    if (const auto level = clipping_level(lab, m.window)) {
      m.max_ref_clipped = true;
      m.max_ref_m = *level;  // the plateau: a parabola through its edge would overshoot it
    }
    if (m.max_ref_m > 0) {
      if (!m.max_ref_clipped) m.max_error = (m.max_m - m.max_ref_m) / m.max_ref_m;
      const std::vector<double> on_run = resample_linear(lab, run.t);
      m.nrmse = normalised_rms_error(run.t, run.v, on_run, m.window, m.max_ref_m).value_or(EventGaugeMetrics::nan);
    }
  }
  if (const auto crest = first_crest_above_half_maximum(lab, m.window)) {
    m.arrival_ref_s = crest->top.t;
    m.arrival_error_s = m.arrival_s - m.arrival_ref_s;
    m.crest_ref_m = crest->top.value;
    if (m.max_ref_clipped && m.crest_ref_m >= m.max_ref_m)
      m.crest_ref_m = m.max_ref_m;  // on the plateau, as the maximum: a lower bound, no error
    else if (m.crest_ref_m > 0)
      m.crest_error = (m.crest_m - m.crest_ref_m) / m.crest_ref_m;
  }
  return m;
}

std::optional<RunupMetrics> compare_runup(SampledSignal wall, const std::string& gauge, double x, double measured_m) {
  if (wall.t.empty()) return std::nullopt;
  const auto top = signal_maximum(wall, {wall.t.front(), wall.t.back()});
  if (!top) return std::nullopt;
  RunupMetrics r;
  r.gauge = gauge;
  r.x = x;
  r.runup_m = top->value;
  r.t_runup_s = top->t;
  r.runup_ref_m = measured_m;
  r.runup_error = measured_m > 0 ? (top->value - measured_m) / measured_m : EventGaugeMetrics::nan;
  return r;
}

}  // namespace tf
