#include "core/metrics/signal_extrema.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_signals.hpp"

namespace tf {
namespace {

using testing::sample;

const auto pulse = testing::sech2_pulse;

TEST(SignalExtrema, ParabolaTopBetweenSamplesIsExact) {
  // 2 - 3 (t - 1.2345)^2 sampled at 20 Hz: the parabola through three samples is the signal.
  const auto s = sample([](double t) { return 2.0 - 3.0 * (t - 1.2345) * (t - 1.2345); }, 0.0, 3.0, 20.0);
  const auto top = signal_maximum({s.t, s.v}, {0.0, 3.0});
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->t, 1.2345, 1e-12);
  EXPECT_NEAR(top->value, 2.0, 1e-12);
  const auto low = signal_minimum({s.t, s.v}, {0.0, 3.0});
  EXPECT_NEAR(low->t, 3.0, 1e-12);  // at the window's end: no neighbour, no refinement
  EXPECT_NEAR(low->value, 2.0 - 3.0 * 1.7655 * 1.7655, 1e-12);
}

TEST(SignalExtrema, ParabolaVertexFormula) {
  // y = 1 - (x - 0.25)^2 at -1, 0, 1: 1 - 1.5625, 0.9375, 1 - 0.5625.
  const ParabolaVertex p = parabola_vertex(1 - 1.5625, 0.9375, 1 - 0.5625);
  EXPECT_NEAR(p.offset, 0.25, 1e-15);
  EXPECT_NEAR(p.value, 1.0, 1e-15);
}

TEST(SignalExtrema, WindowAndNanSamplesAreRespected) {
  auto s = sample(testing::wave(2.0, 4.0, 0.0), 0.0, 12.0, 50.0);  // crests of 1 at t = 0, 4, 8, 12
  s.v[200] = std::nan("");                                         // the crest at t = 4
  const auto top = signal_maximum({s.t, s.v}, {2.0, 6.0});
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->value, std::cos(2 * std::numbers::pi * 0.02 / 4.0), 1e-12);  // a neighbour, unrefined
  EXPECT_FALSE(signal_maximum({s.t, s.v}, {20.0, 30.0}));
}

TEST(SignalExtrema, FirstCrestSkipsSmallWavesAndGivesTheHalfHeightCrossings) {
  // A 0.3 m pulse at t = 5 (below half of 1.0), a 0.6 m pulse at t = 12, the 1.0 m one at t = 20.
  const double tau = 0.8;
  const auto s = sample(
      [&](double t) { return pulse(0.3, 5.0, tau)(t) + pulse(0.6, 12.0, tau)(t) + pulse(1.0, 20.0, tau)(t); }, 0.0,
      30.0, 20.0);
  const auto c = first_crest_above_half_maximum({s.t, s.v}, {0.0, 30.0});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->top.value, 0.6, 2e-3);
  EXPECT_NEAR(c->top.t, 12.0, 2e-3);
  // sech^2 = 1/2 at acosh(sqrt 2) tau; linear interpolation between 0.05 s samples.
  const double half = std::acosh(std::sqrt(2.0)) * tau;
  EXPECT_NEAR(c->t_half_up, 12.0 - half, 2e-3);
  EXPECT_NEAR(c->t_half_down, 12.0 + half, 2e-3);
  EXPECT_NEAR(c->t_mid(), 12.0, 1e-4);
  // The threshold given: above 0.65 only the last pulse.
  EXPECT_NEAR(first_crest({s.t, s.v}, {0.0, 30.0}, 0.65)->top.t, 20.0, 2e-3);
  EXPECT_FALSE(first_crest({s.t, s.v}, {0.0, 30.0}, 1.5));
}

TEST(SignalExtrema, NoiseAboutTheThresholdDoesNotSplitACrest) {
  // A rising front that dips just below the threshold (0.5) before the top at t = 3: one crest.
  const auto s = sample(
      [](double t) {
        if (t < 1.0) return 0.6 * t;                 // up to 0.6 at t = 1
        if (t < 1.5) return 0.6 - 0.3 * (t - 1.0);   // down to 0.45 (below 0.5, above 0.25)
        return 0.45 + 0.55 * std::sin(std::numbers::pi / 2 * std::min((t - 1.5) / 1.5, 2.0));  // top 1.0 at t = 3
      },
      0.0, 6.0, 100.0);
  const auto c = first_crest({s.t, s.v}, {0.0, 6.0}, 0.5);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->top.t, 3.0, 1e-3);
  EXPECT_NEAR(c->top.value, 1.0, 1e-6);
}

}  // namespace
}  // namespace tf
