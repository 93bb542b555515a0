#pragma once
// A laboratory record cut off at the top of its gauge's range (composite beach case B, G10: both
// crests held at 5.334 cm for 0.2-0.35 s). A record is taken as clipped when, inside the window,
// it holds its maximum for at least 3 consecutive samples and steps onto or off that plateau by
// more than 10 % of the maximum: a smooth crest flat to the record's resolution for three
// samples changes by about one resolution step beside them (case A, a 9 mm crest in 0.3 mm
// steps), not by a tenth of its height. The maximum of a clipped record is a lower bound of the
// wave's, so a maximum error against it measures nothing.
#include <optional>

#include "core/metrics/sampled_signal.hpp"

namespace tf {

// The level the record is clipped at in the window (its maximum sample), or nullopt.
std::optional<double> clipping_level(SampledSignal record, Interval window);

}  // namespace tf
