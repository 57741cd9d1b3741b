#pragma once
// The report's check of the paper's claim for the IZB's layers (izb.fit=cascades) and hot spot
// (izb.hotspot > 0): per view and samples per pixel, how much they cut the warp-model steps
// (simt_steps_w32) against one grid fitted to the samples (izb.fit=samples, izb.hotspot=0), and
// what that costs in triangles drawn and fragments walked. Made from results.json alone, for the
// Cost model section's tables (report_html_cost.cpp) and layer_reduction.csv (report_csv.h);
// results.json's "cost_model" stays as costModel() writes it.

#include <optional>
#include <vector>

#include "apps/compare/report_data.h"

namespace shadowlab::compare {

// Every ratio is absent when its denominator is not > 0 (or the timing is missing).
struct LayerReductionRow {
    const Json* run = nullptr;
    std::optional<double> stepsCut;   // baseline simt_steps_w32 / the run's
    std::optional<double> triangles;  // the run's triangles_drawn / the baseline's
    std::optional<double> fragments;  // the run's traverse_fragments / the baseline's
    std::optional<double> time;       // the run's timing.technique_ms / the baseline's
};

struct LayerReduction {
    const Json* view = nullptr;
    double samplesPerPixel = 1.0;
    const Json* baseline = nullptr;
    std::vector<LayerReductionRow> rows;  // in document order, never empty
};

// Per view (document order) and samples-per-pixel value (ascending): the baseline is a measured
// IZB run with izb.fit "samples" and izb.hotspot 0; where several are, the one whose other
// parameters (izb.cascades aside: it does nothing without layers) differ least from the values
// most of the group's IZB runs hold, as results.json does not say which values are defaults; the
// first on a tie. The rows are the group's other measured IZB runs with izb.fit "cascades" or
// izb.hotspot other than 0 and the baseline's izb.grid. Only runs whose counters have
// simt_steps_w32, triangles_drawn and traverse_fragments take part; a group without a baseline
// or without rows is left out.
std::vector<LayerReduction> layerReductions(const ReportIndex& index);

}  // namespace shadowlab::compare
