#include "apps/compare/pareto.h"

#include <limits>

#include <gtest/gtest.h>

namespace shadowlab::compare {
namespace {

using Indices = std::vector<size_t>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ParetoFront, EmptyGivesEmpty) {
    EXPECT_TRUE(paretoFront({}).empty());
}

TEST(ParetoFront, SinglePointIsTheFront) {
    EXPECT_EQ(paretoFront({{2.0, 0.5}}), Indices{0});
}

TEST(ParetoFront, DominatedPointsAreLeftOutAndFrontIsSortedByTime) {
    // 0: slow and exact; 1: fast and rough; 2: dominated by 3; 3: in between; 4: dominated by 1.
    const std::vector<CostPoint> points = {
        {10.0, 0.0}, {1.0, 0.30}, {6.0, 0.20}, {5.0, 0.10}, {2.0, 0.40}};
    EXPECT_EQ(paretoFront(points), (Indices{1, 3, 0}));
}

TEST(ParetoFront, EqualTimeKeepsOnlyTheSmallerError) {
    EXPECT_EQ(paretoFront({{3.0, 0.2}, {3.0, 0.1}, {1.0, 0.5}}), (Indices{2, 1}));
}

TEST(ParetoFront, EqualErrorKeepsOnlyTheFaster) {
    EXPECT_EQ(paretoFront({{4.0, 0.1}, {2.0, 0.1}, {1.0, 0.3}}), (Indices{2, 1}));
}

TEST(ParetoFront, OfExactDuplicatesTheFirstIsOnTheFront) {
    EXPECT_EQ(paretoFront({{5.0, 0.5}, {2.0, 0.2}, {2.0, 0.2}, {2.0, 0.2}}), Indices{1});
    EXPECT_EQ(paretoFront({{1.0, 1.0}, {1.0, 1.0}}), Indices{0});
}

TEST(ParetoFront, NonFinitePointsAreNeverOnIt) {
    const std::vector<CostPoint> points = {{kNaN, 0.0}, {1.0, kNaN}, {0.5, -kInf},
                                           {kInf, 0.0}, {3.0, 0.2},  {-kInf, 1.0}};
    EXPECT_EQ(paretoFront(points), Indices{4});
    EXPECT_TRUE(paretoFront({{kNaN, kNaN}, {kInf, kInf}}).empty());
}

TEST(ParetoFront, ZeroErrorAndMonotoneTradeOff) {
    // Every point trades time for error: all are on the front, in time order.
    const std::vector<CostPoint> points = {{8.0, 0.0}, {1.0, 0.4}, {4.0, 0.1}, {2.0, 0.2}};
    EXPECT_EQ(paretoFront(points), (Indices{1, 3, 2, 0}));
}

}  // namespace
}  // namespace shadowlab::compare
