#include "runner/resume_rule.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/output/restart_file.hpp"
#include "core/output/run_folder.hpp"

namespace tf {
namespace {

std::string text_of(const nlohmann::json& m, const char* key) {
  const auto it = m.find(key);
  return it != m.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// The scene clock of the run folder's restart file, or nothing when there is none or it is
// unreadable (the run is then made again).
std::optional<double> restart_time_of(const std::filesystem::path& run_dir) {
  if (!std::filesystem::exists(restart_file_of(run_dir))) return std::nullopt;
  try {
    const RestartReader restart(restart_file_of(run_dir));
    return restart.meta().at("time_s").get<double>();
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

bool numerics_match(const nlohmann::json& expected, const nlohmann::json& actual) {
  if (expected.is_null()) return true;
  if (expected.is_object()) {
    if (!actual.is_object()) return false;
    for (const auto& [key, value] : expected.items())
      if (!actual.contains(key) || !numerics_match(value, actual.at(key))) return false;
    return true;
  }
  if (expected.is_number() && actual.is_number())
    return expected.get<double>() == actual.get<double>();
  return expected == actual;
}

RunInspection inspect_run(const std::filesystem::path& run_dir, const RunInputs& expected, CodeRule code) {
  const auto manifest_file = run_dir / "manifest.json";
  if (!std::filesystem::exists(manifest_file)) return {RunVerdict::run, "not run yet"};
  nlohmann::json m;
  try {
    std::ifstream in(manifest_file);
    m = nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return {RunVerdict::run, "manifest.json unreadable"};
  }
  const std::string status = text_of(m, "status");
  const std::optional<double> restart_time = status == "running" ? restart_time_of(run_dir) : std::nullopt;
  if (status != "completed" && status != "unstable" && !restart_time)
    return {RunVerdict::run, "status " + (status.empty() ? std::string("missing") : status) +
                                 (status == "running" ? " (the run was killed) and no restart file" : "")};
  if (!restart_time)
    for (const char* csv : kSeriesCsvFiles)
      if (!std::filesystem::exists(run_dir / csv))
        return {RunVerdict::run, std::string(csv) + " missing (only its .part was written)"};
  if (text_of(m, "scene_sha256") != expected.scene_sha256) return {RunVerdict::run, "the scene file changed"};
  if (text_of(m, "solver") != expected.solver) return {RunVerdict::run, "another solver"};
  if (!m.contains("dx") || !m["dx"].is_number() ||
      std::abs(m["dx"].get<double>() - expected.dx) > 1e-12 * expected.dx)
    return {RunVerdict::run, "another dx"};
  if (code == CodeRule::same) {
    if (text_of(m, "commit") != expected.commit)
      return {RunVerdict::run, "made by commit " + text_of(m, "commit") + ", this is " + expected.commit};
    if (!numerics_match(expected.numerics, m.value("numerics", nlohmann::json())))
      return {RunVerdict::run, "the numerics changed"};
  }
  if (restart_time) {
    std::ostringstream why;
    if (code == CodeRule::any)  // nothing runs, and commit and numerics were not compared
      why << "killed or paused at its restart's t = " << *restart_time << " s, made by commit "
          << text_of(m, "commit");
    else
      why << "killed or paused, inputs unchanged: goes on from its restart at t = " << *restart_time << " s";
    return {RunVerdict::resume, why.str()};
  }
  if (code == CodeRule::any) return {RunVerdict::keep, status + ", made by commit " + text_of(m, "commit")};
  return {RunVerdict::keep, status + ", inputs unchanged"};
}

}  // namespace tf
