#include "core/metrics/record_clipping.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/reference/nthmp_bp05.hpp"
#include "core/reference/reference_data.hpp"
#include "synthetic_signals.hpp"

namespace tf {
namespace {

using testing::sample;

// Solitary-wave records A sech^2((t - tc) / tau), sampled at 20 Hz as the lab gauges are.
const auto crest = testing::sech2_pulse;

TEST(RecordClipping, AGaugeSaturatedBelowTheCrestIsClipped) {
  // Case B's G10: a 9 cm crest (tau 0.15 s) held at 5.3 cm, the gauge's top.
  const auto f = crest(0.09, 276.0, 0.15);
  const auto r = sample([&](double t) { return std::min(f(t), 0.0533); }, 270.0, 285.0, 20.0);
  EXPECT_EQ(clipping_level({r.t, r.v}, {270.0, 285.0}), 0.0533);
}

TEST(RecordClipping, ASmoothCrestInCoarseResolutionStepsIsNotClipped) {
  // Case A's gauges: a 9 mm crest (tau 0.6 s) recorded in 0.3048 mm steps dwells on its top
  // step for several samples, one step above its neighbours.
  const double q = 0.0003048;
  const auto f = crest(0.0091, 276.0, 0.6);
  const auto r = sample([&](double t) { return q * std::round(f(t) / q); }, 270.0, 285.0, 20.0);
  EXPECT_FALSE(clipping_level({r.t, r.v}, {270.0, 285.0}));
}

TEST(RecordClipping, ASharpUnclippedCrestIsNotClipped) {
  const auto r = sample(crest(0.09, 276.0, 0.15), 270.0, 285.0, 20.0);
  EXPECT_FALSE(clipping_level({r.t, r.v}, {270.0, 285.0}));
}

TEST(RecordClipping, OnlyTheWindowCounts) {
  // The clipped crest at 276 s lies outside the window [278, 285] s, whose maximum is a smooth
  // reflected crest.
  const auto f = crest(0.09, 276.0, 0.15), g = crest(0.03, 282.0, 0.3);
  const auto r = sample([&](double t) { return std::min(f(t), 0.0533) + g(t); }, 270.0, 285.0, 20.0);
  EXPECT_TRUE(clipping_level({r.t, r.v}, {270.0, 285.0}));
  EXPECT_FALSE(clipping_level({r.t, r.v}, {278.0, 285.0}));
}

TEST(RecordClipping, OfTheCompositeBeachRecordsOnlyCaseBG10IsClipped) {
  // The measured gauges of NTHMP benchmark 5 (skipped without the reference data).
  namespace bp = nthmp_bp05;
  for (const bp::Case which : bp::all_cases) {
    const auto file = find_reference_file(bp::gauge_file(which));
    if (!file) GTEST_SKIP() << missing_reference_message(bp::gauge_file(which));
    const bp::GaugeRecord record = bp::read_gauge_record(*file, which);
    for (const std::string_view name : bp::gauge_names) {
      const auto& eta = record.gauge(std::string(name));
      const bool expected = which == bp::Case::B && name == "G10";
      EXPECT_EQ(clipping_level({record.time, eta}, {record.time.front(), record.time.back()}).has_value(), expected)
          << bp::letter(which) << " " << name;
    }
  }
}

}  // namespace
}  // namespace tf
