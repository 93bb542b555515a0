#include "core/output/run_folder.hpp"

#include <exception>
#include <stdexcept>

#include "core/output/atomic_file.hpp"
#include "core/output/provenance.hpp"
#include "core/scene/scene.hpp"

namespace tf {
namespace {

std::vector<std::string> time_and(const std::vector<std::string>& names) {
  std::vector<std::string> columns{"time_s"};
  columns.insert(columns.end(), names.begin(), names.end());
  return columns;
}

template <class T>
std::vector<std::string> names_of(const std::vector<T>& items) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(item.name);
  return names;
}

nlohmann::json scene_digest(const Scene& scene) {
  if (scene.file.empty()) return nullptr;  // a scene built in code has no file to hash
  return scene_sha256(scene);
}

}  // namespace

std::string scene_sha256(const Scene& scene) {
  return sha256_of_files(scene.source_files.empty() ? std::vector{scene.file} : scene.source_files);
}

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::running: return "running";
    case RunStatus::completed: return "completed";
    case RunStatus::unstable: return "unstable";
    case RunStatus::failed: return "failed";
  }
  return "?";
}

const std::vector<std::string>& series_columns() {
  static const std::vector<std::string> columns{"time_s",      "dt_s",      "fluid_amount",
                                                "kinetic_J",   "potential_J", "front_x_m",
                                                "max_speed_mps"};
  return columns;
}

RunFolder::RunFolder(std::filesystem::path dir, const Scene& scene, std::string solver,
                     nlohmann::json numerics, int threads)
    : RunFolder(std::move(dir), scene, std::move(solver), std::move(numerics), threads, nullptr) {}

RunFolder::RunFolder(std::filesystem::path dir, const Scene& scene, std::string solver,
                     nlohmann::json numerics, int threads, const nlohmann::json& resume)
    : RunFolder(std::move(dir), scene, std::move(solver), std::move(numerics), threads, &resume) {}

RunFolder::RunFolder(std::filesystem::path dir, const Scene& scene, std::string solver,
                     nlohmann::json numerics, int threads, const nlohmann::json* resume)
    : dir_(std::move(dir)),
      wall_start_(std::chrono::steady_clock::now()),
      cpu_start_s_(process_cpu_seconds()),
      time_start_s_(scene.time.start) {
  identity_ = run_identity(scene, solver, numerics);
  base_ = identity_;
  base_.update({
      {"scene", scene.file.string()},
      {"scene_name", scene.name},
      {"benchmark", scene.benchmark},
      {"time_start_s", scene.time.start},
      {"time_end_s", scene.time.end},
      {"threads", threads},
      {"host", host_name()},
      {"started_utc", utc_now_iso8601()},
      {"twinflume_version", TWINFLUME_VERSION},
  });
  std::filesystem::create_directories(dir_);
  const auto gauge_columns = time_and(names_of(scene.gauges));
  const auto probe_columns = time_and(names_of(scene.probes));
  try {
    std::uintmax_t gauges_bytes = 0, probes_bytes = 0, series_bytes = 0;  // a resumed series' length
    if (resume) {
      const nlohmann::json& r = *resume;
      try {
        base_["started_utc"] = r.at("started_utc");
        wall_before_s_ = r.at("wall_s").get<double>();
        cpu_before_s_ = r.at("cpu_s").get<double>();
        restarts_ = r.at("restarts").get<int>() + 1;
        gauges_bytes = r.at("gauges_bytes").get<std::uintmax_t>();
        probes_bytes = r.at("probes_bytes").get<std::uintmax_t>();
        series_bytes = r.at("series_bytes").get<std::uintmax_t>();
      } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error("cannot resume " + dir_.string() + ": bad restart state (" + e.what() + ")");
      }
      if (r.contains("branched_from")) base_["branched_from"] = r["branched_from"];
    } else {
      std::filesystem::remove(restart_path());  // of an earlier run in this folder
    }
    const auto open_series = [&](const char* name, std::vector<std::string> columns, std::uintmax_t bytes) {
      return resume ? std::make_unique<CsvSeriesWriter>(dir_ / name, std::move(columns), bytes)
                    : std::make_unique<CsvSeriesWriter>(dir_ / name, std::move(columns));
    };
    gauges_ = open_series(kGaugesCsv, gauge_columns, gauges_bytes);
    probes_ = open_series(kProbesCsv, probe_columns, probes_bytes);
    series_ = open_series(kSeriesCsv, series_columns(), series_bytes);
    snapshots_ = resume && resume->contains("snapshots")  // a branch has none of its parent's
                     ? std::make_unique<SnapshotWriter>(dir_ / "snapshots.h5", dir_ / "snapshots.xdmf", (*resume)["snapshots"])
                     : std::make_unique<SnapshotWriter>(dir_ / "snapshots.h5", dir_ / "snapshots.xdmf");
    write_manifest(manifest(RunStatus::running, "", 0, last_counters_));
  } catch (...) {
    abandon_outputs();  // no output of a run that never started may look complete
    throw;
  }
}

