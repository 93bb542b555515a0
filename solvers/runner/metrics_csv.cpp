// metrics.csv (metrics_files.hpp): one row per run and gauge, and per run and probe.
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "runner/metrics_files.hpp"

namespace tf {
namespace {

std::string cell(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Counts (particles, steps) in full: %.6g would round 1234567 steps.
std::string count_cell(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

std::string cell(const std::string& s) {
  for (char c : s)
    if (c == ',' || c == '"' || c == '\n') {
      std::string q = "\"";
      for (char d : s) q += d == '"' ? std::string("\"\"") : std::string(1, d);
      return q + "\"";
    }
  return s;
}

// metrics.csv's columns (metrics_files.hpp) and a row of them; a column left unset is empty.
constexpr const char* kCsvColumns[] = {
    "scene", "solver", "dx", "gauge", "x_m", "status", "height_m", "height_ref_m", "height_error", "crest_m",
    "crest_stokes2_m", "phase_lag_s", "phase_error_T", "nrmse", "nrmse_stokes2", "peak_error", "window_start_s",
    "window_end_s", "waves", "wall_s", "cpu_s", "n_fluid", "n_wall", "steps", "threads",
    "reference_kind", "row_type", "role", "max_m", "t_max_s", "max_ref_m", "t_max_ref_s", "max_error",
    "max_ref_clipped", "arrival_s", "arrival_ref_s", "arrival_error_s", "crest_ref_m", "crest_error",
    "nrmse_third_order",
    "runup_m", "t_runup_s", "runup_ref_m", "runup_error", "crest_speed_mps", "crest_speed_ref_mps",
    "crest_speed_error", "p_max_pa", "t_p_max_s", "p_min_pa", "t_p_min_s", "impulse_pa_s", "impulse_start_s",
    "impulse_end_s"};

class CsvRow {
public:
  void set(const std::string& column, std::string value) {
    for (const char* c : kCsvColumns)
      if (column == c) {
        cells_[column] = std::move(value);
        return;
      }
    throw std::logic_error("metrics.csv has no column " + column);
  }
  std::string text() const {
    std::string line;
    for (const char* c : kCsvColumns) {
      if (c != kCsvColumns[0]) line += ",";
      const auto it = cells_.find(c);
      if (it != cells_.end()) line += it->second;
    }
    return line + "\n";
  }

private:
  std::map<std::string, std::string> cells_;
};

// The gauge cells that regular (GaugeMetrics) and transient (EventGaugeMetrics) rows share.
template <class Gauge>
void set_shared_gauge_cells(CsvRow& row, const Gauge& g) {
  row.set("height_m", cell(g.height_m));
  row.set("height_ref_m", cell(g.height_ref_m));
  row.set("height_error", cell(g.height_error));
  row.set("crest_m", cell(g.crest_m));
  row.set("nrmse", cell(g.nrmse));
  row.set("window_start_s", cell(g.window.start));
  row.set("window_end_s", cell(g.window.end));
}

}  // namespace

std::string metrics_csv(const SweepResults& results) {
  std::string csv;
  for (const char* c : kCsvColumns) csv += std::string(csv.empty() ? "" : ",") + c;
  csv += "\n";
  for (const auto& e : results.runs) {
    const auto& scene = results.scenes.at(e.run.scene).scene;
    // Run-level cells, on every row of the run.
    CsvRow run;
    run.set("scene", cell(e.run.scene));
    run.set("solver", e.run.solver);
    run.set("dx", cell(e.run.dx));
    run.set("status", e.status);
    run.set("wall_s", cell(e.manifest_number("wall_s")));
    run.set("cpu_s", cell(e.manifest_number("cpu_s")));
    for (const char* key : {"n_fluid", "n_wall", "steps", "threads"}) run.set(key, count_cell(e.manifest_number(key)));
    run.set("reference_kind", e.reference_kind);
    if (e.transient) {
      if (const auto& r = e.transient->runup) {
        run.set("runup_m", cell(r->runup_m));
        run.set("t_runup_s", cell(r->t_runup_s));
        run.set("runup_ref_m", cell(r->runup_ref_m));
        run.set("runup_error", cell(r->runup_error));
      }
      if (const auto& c = e.transient->crest_speed) {
        run.set("crest_speed_mps", cell(c->speed_mps));
        run.set("crest_speed_ref_mps", cell(c->speed_ref_mps));
        run.set("crest_speed_error", cell(c->speed_error));
      }
    }
    for (std::size_t i = 0; i < scene.gauges.size(); ++i) {
      CsvRow row = run;
      row.set("row_type", "gauge");
      row.set("gauge", cell(scene.gauges[i].name));
      row.set("x_m", cell(scene.gauges[i].x));
      if (i < e.gauges.size()) {
        const GaugeMetrics& g = e.gauges[i];
        set_shared_gauge_cells(row, g);
        row.set("crest_stokes2_m", cell(g.crest_stokes2_m));
        row.set("phase_lag_s", cell(g.phase_lag_s));
        row.set("phase_error_T", cell(g.phase_error_T));
        row.set("nrmse_stokes2", cell(g.nrmse_stokes2));
        row.set("peak_error", cell(g.peak_error));
        row.set("waves", std::to_string(g.waves));
      } else if (e.transient && i < e.transient->gauges.size()) {
        const EventGaugeMetrics& g = e.transient->gauges[i];
        row.set("role", to_string(g.role));
        set_shared_gauge_cells(row, g);
        row.set("max_m", cell(g.max_m));
        row.set("t_max_s", cell(g.t_max_s));
        row.set("max_ref_m", cell(g.max_ref_m));
        row.set("t_max_ref_s", cell(g.t_max_ref_s));
        row.set("max_error", cell(g.max_error));
        if (g.role == GaugeRole::measured) row.set("max_ref_clipped", g.max_ref_clipped ? "1" : "0");
        row.set("arrival_s", cell(g.arrival_s));
        row.set("arrival_ref_s", cell(g.arrival_ref_s));
        row.set("arrival_error_s", cell(g.arrival_error_s));
        row.set("crest_ref_m", cell(g.crest_ref_m));
        row.set("crest_error", cell(g.crest_error));
        row.set("nrmse_third_order", cell(g.nrmse_third_order));
      } else if (!e.transient) {
        row.set("waves", "0");  // no measures (unstable, unfinished, failed, or a scene without a reference)
      }
      csv += row.text();
    }
    // Probe rows where the kind measures probes, with or without numbers.
    const auto& summary = results.scenes.at(e.run.scene);
    if (!summary.transient || !measures_probes(*summary.transient)) continue;
    for (std::size_t p = 0; p < scene.probes.size(); ++p) {
      CsvRow row = run;
      row.set("row_type", "probe");
      row.set("gauge", cell(scene.probes[p].name));
      row.set("x_m", cell(scene.probes[p].point.x()));
      if (e.transient && p < e.transient->probes.size() && e.transient->probes[p].impact) {
        const PressureImpact& i = *e.transient->probes[p].impact;
        row.set("window_start_s", cell(i.event.start));
        row.set("window_end_s", cell(i.event.end));
        row.set("p_max_pa", cell(i.p_max_pa));
        row.set("t_p_max_s", cell(i.t_p_max_s));
        row.set("p_min_pa", cell(i.p_min_pa));
        row.set("t_p_min_s", cell(i.t_p_min_s));
        row.set("impulse_pa_s", cell(i.impulse_pa_s));
        row.set("impulse_start_s", cell(i.pulse.start));
        row.set("impulse_end_s", cell(i.pulse.end));
      }
      csv += row.text();
    }
  }
  return csv;
}

}  // namespace tf
