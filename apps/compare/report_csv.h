#pragma once
// results.csv: one row per run of results.json, failed runs included, for spreadsheets and
// scripts. RFC 4180: CRLF line ends, fields holding a comma, quote or line break are quoted and
// their quotes doubled.

#include <string>
#include <string_view>

#include "apps/compare/report_data.h"

namespace shadowlab::compare {

// One field, quoted when it needs to be.
std::string csvField(std::string_view text);

// The fixed columns (see kCsvColumns in report_csv.cpp), then one column per swept parameter
// name (index.sweptNames), holding the run's value of that parameter or nothing.
std::string resultsCsv(const ReportIndex& index);

}  // namespace shadowlab::compare
