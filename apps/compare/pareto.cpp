#include "apps/compare/pareto.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shadowlab::compare {

std::vector<size_t> paretoFront(const std::vector<CostPoint>& points) {
    std::vector<size_t> order;
    order.reserve(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        if (std::isfinite(points[i].time) && std::isfinite(points[i].error)) order.push_back(i);
    }
    // By time, then error, then index: walking this order, a point is on the front exactly when
    // its error beats every point before it. Equal times with a larger error, equal errors at a
    // larger time and later duplicates all fail that strict test.
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if (points[a].time != points[b].time) return points[a].time < points[b].time;
        if (points[a].error != points[b].error) return points[a].error < points[b].error;
        return a < b;
    });
    std::vector<size_t> front;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i : order) {
        if (points[i].error < best) {
            front.push_back(i);
            best = points[i].error;
        }
    }
    return front;
}

}  // namespace shadowlab::compare
