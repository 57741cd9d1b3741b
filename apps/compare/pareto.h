#pragma once
// Pareto front of (time, error) points: the configurations no other configuration beats on
// both at once.

#include <cstddef>
#include <vector>

namespace shadowlab::compare {

struct CostPoint {
    double time = 0.0;
    double error = 0.0;
};

// Indices of the points on the front (no other point has time <= and error <= with one of them
// strictly smaller), sorted by time. Points with a non-finite coordinate are never on it; of
// exact duplicates, the first is.
std::vector<size_t> paretoFront(const std::vector<CostPoint>& points);

}  // namespace shadowlab::compare
