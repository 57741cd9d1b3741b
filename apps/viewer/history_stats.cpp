#include "apps/viewer/history_stats.h"

#include <algorithm>
#include <vector>

#include "framework/shadow/measure.h"

namespace shadowlab::viewer {

HistoryStats historyStats(const std::deque<float>& ms) {
    HistoryStats s;
    if (ms.empty()) return s;
    const std::vector<double> values(ms.begin(), ms.end());
    s.renders = values.size();
    s.medianMs = shadow::percentile(values, 50.0);
    s.p95Ms = shadow::percentile(values, 95.0);
    s.maxMs = *std::max_element(values.begin(), values.end());
    return s;
}

}  // namespace shadowlab::viewer
