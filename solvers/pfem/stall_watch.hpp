#pragma once
// The stall guard of the PFEM step (pfem.stall_steps): a run whose steps stay far below the
// step it is allowed (dt_max, the Courant limit courant h / |v|max and the time left) is stuck
// retrying, not resolving a splash. Over the last `window` steps the guard compares
//   sum of the steps taken  <  kStallFraction * sum of the steps allowed
// and then stops the run with the figures. A splash that halves dt for a few steps and grows it
// back (dt x 1.25 a step) stays far above the fraction over a window of hundreds of steps; the
// focused impact at dx 0.014 m stuck at 2-6 microseconds against 1 ms allowed (0.3 %).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace tf::pfem {

class StallWatch {
public:
  static constexpr double kStallFraction = 0.01;

  explicit StallWatch(int window) : taken_(static_cast<std::size_t>(window > 0 ? window : 0)),
                                    allowed_(taken_.size()) {}

  // One converged step: dt taken and dt allowed at its start.
  void record(double taken, double allowed);
  // The reason to stop once a whole window has stalled, or nothing (always nothing for window 0).
  std::optional<std::string> verdict() const;

  // Every field, as visit(name, field), for a restart file (pfem_restart.cpp).
  template <class Self, class Visit>
  static void visit_state(Self& self, Visit&& visit) {
    visit("stall_taken", self.taken_), visit("stall_allowed", self.allowed_);
    visit("stall_next", self.next_), visit("stall_filled", self.filled_);
    visit("stall_taken_sum", self.taken_sum_), visit("stall_allowed_sum", self.allowed_sum_);
  }

private:
  std::vector<double> taken_, allowed_;  // ring buffers of the last window's steps
  std::size_t next_ = 0, filled_ = 0;
  double taken_sum_ = 0, allowed_sum_ = 0;
};

}  // namespace tf::pfem
