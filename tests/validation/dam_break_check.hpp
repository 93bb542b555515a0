#pragma once
// What both solvers' dam-break validations share: the measured surge front of Martin & Moyce
// (1952) and the check of a simulated front against it (issues 3 and 4: z/a within 10 % for
// 1 <= T <= 2.6, T = t sqrt(2 g / a)).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "core/scene/scene.hpp"

namespace tf::validation {

// A point of the front curve: T = t sqrt(2 g / a) and z / a.
struct FrontPoint {
  double T, Z;
};

// Martin & Moyce (1952), Phil. Trans. R. Soc. Lond. A 244, 312-324, fig. 3: surge front z/a
// against T for n^2 = 2, a = 2.25 in, as digitised in PySPH (pysph/examples/db_exp_data.py,
// mm_data_2); the points bracketing 1 <= T <= 2.6.
inline constexpr FrontPoint kMartinMoyce[] = {
    {0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}, {3.345, 4.134}};

// Martin & Moyce's scaling of a run of the dam-break scene: a = the column's width (its left
// wall at x = 0), T = t sqrt(2 g / a) from the scene's start, Z = front x / a.
class MartinMoyceScaling {
public:
  explicit MartinMoyceScaling(const Scene& scene)
      : a_(scene.flume.water_x_max), t0_(scene.time.start), T_per_s_(std::sqrt(2 * scene.fluid.gravity / a_)) {}
  FrontPoint operator()(double t, double front_x) const { return {(t - t0_) * T_per_s_, front_x / a_}; }

private:
  double a_, t0_, T_per_s_;
};

inline double interpolate(const FrontPoint& p, const FrontPoint& q, double T) {
  return p.Z + (T - p.T) / (q.T - p.T) * (q.Z - p.Z);
}

// The measured points inside [T_lo, T_hi], plus the measured curve interpolated at both ends.
inline std::vector<FrontPoint> martin_moyce_checks(double T_lo, double T_hi) {
  std::vector<FrontPoint> checks;
  for (std::size_t k = 0; k + 1 < std::size(kMartinMoyce); ++k) {
    const FrontPoint& p = kMartinMoyce[k];
    const FrontPoint& q = kMartinMoyce[k + 1];
    for (const double T : {T_lo, T_hi})
      if (T >= p.T && T <= q.T) checks.push_back({T, interpolate(p, q, T)});
    if (q.T >= T_lo && q.T <= T_hi) checks.push_back(q);
  }
  std::sort(checks.begin(), checks.end(), [](const FrontPoint& l, const FrontPoint& r) { return l.T < r.T; });
  return checks;
}

// front: the simulated (T, z/a) in time order, reaching past T = 2.6.
inline void expect_front_follows_martin_moyce(const std::vector<FrontPoint>& front) {
  ASSERT_GE(front.size(), 2u);
  ASSERT_GE(front.back().T, 2.6);
  for (const FrontPoint& c : martin_moyce_checks(1.0, 2.6)) {
    const auto hi = std::lower_bound(front.begin() + 1, front.end(), c.T,
                                     [](const FrontPoint& p, double T) { return p.T < T; });
    const double z = interpolate(*(hi - 1), *hi, c.T);
    std::cout << "T = " << c.T << ": z/a = " << z << ", Martin & Moyce " << c.Z << ", error " << (z / c.Z - 1) * 100
              << " %\n";
    EXPECT_NEAR(z / c.Z, 1.0, 0.10) << "T = " << c.T;
  }
}

}  // namespace tf::validation