RunFolder::~RunFolder() {
  if (finished_) return;
  try {
    finish(RunStatus::failed, "run ended without a status",
           time_start_s_ + last_counters_.sim_time_s, last_counters_);
  } catch (...) {  // a destructor must not throw; whatever could be closed is closed
  }
}

void RunFolder::checkpoint(const RunCounters& counters) {
  if (finished_) throw std::logic_error("RunFolder::checkpoint after finish");
  const auto m = manifest(RunStatus::running, "", 0, counters);
  for (auto* csv : {gauges_.get(), probes_.get(), series_.get()}) csv->flush();
  write_manifest(m);
  last_counters_ = counters;
}

void RunFolder::suspend(const std::string& reason, const RunCounters& counters) {
  if (finished_) throw std::logic_error("RunFolder::suspend after finish");
  const auto m = manifest(RunStatus::running, reason, 0, counters);
  finished_ = true;
  abandon_outputs();
  write_manifest(m);
}

nlohmann::json RunFolder::restart_state() {
  nlohmann::json state = {{"gauges_bytes", gauges_->bytes_written()},
          {"probes_bytes", probes_->bytes_written()},
          {"series_bytes", series_->bytes_written()},
          {"snapshots", snapshots_->state()},
          {"started_utc", base_.at("started_utc")},
          {"wall_s", wall_so_far_s()},
          {"cpu_s", cpu_so_far_s()},
          {"restarts", restarts_}};
  if (base_.contains("branched_from")) state["branched_from"] = base_["branched_from"];
  return state;
}

double RunFolder::wall_so_far_s() const {
  return wall_before_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

double RunFolder::cpu_so_far_s() const { return cpu_before_s_ + process_cpu_seconds() - cpu_start_s_; }

nlohmann::json run_identity(const Scene& scene, const std::string& solver, const nlohmann::json& numerics) {
  return {{"solver", solver},
          {"scene_sha256", scene_digest(scene)},
          {"dx", scene.dx},
          {"commit", build_commit()},
          {"numerics", numerics}};
}

void RunFolder::finish(RunStatus status, const std::string& reason, double failure_time_s,
                       const RunCounters& counters) {
  if (finished_) throw std::logic_error("RunFolder::finish called twice");
  if (status == RunStatus::running)
    throw std::invalid_argument("RunFolder::finish needs a final status, not running");
  const auto final_manifest = [&] {
    auto m = manifest(status, reason, failure_time_s, counters);
    m["finished_utc"] = m["updated_utc"];
    return m;
  };
  auto m = final_manifest();  // checks counters.extra before anything is closed
  finished_ = true;

  std::exception_ptr error;
  const auto attempt = [&error](auto&& step) {
    try {
      step();
    } catch (...) {
      if (!error) error = std::current_exception();
    }
  };
  const bool complete_series = status != RunStatus::failed;
  for (auto* csv : {gauges_.get(), probes_.get(), series_.get()})
    attempt([&] { complete_series ? csv->close() : csv->close_incomplete(); });
  attempt([&] { snapshots_->close(); });
  attempt([&] { std::filesystem::remove(restart_path()); });
  m = final_manifest();  // wall, CPU and memory figures after the closing
  attempt([&] { write_manifest(m); });
  if (error) std::rethrow_exception(error);
}

nlohmann::json RunFolder::manifest(RunStatus status, const std::string& reason,
                                   double failure_time_s, const RunCounters& counters) const {
  if (!counters.extra.is_object())
    throw std::invalid_argument("RunCounters::extra must be a JSON object");
  const bool failed = status == RunStatus::unstable || status == RunStatus::failed;
  nlohmann::json m = base_;
  m["status"] = to_string(status);
  m["reason"] = reason;
  m["failure_time_s"] = failed ? nlohmann::json(failure_time_s) : nlohmann::json(nullptr);
  m["n_fluid"] = counters.n_fluid;
  m["n_wall"] = counters.n_wall;
  m["steps"] = counters.steps;
  m["sim_time_s"] = counters.sim_time_s;
  m["wall_s"] = wall_so_far_s();
  m["cpu_s"] = cpu_so_far_s();
  m["restarts"] = restarts_;
  m["peak_rss_mb"] = peak_rss_mb();
  m["updated_utc"] = utc_now_iso8601();
  m["finished_utc"] = nullptr;
  for (const auto& [key, value] : counters.extra.items()) {
    if (m.contains(key))
      throw std::invalid_argument("RunCounters::extra key '" + key + "' is a manifest key");
    m[key] = value;
  }
  return m;
}

void RunFolder::write_manifest(const nlohmann::json& m) const {
  write_file_atomically(dir_ / "manifest.json", m.dump(2) + "\n");
}

void RunFolder::abandon_outputs() noexcept {
  for (auto* csv : {gauges_.get(), probes_.get(), series_.get()}) {
    try {
      if (csv) csv->close_incomplete();
    } catch (...) {  // already on an error path
    }
  }
  if (snapshots_) snapshots_->close();
}

}  // namespace tf
