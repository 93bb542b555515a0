// The convergence entries of metrics.json (metrics_files.hpp, convergence_json).
#include <cmath>
#include <functional>
#include <map>

#include "core/metrics/convergence.hpp"
#include "runner/metrics_files.hpp"

namespace tf {
namespace {

using nlohmann::json;

// One convergence measure of a completed run; NaN when it has none.
using Measure = std::function<double(const RunEvaluation&)>;

double mean_abs(const RunEvaluation& e, double GaugeMetrics::*field) {
  double sum = 0;
  for (const auto& g : e.gauges) sum += std::abs(g.*field);
  return e.gauges.empty() ? std::nan("") : sum / static_cast<double>(e.gauges.size());
}

// Mean |field| over the transient gauges where it is finite; NaN when there is none.
double mean_abs_finite(const RunEvaluation& e, double EventGaugeMetrics::*field) {
  double sum = 0;
  int n = 0;
  if (e.transient)
    for (const auto& g : e.transient->gauges)
      if (std::isfinite(g.*field)) {
        sum += std::abs(g.*field);
        ++n;
      }
  return n == 0 ? std::nan("") : sum / n;
}

struct ConvergenceMeasure {
  std::string name;
  Measure measure;
  bool always;  // listed for every group (regular); else only where some run has a value
};

json convergence_entry(const std::string& scene, const std::string& solver, const std::string& name,
                       const std::vector<double>& dx, const std::vector<double>& err) {
  json c = {{"scene", scene}, {"solver", solver}, {"measure", name}, {"dx", dx},
            {"error", err}, {"order_least_squares", nullptr}, {"constant", nullptr},
            {"pairwise", json::array()}};
  if (dx.size() >= 2) {
    const ObservedOrder o = observed_order(dx, err);
    if (o.least_squares) {
      c["order_least_squares"] = *o.least_squares;
      c["constant"] = *o.constant;
    }
    for (const auto& p : o.pairwise)
      c["pairwise"].push_back({{"dx_coarse", p.dx_coarse}, {"dx_fine", p.dx_fine}, {"order", p.order}});
  }
  return c;
}

}  // namespace

json convergence_json(const SweepResults& results) {
  const std::vector<ConvergenceMeasure> regular{
      {"height_error_mean_abs", [](const RunEvaluation& e) { return mean_abs(e, &GaugeMetrics::height_error); }, true},
      {"nrmse_mean", [](const RunEvaluation& e) { return mean_abs(e, &GaugeMetrics::nrmse); }, true},
      {"phase_error_T_farthest_abs",
       [](const RunEvaluation& e) { return e.gauges.empty() ? std::nan("") : std::abs(e.gauges.back().phase_error_T); },
       true},
  };
  const std::vector<ConvergenceMeasure> transient{
      {"max_error_mean_abs", [](const RunEvaluation& e) { return mean_abs_finite(e, &EventGaugeMetrics::max_error); }, false},
      {"height_error_mean_abs",
       [](const RunEvaluation& e) { return mean_abs_finite(e, &EventGaugeMetrics::height_error); }, false},
      {"nrmse_mean", [](const RunEvaluation& e) { return mean_abs_finite(e, &EventGaugeMetrics::nrmse); }, false},
      {"runup_error_abs",
       [](const RunEvaluation& e) {
         return e.transient && e.transient->runup ? std::abs(e.transient->runup->runup_error) : std::nan("");
       },
       false},
      {"crest_speed_error_abs",
       [](const RunEvaluation& e) {
         return e.transient && e.transient->crest_speed ? std::abs(e.transient->crest_speed->speed_error) : std::nan("");
       },
       false},
  };
  json out = json::array();
  std::map<std::pair<std::string, std::string>, std::vector<const RunEvaluation*>> groups;
  for (const auto& e : results.runs)
    if (e.status == "completed" && (!e.gauges.empty() || e.transient)) groups[{e.run.scene, e.run.solver}].push_back(&e);
  for (const auto& [key, runs] : groups)
    for (const auto& m : runs.front()->transient ? transient : regular) {
      std::vector<double> dx, err;
      bool any = false;
      for (const auto* e : runs) {
        const double v = m.measure(*e);
        any = any || std::isfinite(v);
        if (std::isfinite(v) && v > 0) {
          dx.push_back(e->run.dx);
          err.push_back(v);
        }
      }
      if (m.always || any) out.push_back(convergence_entry(key.first, key.second, m.name, dx, err));
    }
  return out;
}

}  // namespace tf
