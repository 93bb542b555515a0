#pragma once
// Synthetic gauge signals with known answers for the metrics tests.
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace tf::testing {

struct Series {
  std::vector<double> t, v;
};

inline Series sample(const std::function<double(double)>& f, double t0, double t1, double rate_hz) {
  Series s;
  const auto n = static_cast<int>(std::lround((t1 - t0) * rate_hz));
  for (int i = 0; i <= n; ++i) {
    s.t.push_back(t0 + i / rate_hz);
    s.v.push_back(f(s.t.back()));
  }
  return s;
}

// H/2 cos(w (t - shift)) + a2 cos(2 w (t - shift)): a regular wave with a bound second harmonic;
// for a2 < H/8 its zero-up-crossing height is exactly H and its crest H/2 + a2.
inline std::function<double(double)> wave(double H, double T, double shift, double a2 = 0.0) {
  const double w = 2 * std::numbers::pi / T;
  return [=](double t) { return H / 2 * std::cos(w * (t - shift)) + a2 * std::cos(2 * w * (t - shift)); };
}

// H sech^2((t - tc) / tau): a solitary wave's record at a gauge; its half-height crossings are
// at tc -+ acosh(sqrt 2) tau.
inline std::function<double(double)> sech2_pulse(double H, double tc, double tau) {
  return [=](double t) {
    const double s = 1.0 / std::cosh((t - tc) / tau);
    return H * s * s;
  };
}

}  // namespace tf::testing
