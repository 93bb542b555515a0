#include "core/metrics/nthmp_bp05_reference.hpp"

#include <cmath>

#include "core/reference/reference_data.hpp"
#include "core/scene/format_number.hpp"
#include "core/scene/input_error.hpp"

namespace tf {
namespace {

namespace bp = nthmp_bp05;

std::filesystem::path data_file(const Scene& scene, const std::string& relative) {
  const auto path = find_reference_file(relative);
  if (!path) throw InputError(scene.file, 0, "paddle.reference_file", missing_reference_message(relative));
  return *path;
}

// Lab positions are given to the centimetre; a scene gauge within a micrometre of one stands there.
constexpr double kSamePosition = 1e-6;

}  // namespace

std::optional<Nthmp5Reference> nthmp_bp05_reference(const Scene& scene) {
  const auto* table = std::get_if<TablePaddle>(&scene.paddle);
  if (!table || table->reference_file != bp::paddle_file()) return std::nullopt;
  std::optional<bp::Case> which;
  for (const bp::Case c : bp::all_cases)
    if (table->column == std::string("Case ") + bp::letter(c)) which = c;
  if (!which)
    throw InputError(scene.file, 0, "paddle.column",
                     "\"Case A\", \"Case B\" or \"Case C\" of " + bp::paddle_file() + " (got \"" + table->column + "\")");

  Nthmp5Reference ref;
  ref.which = *which;
  const std::string gauges_file = bp::gauge_file(ref.which);
  ref.record = bp::read_gauge_record(data_file(scene, gauges_file), ref.which);
  ref.runup_m = bp::read_measured_runup(data_file(scene, bp::runup_file())).of(ref.which).runup;

  const auto lab_x = bp::gauge_positions(ref.which);
  std::string unmatched;
  for (std::size_t g = 0; g < scene.gauges.size(); ++g) {
    const Gauge& gauge = scene.gauges[g];
    std::optional<std::size_t> index;
    for (std::size_t k = 0; k < bp::gauge_count; ++k)
      if (gauge.name == bp::gauge_names[k] && std::abs(gauge.x - lab_x[k]) <= kSamePosition) index = k;
    ref.measured.push_back(index);
    if (gauge.on_right_wall) ref.wall_gauge = g;
    else if (!index) unmatched += " " + gauge.name;
  }
  ref.method = std::string("nthmp_bp05 case ") + bp::letter(ref.which) + ": measured elevation at G4..G10 (" +
               gauges_file + ", lab clock, no shift; case C's G4 less " + format_number(bp::case_c_g4_offset) +
               " m) and measured run-up R = " + format_number(ref.runup_m) + " m on the wall (" + bp::runup_file() +
               "). Per gauge over the overlap of the run and the record: maximum elevation and its signed error; "
               "arrival of the first crest (the top of the first excursion above half the signal's own maximum, "
               "each signal its own) and run minus lab; NRMSE = RMS(run - lab) / lab maximum. Run-up: the "
               "highest water on the wall above still water (the gauge on the right wall), over the whole run.";
  if (!unmatched.empty()) ref.method += " Gauges without a lab record at their position:" + unmatched + ".";
  if (!ref.wall_gauge) ref.method += " No gauge on the right wall: no run-up.";
  return ref;
}

}  // namespace tf
