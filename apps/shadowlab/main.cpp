// shadowlab command line; see cli.h.

#include <string>
#include <vector>

#include "apps/shadowlab/cli.h"

int main(int argc, char** argv) {
    return shadowlab::app::runCli(std::vector<std::string>(argv + 1, argv + argc));
}
