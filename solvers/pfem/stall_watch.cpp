#include "pfem/stall_watch.hpp"

#include <sstream>

namespace tf::pfem {

void StallWatch::record(double taken, double allowed) {
  if (taken_.empty()) return;
  if (filled_ == taken_.size()) {
    taken_sum_ -= taken_[next_];
    allowed_sum_ -= allowed_[next_];
  } else {
    ++filled_;
  }
  taken_[next_] = taken;
  allowed_[next_] = allowed;
  taken_sum_ += taken;
  allowed_sum_ += allowed;
  next_ = (next_ + 1) % taken_.size();
}

std::optional<std::string> StallWatch::verdict() const {
  if (taken_.empty() || filled_ < taken_.size() || taken_sum_ >= kStallFraction * allowed_sum_) return std::nullopt;
  const double n = static_cast<double>(filled_);
  std::ostringstream why;
  why << "stalled: the last " << filled_ << " steps advanced " << taken_sum_ << " s, " << taken_sum_ / n
      << " s a step against " << allowed_sum_ / n << " s allowed (" << 100.0 * taken_sum_ / allowed_sum_
      << " %, below the stall fraction " << 100.0 * kStallFraction << " %; pfem.stall_steps)";
  return why.str();
}

}  // namespace tf::pfem
