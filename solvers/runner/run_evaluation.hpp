#pragma once
// The metrics of one run folder against its scene's reference: the manifest's counts, cost and
// provenance, the fluid-amount drift from series.csv, and for regular scenes every gauge's
// measures (gauge_comparison.hpp) and the height decay along the gauges; for transient scenes
// (composite beach, solitary, focused) the measures of transient_comparison.hpp. Only completed
// runs get gauge numbers; an unstable, unfinished or failed run is reported with its status and
// cost, never as a result.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/gauge_comparison.hpp"
#include "core/metrics/height_decay.hpp"
#include "core/metrics/transient_comparison.hpp"
#include "runner/sweep_plan.hpp"

namespace tf {

struct RunEvaluation {
  PlannedRun run;
  std::string status;     // the manifest's, "failed" when the run left no manifest, or "unfinished" (unmeasured_run)
  std::string reason;
  nlohmann::json manifest;  // as written by the run (empty object when none)
  std::string reference_kind = kNoReferenceKind;  // regular_theory, a transient kind, or none
  std::vector<GaugeMetrics> gauges;               // regular scenes
  std::optional<HeightDecay> decay;
  std::optional<TransientMetrics> transient;      // transient scenes
  double fluid_amount_drift = 0;  // (last - first) / first of series.csv's fluid_amount; NaN if unknown
  bool reused = false;            // kept from an earlier sweep by the resume rule

  // The manifest's number under key; NaN when it has none.
  double manifest_number(const char* key) const;
};

// regular / transient: the scene's reference, or null (no gauge measures then; at most one is
// given).
RunEvaluation evaluate_run(const PlannedRun& run, const Scene& scene, const RegularReference* regular,
                           const TransientReference* transient, bool reused);
// A regular reference or none.
RunEvaluation evaluate_run(const PlannedRun& run, const Scene& scene, const RegularReference* reference,
                           bool reused);

// A run that `sweep --measure-only` leaves unmeasured (why: the resume rule's verdict): status
// "unfinished" when its manifest still says running, a run going on, paused or killed before its
// end (it goes on with `twinflume run ... --resume`), with the manifest's counts and how far it
// had got when the manifest was last written; otherwise "failed". Never any gauge numbers.
RunEvaluation unmeasured_run(const PlannedRun& run, const std::string& why);

}  // namespace tf
