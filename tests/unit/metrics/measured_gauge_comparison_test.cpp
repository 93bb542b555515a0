#include "core/metrics/measured_gauge_comparison.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "synthetic_signals.hpp"

namespace tf {
namespace {

using testing::sample;

// A lab-like solitary crest A sech^2((t - tc) / tau) plus a smaller reflected one later.
std::function<double(double)> record(double A, double tc, double tau) {
  return [=](double t) {
    const double s1 = 1.0 / std::cosh((t - tc) / tau), s2 = 1.0 / std::cosh((t - tc - 8.0) / tau);
    return A * s1 * s1 + 0.4 * A * s2 * s2;
  };
}

TEST(MeasuredGaugeComparison, ScaledAndDelayedRunGivesItsErrors) {
  // Lab record 265.05..295 s, run 258..285 s, both at 20 Hz on the lab clock (as ts3a.txt and a
  // composite-beach run). The run is 1.05 times the lab, 0.3 s late.
  const double A = 0.01, tc = 272.0, tau = 0.5, eps = 0.05, delay = 0.3;
  const auto lab = sample(record(A, tc, tau), 265.05, 295.0, 20.0);
  const auto run = sample([&](double t) { return (1 + eps) * record(A, tc, tau)(t - delay); }, 258.0, 285.0, 20.0);
  const EventGaugeMetrics m = compare_measured_gauge({run.t, run.v}, {lab.t, lab.v}, "G5", 15.04);
  EXPECT_EQ(m.role, GaugeRole::measured);
  EXPECT_NEAR(m.window.start, 265.05, 1e-9);
  EXPECT_NEAR(m.window.end, 285.0, 1e-9);
  EXPECT_NEAR(m.max_ref_m, A, 1e-4 * A);
  EXPECT_NEAR(m.max_m, (1 + eps) * A, 1e-4 * A);
  EXPECT_NEAR(m.max_error, eps, 2e-4);
  EXPECT_NEAR(m.t_max_ref_s, tc, 2e-3);
  EXPECT_NEAR(m.t_max_s, tc + delay, 2e-3);
  EXPECT_NEAR(m.arrival_ref_s, tc, 2e-3);
  EXPECT_NEAR(m.arrival_error_s, delay, 3e-3);
  EXPECT_NEAR(m.crest_m, (1 + eps) * A, 1e-4 * A);
  EXPECT_NEAR(m.crest_ref_m, A, 1e-4 * A);
  EXPECT_NEAR(m.crest_error, eps, 2e-4);
}

TEST(MeasuredGaugeComparison, FirstCrestsSetIncidentAgainstIncidentWhereTheRecordsMaximumIsReflected) {
  // As at composite case C's G8: the lab's reflected crest (8 s on) is 1.1 times its first, the
  // run's first crest 1.4 times the lab's first and its reflected one 0.75 times. The maximum
  // error then sets the run's incident crest against the lab's reflected one: 1.4 / 1.1 - 1;
  // the first crests give the incident wave's +40 %.
  const double A = 0.08, tc = 272.5, tau = 0.2;
  const auto two_crests = [&](double first, double reflected) {
    return [=](double t) {
      const double s1 = 1.0 / std::cosh((t - tc) / tau), s2 = 1.0 / std::cosh((t - tc - 3.5) / tau);
      return A * (first * s1 * s1 + reflected * s2 * s2);
    };
  };
  const auto lab = sample(two_crests(1.0, 1.1), 265.05, 295.0, 20.0);
  const auto run = sample(two_crests(1.4, 0.75), 258.0, 285.0, 20.0);
  const EventGaugeMetrics m = compare_measured_gauge({run.t, run.v}, {lab.t, lab.v}, "G8", 20.86);
  EXPECT_NEAR(m.max_error, 1.4 / 1.1 - 1, 2e-3);
  EXPECT_NEAR(m.t_max_ref_s, tc + 3.5, 2e-3);
  EXPECT_NEAR(m.crest_ref_m, A, 1e-3 * A);
  EXPECT_NEAR(m.crest_error, 0.4, 2e-3);
  EXPECT_NEAR(m.arrival_error_s, 0.0, 1e-9);
}

TEST(MeasuredGaugeComparison, NrmseOfAScaledRunIsEpsTimesTheRecordsRmsOverItsMaximum) {
  // run = (1 + eps) lab: RMS(run - lab) = eps RMS(lab); for one sech^2 crest well inside the
  // window, int sech^4(u) du = 4/3, so RMS(lab)^2 = A^2 (4/3) tau / T over a window of length T.
  const double A = 0.02, tc = 275.0, tau = 0.4, eps = -0.1;
  const auto crest = testing::sech2_pulse(A, tc, tau);
  const auto lab = sample(crest, 265.05, 295.0, 20.0);
  const auto run = sample([&](double t) { return (1 + eps) * crest(t); }, 258.0, 285.0, 20.0);
  const EventGaugeMetrics m = compare_measured_gauge({run.t, run.v}, {lab.t, lab.v}, "G6", 17.22);
  const double T = 285.0 - 265.05;
  EXPECT_NEAR(m.nrmse, std::abs(eps) * std::sqrt(4.0 / 3.0 * tau / T), 2e-3 * std::abs(eps));
  EXPECT_NEAR(m.max_error, eps, 1e-4);
  EXPECT_NEAR(m.arrival_error_s, 0.0, 1e-9);
}

TEST(MeasuredGaugeComparison, FirstCrestIsTheRunsOwnEvenWhenItIsSmall) {
  // The run reaches only 40 % of the lab's maximum: its first crest is still found (its own
  // threshold), 1 s late.
  const double A = 0.05, tc = 270.0, tau = 0.6;
  const auto lab = sample(record(A, tc, tau), 265.05, 295.0, 20.0);
  const auto run = sample([&](double t) { return 0.4 * record(A, tc, tau)(t - 1.0); }, 258.0, 285.0, 20.0);
  const EventGaugeMetrics m = compare_measured_gauge({run.t, run.v}, {lab.t, lab.v}, "G8", 20.86);
  EXPECT_NEAR(m.max_error, -0.6, 1e-3);
  EXPECT_NEAR(m.arrival_error_s, 1.0, 3e-3);
}

TEST(MeasuredGaugeComparison, RunupIsTheWallGaugesHighestWater) {
  // Run-up 0.0274 m measured (run3abc.txt, case A); the run's wall gauge peaks at 0.030 m at 281 s.
  const auto wall = sample(
      [](double t) {
        const double s = 1.0 / std::cosh((t - 281.0) / 0.5);
        return -0.047 + (0.030 + 0.047) * s * s;  // dry (bed level) before the wave
      },
      258.0, 285.0, 20.0);
  const auto r = compare_runup({wall.t, wall.v}, "wall", 23.23, 0.0274);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->runup_m, 0.030, 1e-6);
  EXPECT_NEAR(r->t_runup_s, 281.0, 1e-3);
  EXPECT_NEAR(r->runup_error, 0.030 / 0.0274 - 1, 1e-4);
  std::vector<double> none;
  EXPECT_FALSE(compare_runup({none, none}, "wall", 23.23, 0.0274));
}

TEST(MeasuredGaugeComparison, NoOverlapGivesNoNumbers) {
  const auto lab = sample(record(0.01, 272.0, 0.5), 265.05, 295.0, 20.0);
  const auto run = sample([](double) { return 0.0; }, 258.0, 262.0, 20.0);
  const EventGaugeMetrics m = compare_measured_gauge({run.t, run.v}, {lab.t, lab.v}, "G4", 12.64);
  EXPECT_TRUE(std::isnan(m.max_error));
  EXPECT_TRUE(std::isnan(m.nrmse));
}

TEST(MeasuredGaugeComparison, AClippedRecordGivesNoMaximumError) {
  // The lab gauge saturates at 60 % of the crest (record_clipping.hpp): its maximum is a lower
  // bound (the plateau's level), so there is no maximum error; the NRMSE stands.
  const double A = 0.08, tc = 276.0, tau = 0.15;
  const auto lab = sample([&](double t) { return std::min(record(A, tc, tau)(t), 0.6 * A); }, 265.05, 295.0, 20.0);
  const auto run = sample(record(A, tc, tau), 258.0, 285.0, 20.0);
  const EventGaugeMetrics m = compare_measured_gauge({run.t, run.v}, {lab.t, lab.v}, "G10", 22.80);
  EXPECT_TRUE(m.max_ref_clipped);
  EXPECT_NEAR(m.max_ref_m, 0.6 * A, 1e-12);
  EXPECT_TRUE(std::isnan(m.max_error));
  EXPECT_NEAR(m.max_m, A, 1e-3 * A);
  EXPECT_TRUE(std::isfinite(m.nrmse));
  EXPECT_NEAR(m.crest_ref_m, 0.6 * A, 1e-12);  // the first crest is the clipped one
  EXPECT_TRUE(std::isnan(m.crest_error));
}

TEST(MeasuredGaugeComparison, AnUnclippedRecordSaysSo) {
  const auto lab = sample(record(0.01, 272.0, 0.5), 265.05, 295.0, 20.0);
  const EventGaugeMetrics m = compare_measured_gauge({lab.t, lab.v}, {lab.t, lab.v}, "G5", 15.04);
  EXPECT_FALSE(m.max_ref_clipped);
  EXPECT_NEAR(m.max_error, 0.0, 1e-12);
}

}  // namespace
}  // namespace tf
