// --help and --version of the tools outside the stage scaffold (benchmarks, test
// fixtures): the usage text -- purpose, arguments, output, an example -- or the program
// version on standard output, exit 0, and nothing else done (no file written).
//
//   int main(int argc, char** argv) {
//     if (gsr::stage::answered_help_or_version(argc, argv, kUsage)) return 0;
#pragma once

#include <cstdio>
#include <cstring>

#include "gsr/program_version.hpp"

namespace gsr::stage {

inline bool answered_help_or_version(int argc, char** argv, const char* usage) {
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) {
      std::fputs(usage, stdout);
      return true;
    }
    if (std::strcmp(argv[k], "--version") == 0) {
      const char* slash = std::strrchr(argv[0], '/');
      std::printf("%s %s\n", slash ? slash + 1 : argv[0], GSR_PROGRAM_VERSION);
      return true;
    }
  }
  return false;
}

}  // namespace gsr::stage
