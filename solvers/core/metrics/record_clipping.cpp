#include "core/metrics/record_clipping.hpp"

#include <algorithm>
#include <cmath>

namespace tf {
namespace {
constexpr std::size_t kPlateauSamples = 3;
constexpr double kStepFraction = 0.10;
}  // namespace

std::optional<double> clipping_level(SampledSignal record, Interval window) {
  const IndexRange r = samples_in(record.t, window);
  double top = -INFINITY;
  for (std::size_t i = r.first; i < r.last; ++i)
    if (std::isfinite(record.v[i])) top = std::max(top, record.v[i]);
  if (!(top > 0)) return std::nullopt;
  const double step = kStepFraction * top;
  for (std::size_t i = r.first; i < r.last;) {
    if (record.v[i] != top) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < r.last && record.v[end] == top) ++end;
    const bool steep_before = i > r.first && top - record.v[i - 1] > step;
    const bool steep_after = end < r.last && top - record.v[end] > step;
    if (end - i >= kPlateauSamples && (steep_before || steep_after)) return top;
    i = end;
  }
  return std::nullopt;
}

}  // namespace tf
