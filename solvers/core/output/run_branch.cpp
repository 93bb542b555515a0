#include "core/output/run_branch.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include "core/output/run_folder.hpp"

namespace tf {
namespace {

// The parent's series `name`, still streamed as .part or finished, copied whole to `to` (a
// .part file): RunFolder's resuming constructor cuts it back to its rows at the restart (and
// says so when it is shorter).
void copy_series(const std::filesystem::path& parent, const std::string& name, const std::filesystem::path& to) {
  std::filesystem::path from = parent / (name + ".part");
  if (!std::filesystem::exists(from)) from = parent / name;
  std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
}

// The parent's scene file as its manifest names it (null without one).
nlohmann::json scene_of(const std::filesystem::path& parent) {
  std::ifstream in(parent / "manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
  return manifest.is_object() ? manifest.value("scene", nlohmann::json()) : nlohmann::json();
}

}  // namespace

nlohmann::json start_branch_folder(const std::filesystem::path& parent, const std::filesystem::path& dir,
                                   const RestartReader& restart) {
  const nlohmann::json& meta = restart.meta();
  std::error_code same_error;
  if (std::filesystem::equivalent(parent, dir, same_error))
    throw std::runtime_error("cannot branch " + parent.string() + " into itself: give another --out");
  nlohmann::json state;
  try {
    state = meta.at("folder");
    state["branched_from"] = {{"folder", std::filesystem::absolute(parent).string()},
                              {"scene", scene_of(parent)},
                              {"scene_sha256", meta.at("scene_sha256")},
                              {"commit", meta.at("commit")},
                              {"numerics", meta.at("numerics")},
                              {"time_s", meta.at("time_s")},
                              {"steps", meta.at("steps")},
                              {"cpu_s", state.at("cpu_s")}};
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(restart.path().string() + ": bad restart meta for a branch (" + e.what() + ")");
  }
  state.erase("snapshots");  // the branch's own start from here
  std::filesystem::create_directories(dir);
  std::filesystem::remove(restart_file_of(dir));  // of an earlier run in dir
  for (const std::string name : kSeriesCsvFiles) {
    std::filesystem::remove(dir / name);  // an earlier run's finished series
    copy_series(parent, name, dir / (name + ".part"));
  }
  return state;
}

}  // namespace tf
