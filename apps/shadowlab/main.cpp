// shadowlab command line; see cli.h.

#include <cstdio>
#include <string>
#include <vector>

#include "apps/shadowlab/cli.h"

int main(int argc, char** argv) {
    // Line by line also into a file or a pipe, so that a log of stdout and stderr together
    // has each error after the lines printed before it.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    return shadowlab::app::runCli(std::vector<std::string>(argv + 1, argv + argc));
}
