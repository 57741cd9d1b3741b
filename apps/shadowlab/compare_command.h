#pragma once
// `shadowlab compare`: the command line of the comparison reports (apps/compare).
//   shadowlab compare [--sweep FILE] [--out DIR] [--shard K/N] [--device NAME] [--validation]
//                     [--png-plots]
//   shadowlab compare --merge DIR ... --out DIR [--png-plots]

#include <string>
#include <vector>

namespace shadowlab::app {

// Returns the exit code: 0, or 1 when any run failed (each is in the report with its error).
int runCompareCommand(const std::vector<std::string>& args);

}  // namespace shadowlab::app
