#include "runner/metrics_files.hpp"

#include "core/output/atomic_file.hpp"

namespace tf {

std::string SceneSummary::reference_kind() const {
  if (reference) return kRegularKind;
  if (transient) return tf::reference_kind(*transient);
  return kNoReferenceKind;
}

void write_metrics_files(const SweepResults& results) {
  write_file_atomically(results.out_dir / "metrics.csv", metrics_csv(results));
  write_file_atomically(results.out_dir / "metrics.json", metrics_json(results).dump(1) + "\n");
}

}  // namespace tf
