// The timing history's statistics beside the pane's graph: median, 95th percentile (linear
// between order statistics, as the comparison's sequences) and maximum, in any order of renders.

#include "apps/viewer/history_stats.h"

#include <gtest/gtest.h>

namespace shadowlab::viewer {
namespace {

TEST(HistoryStats, EmptyIsZero) {
    const HistoryStats s = historyStats({});
    EXPECT_EQ(s.renders, 0u);
    EXPECT_EQ(s.medianMs, 0.0);
    EXPECT_EQ(s.p95Ms, 0.0);
    EXPECT_EQ(s.maxMs, 0.0);
}

TEST(HistoryStats, PercentilesInterpolateBetweenRenders) {
    // 1..20 ms, out of order: the median halves 10 and 11, p95 lies at 0.95 * 19 = 18.05 of the
    // way up the sorted renders, 0.05 past 19.
    std::deque<float> ms;
    for (int i = 0; i < 20; ++i) ms.push_back(float((i * 7) % 20 + 1));
    const HistoryStats s = historyStats(ms);
    EXPECT_EQ(s.renders, 20u);
    EXPECT_DOUBLE_EQ(s.medianMs, 10.5);
    EXPECT_NEAR(s.p95Ms, 19.05, 1e-9);
    EXPECT_DOUBLE_EQ(s.maxMs, 20.0);
    const HistoryStats one = historyStats({3.5f});
    EXPECT_EQ(one.renders, 1u);
    EXPECT_DOUBLE_EQ(one.medianMs, 3.5);
    EXPECT_DOUBLE_EQ(one.p95Ms, 3.5);
    EXPECT_DOUBLE_EQ(one.maxMs, 3.5);
}

// One hitch in a hundred renders: the median and p95 stay at the usual time, the maximum shows
// it; seven hitches (more than 5 %) move p95 there too.
TEST(HistoryStats, TheMaximumShowsAHitchThePercentilesDoNot) {
    std::deque<float> ms(99, 2.0f);
    ms.insert(ms.begin() + 40, 50.0f);
    HistoryStats s = historyStats(ms);
    EXPECT_DOUBLE_EQ(s.medianMs, 2.0);
    EXPECT_DOUBLE_EQ(s.p95Ms, 2.0);
    EXPECT_DOUBLE_EQ(s.maxMs, 50.0);
    for (size_t i : {0, 10, 20, 30, 50, 60}) ms[i] = 50.0f;
    s = historyStats(ms);
    EXPECT_DOUBLE_EQ(s.medianMs, 2.0);
    EXPECT_DOUBLE_EQ(s.p95Ms, 50.0);
    EXPECT_DOUBLE_EQ(s.maxMs, 50.0);
}

}  // namespace
}  // namespace shadowlab::viewer
