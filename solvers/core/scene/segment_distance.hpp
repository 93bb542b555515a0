#pragma once
// Distance from a point to a line segment: to the nearest point a + s (b - a), s in [0, 1].
#include <algorithm>

#include "core/scene/scene.hpp"

namespace tf {

inline double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

}  // namespace tf
