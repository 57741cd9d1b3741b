#pragma once
// results.csv: one row per run of results.json, failed runs included, for spreadsheets and
// scripts; a <study>.csv per study beside it. RFC 4180: CRLF line ends, fields holding a comma,
// quote or line break are quoted and their quotes doubled.

#include <string>
#include <string_view>

#include "apps/compare/metrics_decl.h"
#include "apps/compare/report_data.h"

namespace shadowlab::compare {

// One field, quoted when it needs to be.
std::string csvField(std::string_view text);

// The fixed columns (kLeadingColumns in report_csv.cpp: id to frame_ms), a column per metric
// column of `decls` the runs have (presentColumns, metrics_decl.h; the metric columns of format
// 1 first, in their historic order, then the others in declaration order), memory_bytes, then
// one column per swept parameter name (index.sweptNames), holding the run's value of that
// parameter or nothing. A metric's field is its JSON value as results.json writes it.
std::string resultsCsv(const ReportIndex& index,
                       const std::vector<MetricDecl>& decls = metricDecls());

// <study name>.csv: one row per row of the study's groups (studies.h), with its view, samples
// per pixel, baseline, the held and varied parameters (dots as underscores: izb_grid), both
// runs' cut counter, the cut, the run / baseline ratios and the time ratio (empty where a ratio
// is undefined). Only the header when there are no rows.
struct Study;
std::string studyCsv(const Study& study);

}  // namespace shadowlab::compare
