#include "runner/metrics_files.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>
#include <thread>

#include "core/metrics/convergence.hpp"
#include "core/output/atomic_file.hpp"
#include "core/output/provenance.hpp"
#include "core/waves/breaking_class.hpp"

namespace tf {
namespace {

using nlohmann::json;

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

double number(const json& m, const char* key) {
  const auto it = m.find(key);
  return it != m.end() && it->is_number() ? it->get<double>() : std::nan("");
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

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json gauge_json(const GaugeMetrics& g) {
  return {{"gauge", g.gauge},
          {"x_m", g.x},
          {"window_s", {g.window.start, g.window.end}},
          {"waves", g.waves},
          {"height_m", finite_or_null(g.height_m)},
          {"height_ref_m", g.height_ref_m},
          {"height_error", finite_or_null(g.height_error)},
          {"crest_m", finite_or_null(g.crest_m)},
          {"crest_linear_m", g.crest_linear_m},
          {"crest_stokes2_m", g.crest_stokes2_m},
          {"phase_lag_s", finite_or_null(g.phase_lag_s)},
          {"phase_error_T", finite_or_null(g.phase_error_T)},
          {"correlation", finite_or_null(g.correlation)},
          {"nrmse", finite_or_null(g.nrmse)},
          {"nrmse_stokes2", finite_or_null(g.nrmse_stokes2)},
          {"peak_error", finite_or_null(g.peak_error)},
          {"peak_lag_s", finite_or_null(g.peak_lag_s)}};
}

json window_json(Interval w) {
  return std::isfinite(w.start) && std::isfinite(w.end) ? json::array({w.start, w.end}) : json(nullptr);
}

json event_gauge_json(const EventGaugeMetrics& g) {
  return {{"gauge", g.gauge},
          {"x_m", g.x},
          {"role", to_string(g.role)},
          {"window_s", window_json(g.window)},
          {"max_m", finite_or_null(g.max_m)},
          {"t_max_s", finite_or_null(g.t_max_s)},
          {"max_ref_m", finite_or_null(g.max_ref_m)},
          {"t_max_ref_s", finite_or_null(g.t_max_ref_s)},
          {"max_error", finite_or_null(g.max_error)},
          {"max_ref_clipped", g.max_ref_clipped},
          {"crest_m", finite_or_null(g.crest_m)},
          {"arrival_s", finite_or_null(g.arrival_s)},
          {"arrival_ref_s", finite_or_null(g.arrival_ref_s)},
          {"arrival_error_s", finite_or_null(g.arrival_error_s)},
          {"crest_ref_m", finite_or_null(g.crest_ref_m)},
          {"crest_error", finite_or_null(g.crest_error)},
          {"height_m", finite_or_null(g.height_m)},
          {"height_ref_m", finite_or_null(g.height_ref_m)},
          {"height_error", finite_or_null(g.height_error)},
          {"nrmse", finite_or_null(g.nrmse)},
          {"nrmse_third_order", finite_or_null(g.nrmse_third_order)}};
}

json probe_json(const ProbeMetrics& p) {
  json j = {{"probe", p.probe}, {"point_m", {p.point.x(), p.point.y()}}, {"face", p.face},
            {"reached", p.impact.has_value()}, {"p_max_pa", nullptr}, {"t_p_max_s", nullptr},
            {"p_min_pa", nullptr}, {"t_p_min_s", nullptr}, {"impulse_pa_s", nullptr},
            {"event_window_s", nullptr}, {"impulse_window_s", nullptr}};
  if (const auto& i = p.impact) {
    j["p_max_pa"] = i->p_max_pa;
    j["t_p_max_s"] = i->t_p_max_s;
    j["p_min_pa"] = i->p_min_pa;
    j["t_p_min_s"] = i->t_p_min_s;
    j["impulse_pa_s"] = i->impulse_pa_s;
    j["event_window_s"] = window_json(i->event);
    j["impulse_window_s"] = window_json(i->pulse);
  }
  return j;
}

json runup_json(const std::optional<RunupMetrics>& r) {
  if (!r) return nullptr;
  return {{"gauge", r->gauge},          {"x_m", r->x},
          {"runup_m", r->runup_m},      {"t_runup_s", r->t_runup_s},
          {"runup_ref_m", r->runup_ref_m}, {"runup_error", finite_or_null(r->runup_error)}};
}

json crest_speed_json(const std::optional<CrestSpeed>& c) {
  if (!c) return nullptr;
  return {{"gauges", {c->gauge_a, c->gauge_b}},
          {"x_m", {c->x_a, c->x_b}},
          {"crest_times_s", {c->t_a, c->t_b}},
          {"speed_mps", c->speed_mps},
          {"speed_ref_mps", c->speed_ref_mps},
          {"speed_error", c->speed_error},
          {"speed_third_order_mps", c->speed_third_order_mps}};
}

json run_json(const RunEvaluation& e, const std::filesystem::path& out_dir) {
  const json& m = e.manifest;
  const double wall = number(m, "wall_s");
  const double n = number(m, "n_fluid") + number(m, "n_wall");
  const double steps = number(m, "steps");
  json provenance = json::object();
  for (const char* key : {"commit", "host", "started_utc", "updated_utc", "finished_utc", "twinflume_version",
                          "scene_sha256", "numerics", "threads", "branched_from"})
    if (m.contains(key)) provenance[key] = m[key];
  json r = {{"scene", e.run.scene},
            {"solver", e.run.solver},
            {"dx", e.run.dx},
            {"run_dir", std::filesystem::relative(e.run.run_dir, out_dir).string()},
            {"status", e.status},
            {"reason", e.reason},
            {"reused", e.reused},
            {"failure_time_s", m.value("failure_time_s", json(nullptr))},
            {"time_start_s", m.value("time_start_s", json(nullptr))},
            {"time_end_s", m.value("time_end_s", json(nullptr))},
            {"n_fluid", m.value("n_fluid", json(nullptr))},
            {"n_wall", m.value("n_wall", json(nullptr))},
            {"steps", m.value("steps", json(nullptr))},
            {"sim_time_s", m.value("sim_time_s", json(nullptr))},
            {"wall_s", finite_or_null(wall)},
            {"cpu_s", finite_or_null(number(m, "cpu_s"))},
            {"threads", m.value("threads", json(nullptr))},
            {"peak_rss_mb", finite_or_null(number(m, "peak_rss_mb"))},
            // particle (or node) updates per wall second, steps per wall second, simulated
            // seconds per wall second
            {"throughput", {{"points_steps_per_s", finite_or_null(n * steps / wall)},
                            {"steps_per_s", finite_or_null(steps / wall)},
                            {"sim_s_per_wall_s", finite_or_null(number(m, "sim_time_s") / wall)}}},
            {"fluid_amount_drift", finite_or_null(e.fluid_amount_drift)},
            {"provenance", provenance},
            {"reference_kind", e.reference_kind},
            {"gauges", json::array()},  // per gauge: regular (gauge_json) or transient (event_gauge_json) measures
            {"height_decay", nullptr},
            {"probes", json::array()},
            {"runup", nullptr},
            {"crest_speed", nullptr}};
  for (const auto& g : e.gauges) r["gauges"].push_back(gauge_json(g));
  if (const auto& t = e.transient) {
    for (const auto& g : t->gauges) r["gauges"].push_back(event_gauge_json(g));
    for (const auto& p : t->probes) r["probes"].push_back(probe_json(p));
    r["runup"] = runup_json(t->runup);
    r["crest_speed"] = crest_speed_json(t->crest_speed);
  }
  if (e.decay)
    r["height_decay"] = {{"decay", e.decay->decay},
                         {"first_to_last", e.decay->first_to_last},
                         {"slope_per_m", e.decay->slope_per_m},
                         {"span_m", e.decay->span_m}};
  return r;
}

// Each rising stretch of the bed: its slope and the Grilli et al. (1997) breaker class of the
// target solitary wave H at its toe depth (the shoaling or de-shoaling before the toe is not
// counted), keyed "x0-x1 m"; the depth at its top says whether the water ever gets shallow there.
json slope_breaking_json(const Scene& scene, double height) {
  json out = json::object();
  const auto& b = scene.flume.bathymetry;
  for (std::size_t k = 0; k + 1 < b.size(); ++k) {
    const double slope = (b[k + 1].y() - b[k].y()) / (b[k + 1].x() - b[k].x());
    const double toe_depth = scene.flume.still_water_level - b[k].y();
    if (slope <= 0 || toe_depth <= 0) continue;
    char key[64];
    std::snprintf(key, sizeof key, "x %g-%g m", b[k].x(), b[k + 1].x());
    out[key] = {{"slope", slope},
                {"toe_depth_m", toe_depth},
                {"top_depth_m", scene.flume.still_water_level - b[k + 1].y()},
                {"H_over_h_toe", height / toe_depth},
                {"grilli_S0", grilli_slope_parameter(slope, height / toe_depth)},
                {"breaking_class", to_string(grilli_breaker_type(slope, height / toe_depth))}};
  }
  return out;
}

// The reference's facts per kind, for the report.
json transient_reference_json(const TransientReference& ref, const Scene& scene) {
  json j = {{"kind", reference_kind(ref)}, {"method", reference_method(ref)}};
  if (const auto* lab = std::get_if<Nthmp5Reference>(&ref)) {
    j["case"] = std::string(1, nthmp_bp05::letter(lab->which));
    j["gauge_file"] = nthmp_bp05::gauge_file(lab->which);
    j["runup_file"] = nthmp_bp05::runup_file();
    j["runup_m"] = lab->runup_m;
    j["wall_gauge"] = lab->wall_gauge ? json(scene.gauges[*lab->wall_gauge].name) : json(nullptr);
    j["measured_gauges"] = json::array();
    for (std::size_t g = 0; g < scene.gauges.size(); ++g)
      if (lab->measured[g]) j["measured_gauges"].push_back(scene.gauges[g].name);
  } else if (const auto* sol = std::get_if<SolitaryReference>(&ref)) {
    j["height_m"] = sol->first_order.height;
    j["depth_m"] = sol->first_order.depth;
    j["K_per_m"] = sol->first_order.K;
    j["c_mps"] = sol->first_order.c;
    j["grimshaw_c_mps"] = sol->third_order.c;
    j["profile_level"] = kProfileLevel;
    j["profile_half_width_s"] = sol->profile_half_width_s;
    j["slopes"] = slope_breaking_json(scene, sol->first_order.height);
    j["theory_gauges"] = json::array();
    j["arrival_s"] = json::object();
    for (std::size_t g = 0; g < scene.gauges.size(); ++g)
      if (sol->theory[g]) {
        j["theory_gauges"].push_back(scene.gauges[g].name);
        j["arrival_s"][scene.gauges[g].name] = sol->arrival_s[g];
      }
  } else if (const auto* foc = std::get_if<FocusedReference>(&ref)) {
    j["crest_m"] = foc->crest_m;
    j["t_impact_s"] = finite_or_null(foc->t_impact_s);
    j["impact_obstacle"] = foc->impact_obstacle;
    j["event_half_width_s"] = foc->event_half_width_s;
    j["windows"] = json::array();
    for (std::size_t g = 0; g < scene.gauges.size(); ++g)
      j["windows"].push_back({{"gauge", scene.gauges[g].name}, {"window_s", window_json(foc->windows[g])}});
  }
  return j;
}

json scene_json(const SceneSummary& s) {
  json j = {{"name", s.scene.name},
            {"file", s.scene.file.string()},
            {"description", s.scene.description},
            {"assumed", s.scene.assumed},
            {"theory_csv", s.theory_csv.string()},
            {"reference_kind", s.reference_kind()},
            {"reference_csv", s.reference_csv.string()},
            {"gauges", json::array()},
            {"probes", json::array()},
            {"reference", nullptr},
            {"transient_reference", nullptr}};
  for (const auto& p : s.scene.probes)
    j["probes"].push_back({{"name", p.name}, {"point_m", {p.point.x(), p.point.y()}}, {"face", p.face}});
  if (s.transient) j["transient_reference"] = transient_reference_json(*s.transient, s.scene);
  for (const auto& g : s.scene.gauges) {
    json gauge = {{"name", g.name}, {"x_m", g.x}};
    if (g.on_right_wall) gauge["face"] = "right_wall";  // a run-up gauge: the highest water on the wall
    j["gauges"].push_back(gauge);
  }
  if (s.reference) {
    json windows = json::array();
    for (std::size_t g = 0; g < s.reference->windows.size(); ++g) {
      const auto& w = s.reference->windows[g];
      windows.push_back({{"gauge", s.scene.gauges[g].name},
                         {"window_s", {w.window.start, w.window.end}},
                         {"front_s", w.front_s},
                         {"return_s", w.return_s},
                         {"reflector", w.reflector},
                         {"reflector_x_m", w.reflector_x}});
    }
    j["reference"] = {{"period_s", s.reference->period},
                      {"height_m", s.reference->height},
                      {"stokes2_a2_m", s.reference->stokes2_a2},
                      {"linear_method", s.reference->linear.method},
                      {"stokes2_method", s.reference->stokes2.method},
                      {"windows", windows}};
  }
  return j;
}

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

std::string SceneSummary::reference_kind() const {
  if (reference) return kRegularKind;
  if (transient) return tf::reference_kind(*transient);
  return kNoReferenceKind;
}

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

std::string metrics_csv(const SweepResults& results) {
  std::string csv;
  for (const char* c : kCsvColumns) csv += std::string(csv.empty() ? "" : ",") + c;
  csv += "\n";
  for (const auto& e : results.runs) {
    const json& m = e.manifest;
    const auto& scene = results.scenes.at(e.run.scene).scene;
    // Run-level cells, on every row of the run.
    CsvRow run;
    run.set("scene", cell(e.run.scene));
    run.set("solver", e.run.solver);
    run.set("dx", cell(e.run.dx));
    run.set("status", e.status);
    run.set("wall_s", cell(number(m, "wall_s")));
    run.set("cpu_s", cell(number(m, "cpu_s")));
    for (const char* key : {"n_fluid", "n_wall", "steps", "threads"}) run.set(key, count_cell(number(m, key)));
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

json metrics_json(const SweepResults& results) {
  json j = {{"benchmark", results.benchmark},
            {"benchmark_dir", results.benchmark_dir.string()},
            {"resolution_set", results.resolution_set},
            {"jobs", results.jobs},
            {"threads_per_job", results.threads},
            {"sweep_wall_s", results.wall_s},
            {"generated_utc", utc_now_iso8601()},
            {"commit", build_commit()},
            {"host", host_name()},
            {"hardware_threads", std::thread::hardware_concurrency()},
            {"scenes", json::object()},
            {"runs", json::array()},
            {"convergence", convergence_json(results)}};
  for (const auto& [stem, s] : results.scenes) j["scenes"][stem] = scene_json(s);
  for (const auto& e : results.runs) j["runs"].push_back(run_json(e, results.out_dir));
  return j;
}

void write_metrics_files(const SweepResults& results) {
  write_file_atomically(results.out_dir / "metrics.csv", metrics_csv(results));
  write_file_atomically(results.out_dir / "metrics.json", metrics_json(results).dump(1) + "\n");
}

}  // namespace tf
