#pragma once
// The shadowlab command line as a function, so tests drive exactly what users type:
//   shadowlab COMMAND [OPTIONS]   (render, bench, compare, techniques, devices)
//   shadowlab help [COMMAND] | shadowlab COMMAND --help | shadowlab --version
// Returns the exit code: 0, 1 when the command failed, 2 when the command line is wrong. Every
// failure prints one line to stderr (a usage error with a pointer to the command's --help).

#include <string>
#include <vector>

namespace shadowlab::app {

int runCli(std::vector<std::string> args);

}  // namespace shadowlab::app
