// metrics.json (metrics_files.hpp): per run its counts, cost, drift, status, provenance and
// measures; per scene its reference and assumed values; the convergence entries.
#include <cmath>
#include <cstdio>
#include <thread>

#include "core/output/provenance.hpp"
#include "core/waves/breaking_class.hpp"
#include "runner/metrics_files.hpp"

namespace tf {
namespace {

using nlohmann::json;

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
  const double wall = e.manifest_number("wall_s");
  const double n = e.manifest_number("n_fluid") + e.manifest_number("n_wall");
  const double steps = e.manifest_number("steps");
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
            {"cpu_s", finite_or_null(e.manifest_number("cpu_s"))},
            {"threads", m.value("threads", json(nullptr))},
            {"peak_rss_mb", finite_or_null(e.manifest_number("peak_rss_mb"))},
            // particle (or node) updates per wall second, steps per wall second, simulated
            // seconds per wall second
            {"throughput", {{"points_steps_per_s", finite_or_null(n * steps / wall)},
                            {"steps_per_s", finite_or_null(steps / wall)},
                            {"sim_s_per_wall_s", finite_or_null(e.manifest_number("sim_time_s") / wall)}}},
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

}  // namespace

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

}  // namespace tf
