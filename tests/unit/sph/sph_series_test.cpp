// series.csv's dt_s is the step size SPH's criteria give at the row's time (eq. 9 and the force
// criterion), not the last step, which the run shortens to land on each output time: a row of a
// landing step would read the remainder of the interval, a fraction of the step size in use.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../output/run_outputs.hpp"
#include "core/reference/csv_reference.hpp"
#include "core/scene/scene_loader.hpp"
#include "sph/sph_run.hpp"

namespace tf {
namespace {

TEST(SphSeries, DtIsTheStepSizeNotTheStepThatLandedOnTheRow) {
  Scene s = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) /
                       "tests/validation/sph/solitary_flat.toml");
  s.dx = 0.04;
  s.time.end = 0.5;
  s.output.series_hz = 200;  // a row every 5 ms, the gauges' and probes' rate: steps end there
  const auto dir = testing::scratch_dir("tf_sph_series_test");
  ASSERT_EQ(run_sph(s, dir, 1), 0);
  const TextTable series = read_csv_table(dir / "series.csv");
  const auto& t = series.column("time_s");
  const auto& dt = series.column("dt_s");
  ASSERT_EQ(t.size(), 101u);
  // Steps of size dt[k-1] cover the interval from row k-1 to row k in ceil(interval / dt) steps,
  // the last one shortened to land (dt barely moves within 5 ms).
  double expected_steps = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    ASSERT_GT(dt[k - 1], 0) << "row " << k - 1;
    expected_steps += std::ceil((t[k] - t[k - 1]) / dt[k - 1] - 1e-9);
  }
  const double steps = testing::manifest_of(dir)["steps"].get<double>();
  EXPECT_NEAR(expected_steps, steps, 0.05 * steps);
}

}  // namespace
}  // namespace tf
