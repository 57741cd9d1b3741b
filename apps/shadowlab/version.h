#pragma once
// The build's version: the project's (CMakeLists.txt) and the commit it was built from
// (`git describe --always --dirty`, regenerated at every build by cmake/write_version.cmake;
// "unknown" outside a git checkout).

namespace shadowlab::app {

extern const char* const kVersion;
extern const char* const kCommit;

}  // namespace shadowlab::app
