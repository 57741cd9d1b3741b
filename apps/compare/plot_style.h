#pragma once
// The report's figure style, shared by every plot: one colour per technique family and per pass
// stage (the same in every figure), labelled log ticks, and point labels placed so that no two
// overlap (a numbered key beside the plot names them).

#include <string>
#include <string_view>
#include <vector>

namespace shadowlab::compare {

// "#rrggbb" of a technique family (the run's "technique": izb, shadowmap, cascades, vsm, ...);
// a technique without a fixed colour gets one of a spare set, by its name's hash, so it is the
// same in every figure too. Debug runs are drawn in kDebugColour.
std::string familyColour(std::string_view technique);
inline constexpr const char* kDebugColour = "#9a9a9a";

// What a pass does, from its name ("izb.traverse", "shadowmap.blur_x", "cascades.cull.clear").
enum class PassStage { Build, Cull, Depth, Traverse, Resolve, Apply, Debug };
PassStage passStage(std::string_view passName);
const char* stageName(PassStage stage);
// The stage's colour, lighter or darker for the k-th of n passes of that stage in one figure,
// so passes stay apart while their stage reads at a glance.
std::string stageColour(PassStage stage, size_t k, size_t n);

// gnuplot tic settings ("set xtics (...)") for a log axis over [lo, hi] (0 < lo < hi): labels
// at 1, 2 and 5 times the powers of ten inside, thinned to 1 and 10 per decade when there are
// more than 8 (base 2: at the powers of two, every other one when more than 8); at least two
// labelled ticks however narrow the range (its ends, rounded). With `zeroAt` > 0 a tick "0" is
// added there (an axis that draws zeros at its floor).
std::string logTics(char axis, double lo, double hi, double zeroAt = 0.0, int base = 10);

// Point labels on a plot area of widthPx x heightPx pixels (y up from its bottom-left corner).
struct LabelRequest {
    double x = 0.0, y = 0.0;           // the point, in pixels of the plot area
    double width = 0.0, height = 0.0;  // the label's box, in pixels
};
struct LabelPlacement {
    double x = 0.0, y = 0.0;  // the box's centre
    bool leader = false;      // far from its point: draw a line to it
};
// Greedy: each label in turn takes the nearest of a ring of candidate positions around its
// point (8 directions, growing distances) whose box overlaps no box placed before, no point's
// marker (a square of markerPx) and stays inside the area; when none is free, the candidate
// with the least overlap. Labels are placed in order of x.
std::vector<LabelPlacement> placeLabels(const std::vector<LabelRequest>& labels, double widthPx,
                                        double heightPx, double markerPx);

}  // namespace shadowlab::compare
