// The PFEM stall guard (stall_watch.hpp): it stops a run whose steps stay under 1 % of the step
// allowed over a whole window, and lets a splash's burst of halved steps pass.
#include <algorithm>

#include <gtest/gtest.h>

#include "pfem/stall_watch.hpp"

namespace tf::pfem {
namespace {

TEST(StallWatch, StopsAWindowOfMicrosecondSteps) {
  StallWatch w(100);
  for (int i = 0; i < 99; ++i) w.record(3e-6, 1e-3);
  EXPECT_FALSE(w.verdict()) << "a window not yet full";
  w.record(3e-6, 1e-3);
  const auto why = w.verdict();
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("stalled: the last 100 steps"), std::string::npos) << *why;
  EXPECT_NE(why->find("0.3 %"), std::string::npos) << *why;
}

TEST(StallWatch, LetsARetriedSplashPass) {
  // Ten halvings from 1 ms, then dt grows back by 1.25 a step to the cap, in a window of 100.
  StallWatch w(100);
  for (int i = 0; i < 100; ++i) w.record(1e-3, 1e-3);
  double dt = 1e-3 / 1024;
  for (int i = 0; i < 100; ++i) {
    w.record(dt, 1e-3);
    dt = std::min(1e-3, 1.25 * dt);
    EXPECT_FALSE(w.verdict()) << "step " << i;
  }
}

TEST(StallWatch, ComparesWithTheStepAllowedNotWithTheCap) {
  // Courant-limited steps of 10 microseconds are what the flow allows: no stall.
  StallWatch w(50);
  for (int i = 0; i < 200; ++i) w.record(1e-5, 1e-5);
  EXPECT_FALSE(w.verdict());
}

TEST(StallWatch, RecoversWhenTheStepsGrowBack) {
  StallWatch w(10);
  for (int i = 0; i < 10; ++i) w.record(1e-6, 1e-3);
  EXPECT_TRUE(w.verdict());
  w.record(1e-3, 1e-3);  // one full step in the window: 10 % of it allowed
  EXPECT_FALSE(w.verdict());
}

TEST(StallWatch, WindowZeroIsOff) {
  StallWatch w(0);
  for (int i = 0; i < 1000; ++i) w.record(1e-9, 1e-3);
  EXPECT_FALSE(w.verdict());
}

}  // namespace
}  // namespace tf::pfem
