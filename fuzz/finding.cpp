// How a finding is reported (see finding.hpp).
#include "finding.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace fuzz {
namespace {
bool gThrow = false;
}  // namespace

void throwFindings(bool on) { gThrow = on; }

void report(const Finding& finding) {
  if (gThrow) throw finding;
  std::fprintf(stderr, "%s: %s\n", targetInfo().name, finding.what.c_str());
  if (!finding.details.empty()) std::fprintf(stderr, "%s\n", finding.details.c_str());
  if (!finding.caseLine.empty()) {
    std::fprintf(stderr, "case line (testbed collide --cases FILE.jsonl judges it the same way):\n%s\n",
                 finding.caseLine.c_str());
    if (const char* path = std::getenv("FUZZ_FINDINGS"); path && *path) {
      std::ofstream(path, std::ios::app) << finding.caseLine << '\n';
    }
  }
  std::abort();
}

}  // namespace fuzz
