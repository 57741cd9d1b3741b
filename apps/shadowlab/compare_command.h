#pragma once
// `shadowlab compare`: the command line of the comparison reports (apps/compare).
//   shadowlab compare [--sweep FILE] [--scene FILE ...] [--size WxH ...] [--out DIR]
//                     [--shard K/N] [--retry-failed] [--device NAME] [--validation] [--png-plots]
//   shadowlab compare --merge DIR ... --out DIR [--png-plots]

#include <string>
#include <vector>

#include "apps/shadowlab/cli_parser.h"

namespace shadowlab::app {

// `args` (after "compare") go into the report's header as the command that made it. The
// command's exit code: 0, or 1 when any run failed (each is in the report with its error).
Command makeCompareCommand(const std::vector<std::string>& args);

}  // namespace shadowlab::app
