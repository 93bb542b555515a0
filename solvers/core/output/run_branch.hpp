#pragma once
// A branch (`twinflume run --branch-from PARENT`): a run that goes on from another run's restart
// file under its own scene options, so that two treatments start from one shared state (the
// focused impact's last seconds with and without a remedy, say) and the seconds before are
// made once. The parent must be a run of the same solver and dx; the solver's restore checks the
// rest (the particle set must be this scene's). The branch's folder starts with the parent's
// gauge, probe and series rows up to the restart, so its series cover the whole scene; its
// snapshots start at the branch (those before stay in the parent's folder, whose HDF5 file may
// still be open for writing); its manifest gains `branched_from` (the parent's folder, scene,
// scene digest, commit and options, and the time, step and CPU seconds of the branch point),
// and its wall_s and cpu_s count the parent's part up to the branch.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/output/restart_file.hpp"

namespace tf {

// Starts `dir` as a branch of the run folder `parent` whose restart file is `restart` (its solver
// and dx checked by the caller, run_start.hpp): removes what an earlier run left in dir, copies
// the parent's CSV series into dir's .part files (the resuming constructor cuts them back to the
// restart), and returns the folder state for RunFolder's resuming constructor. Throws std::runtime_error naming the file and what is
// wrong (dir unchanged when dir is parent or the meta is bad).
nlohmann::json start_branch_folder(const std::filesystem::path& parent, const std::filesystem::path& dir,
                                   const RestartReader& restart);

}  // namespace tf
