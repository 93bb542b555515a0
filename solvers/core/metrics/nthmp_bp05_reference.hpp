#pragma once
// The reference of a composite-beach scene (NTHMP benchmark 5, Briggs et al. 1995; issue 6):
// the laboratory's records at G4..G10 and its run-up on the wall (run3abc.txt), on the lab clock
// the scene keeps, so no shift is fitted. A scene is such a scene when its paddle is the table
// law on the benchmark's fdbk3abc.txt; its column ("Case A", "Case B", "Case C") names the case.
// A scene gauge is compared with the record of the same name when it stands at that gauge's lab
// position (nthmp_bp05.hpp); the gauge named "wall" (kWallGauge) gives the run-up.
#include <optional>
#include <string>
#include <vector>

#include "core/reference/nthmp_bp05.hpp"
#include "core/scene/scene.hpp"

namespace tf {

struct Nthmp5Reference {
  nthmp_bp05::Case which = nthmp_bp05::Case::A;
  nthmp_bp05::GaugeRecord record;  // measured G4..G10 (case C's G4 corrected), lab clock
  // Per scene gauge: the index of its record in G4..G10, nullopt when it has none.
  std::vector<std::optional<std::size_t>> measured;
  std::optional<std::size_t> wall_gauge;  // the scene gauge on the right wall: its highest water is the run-up (run3abc.txt R)
  double runup_m = 0;                     // measured maximum run-up on the wall
  std::string method;
};

// nullopt unless the scene's paddle is the table law on nthmp_bp05::paddle_file(). Throws
// InputError when the column names no case or a data file is missing or malformed.
std::optional<Nthmp5Reference> nthmp_bp05_reference(const Scene& scene);

}  // namespace tf
