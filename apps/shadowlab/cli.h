#pragma once
// The shadowlab command line as a function, so tests drive exactly what users type.
//   shadowlab render [--scene FILE] [--out DIR] [--width W] [--height H] [--device NAME]
//                    [--technique NAME] [--set NAME=VALUE ...] [--frames N] [--warmup N]
//                    [--validation]
//   shadowlab techniques
//   shadowlab devices
// Every failure prints one sentence to stderr and returns a non-zero code.

#include <string>
#include <vector>

namespace shadowlab::app {

int runCli(std::vector<std::string> args);

}  // namespace shadowlab::app
