#include "runner/run_evaluation.hpp"

#include <cmath>
#include <fstream>
#include <limits>

#include "core/output/run_folder.hpp"
#include "core/reference/csv_reference.hpp"
#include "core/scene/scene.hpp"

namespace tf {
namespace {

nlohmann::json read_manifest(const std::filesystem::path& dir) {
  std::ifstream in(dir / "manifest.json");
  if (!in) return nlohmann::json::object();
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return nlohmann::json::object();
  }
}

double drift_of(const std::filesystem::path& series_csv) {
  const TextTable t = read_csv_table(series_csv);
  const auto& amount = t.column("fluid_amount");
  if (amount.empty() || amount.front() == 0) return std::numeric_limits<double>::quiet_NaN();
  return (amount.back() - amount.front()) / amount.front();
}

// The transient measures from gauges.csv (and probes.csv when the kind needs it).
TransientMetrics measure_transient(const std::filesystem::path& dir, const Scene& scene, const TransientReference& ref) {
  const TextTable gauges = read_csv_table(dir / kGaugesCsv);
  RunSeries series;
  series.gauge_t = gauges.column("time_s");
  for (const Gauge& g : scene.gauges) series.gauges.push_back(gauges.column(g.name));
  std::optional<TextTable> probes;
  if (measures_probes(ref) && !scene.probes.empty()) {
    probes = read_csv_table(dir / kProbesCsv);
    series.probe_t = probes->column("time_s");
    for (const PressureProbe& p : scene.probes) series.probes.push_back(probes->column(p.name));
  }
  return measure_transient_run(ref, scene, series);
}

}  // namespace

double RunEvaluation::manifest_number(const char* key) const {
  const auto it = manifest.find(key);
  return it != manifest.end() && it->is_number() ? it->get<double>() : std::nan("");
}

RunEvaluation evaluate_run(const PlannedRun& run, const Scene& scene, const RegularReference* regular,
                           const TransientReference* transient, bool reused) {
  RunEvaluation e;
  e.run = run;
  e.reused = reused;
  e.reference_kind = regular ? kRegularKind : transient ? reference_kind(*transient) : kNoReferenceKind;
  e.fluid_amount_drift = std::numeric_limits<double>::quiet_NaN();
  e.manifest = read_manifest(run.run_dir);
  e.status = e.manifest.value("status", std::string("failed"));
  e.reason = e.manifest.contains("status") ? e.manifest.value("reason", std::string())
                                           : std::string("the run left no manifest (see run.log)");
  if (e.status == "running") {
    e.status = "failed";
    e.reason = "the run ended while its manifest still said running";
  }
  if (e.status == "failed") return e;

  e.fluid_amount_drift = drift_of(run.run_dir / kSeriesCsv);
  if (e.status != "completed") return e;
  if (transient) {
    e.transient = measure_transient(run.run_dir, scene, *transient);
    return e;
  }
  if (regular == nullptr) return e;

  const TextTable gauges = read_csv_table(run.run_dir / kGaugesCsv);
  const auto& t = gauges.column("time_s");
  std::vector<double> x, heights;
  for (std::size_t g = 0; g < scene.gauges.size(); ++g) {
    const auto& eta = gauges.column(scene.gauges[g].name);
    e.gauges.push_back(compare_regular_gauge({t, eta}, *regular, g, scene.gauges[g].x));
    if (std::isfinite(e.gauges.back().height_m)) {
      x.push_back(scene.gauges[g].x);
      heights.push_back(e.gauges.back().height_m);
    }
  }
  e.decay = height_decay(x, heights);
  return e;
}

RunEvaluation evaluate_run(const PlannedRun& run, const Scene& scene, const RegularReference* reference,
                           bool reused) {
  return evaluate_run(run, scene, reference, nullptr, reused);
}

RunEvaluation unmeasured_run(const PlannedRun& run, const std::string& why) {
  RunEvaluation e;
  e.run = run;
  e.fluid_amount_drift = std::numeric_limits<double>::quiet_NaN();
  e.manifest = read_manifest(run.run_dir);
  const bool unfinished = e.manifest.value("status", std::string()) == "running";
  e.status = unfinished ? "unfinished" : "failed";
  e.reason = "not measured (--measure-only): " + why;
  if (unfinished)
    e.reason += "; its manifest, last written " + e.manifest.value("updated_utc", std::string("at an unknown time")) +
                ", still says running: the run is going on, or was paused or killed before its end";
  else
    e.manifest = nlohmann::json::object();
  return e;
}

}  // namespace tf
