#pragma once
// A pane's technique time over its last renders (over an animation: its frames), summed up
// beside the timing graph: a median hides the hitches a player feels, so the 95th percentile
// and the worst render stand beside it.

#include <cstddef>
#include <deque>

namespace shadowlab::viewer {

struct HistoryStats {
    size_t renders = 0;  // how many renders the numbers cover
    double medianMs = 0.0, p95Ms = 0.0, maxMs = 0.0;
};

// Over `ms` (technique ms per render, any order); all zero when empty. Percentiles as the
// comparison's sequences compute them (shadow::percentile: linear between order statistics).
HistoryStats historyStats(const std::deque<float>& ms);

}  // namespace shadowlab::viewer
