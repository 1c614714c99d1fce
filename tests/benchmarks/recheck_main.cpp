// rmpd-recheck: the independent continuous re-check (ContinuousRecheck) of saved paths.
//   rmpd-recheck --problem NAME|FILE.cfg PATH_FILE...
// One line per file: "ok" with the smallest distance met, or where the proof failed. Exit status 0
// when every path passed, 1 when one failed, 2 on bad arguments or unreadable files.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "tests/benchmarks/ContinuousRecheck.h"
#include "common/tools/MatrixPathFile.h"

int main(int argc, char** argv) {
  std::string problemSpec;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--problem" && i + 1 < argc)
      problemSpec = argv[++i];
    else
      files.push_back(arg);
  }
  if (problemSpec.empty() || files.empty()) {
    std::fprintf(stderr, "usage: rmpd-recheck --problem NAME|FILE.cfg PATH_FILE...\n");
    return 2;
  }
  try {
    const rmpd::SceneDescription scene = rmpd::loadScene(problemSpec);
    const rmpd::bench::ContinuousRecheck recheck(scene, rmpd::buildProblem(scene));
    int failed = 0;
    for (const auto& file : files) {
      const auto outcome = recheck.check(rmpd::readMatrixPath(file));
      if (!outcome.checked) {
        std::printf("%s: not checked (a bitmap scene: its motion check is exact)\n", file.c_str());
      } else if (outcome.failure) {
        ++failed;
        std::printf("%s: FAILED at motion %zu, fraction %.6f: %s (%zu distance queries)\n", file.c_str(),
                    outcome.failure->motion, outcome.failure->fraction, outcome.failure->what.c_str(),
                    outcome.queries);
      } else {
        std::printf("%s: ok, smallest distance %.6g (%zu distance queries)\n", file.c_str(), outcome.minDistance,
                    outcome.queries);
      }
    }
    std::printf("%zu paths, %d failed\n", files.size(), failed);
    return failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rmpd-recheck: %s\n", e.what());
    return 2;
  }
}
