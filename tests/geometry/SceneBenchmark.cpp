// Measures, per scene, what the signed clearance costs and how far its sign can be trusted:
// the signed distance field's build time and memory, the sign agreement with FCL's collision check
// on uniformly random states, and the per-state cost of signedClearance() and isCollisionFree().
// Not a test (timings are machine-dependent); run by hand:
//   rmpd_scene_benchmark [--samples N] [--points P] [--nodes M] [--skin S] SCENE...
// SCENE is anything loadScene() accepts (a built-in name, an OMPL.app .cfg).
#include <ompl/base/StateSampler.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <string>
#include <vector>

#include "common/core/Problem.h"
#include "common/geometry/MeshScene.h"
#include "common/problems/SceneLoader.h"

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// This thread's CPU time: on a shared, loaded machine a steadier figure than the wall clock.
double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int measure(int argc, char** argv) {
  std::size_t samples = 20000;
  rmpd::MeshSceneOptions options;
  std::vector<std::string> scenes;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--samples" && i + 1 < argc)
      samples = std::strtoul(argv[++i], nullptr, 10);
    else if (arg == "--points" && i + 1 < argc)
      options.robotPoints = std::strtoul(argv[++i], nullptr, 10);
    else if (arg == "--nodes" && i + 1 < argc)
      options.fieldNodes = std::strtoul(argv[++i], nullptr, 10);
    else if (arg == "--skin" && i + 1 < argc)
      options.sheetSkin = std::strtod(argv[++i], nullptr);
    else if (arg == "-h" || arg == "--help") {
      std::printf("usage: rmpd_scene_benchmark [--samples N] [--points P] [--nodes M] [--skin S] SCENE...\n");
      return 0;
    } else if (arg.rfind("--", 0) == 0) {
      std::fprintf(stderr, "rmpd_scene_benchmark: unknown option or missing value: %s\n", arg.c_str());
      return 2;
    } else
      scenes.push_back(arg);
  }
  if (scenes.empty()) scenes = {"wallhole", "corridor"};

  for (const auto& spec : scenes) {
    const auto loaded = std::chrono::steady_clock::now();
    const rmpd::SceneDescription description = rmpd::loadScene(spec);
    const double loadTime = seconds(loaded);
    if (description.space == rmpd::SpaceKind::R2) {
      std::printf("%s: a bitmap scene, skipped\n", spec.c_str());
      continue;
    }
    // The same bounds buildProblem() would use; the scene is built here to pass the options.
    std::vector<double> lower = description.lowerBounds, upper = description.upperBounds;
    if (lower.empty()) {
      const auto lo = description.environment.boundsMin(), hi = description.environment.boundsMax();
      const std::size_t dim = rmpd::translationDimension(description.space);
      lower.assign(lo.data(), lo.data() + dim);
      upper.assign(hi.data(), hi.data() + dim);
    }
    const auto built = std::chrono::steady_clock::now();
    double cpu = cpuSeconds();
    auto scene = std::make_shared<rmpd::MeshScene>(description.space, description.environment,
                                                   description.robot, lower, upper, options);
    const double buildTime = seconds(built);
    const double buildCpu = cpuSeconds() - cpu;
    const rmpd::Problem problem(description.name, description.space, lower, upper, scene,
                                description.defaultQuery, 0.01);
    const auto si = problem.makeSpaceInformation(1);
    auto sampler = si->allocStateSampler();
    std::vector<ompl::base::State*> states(samples);
    for (auto*& s : states) {
      s = si->allocState();
      sampler->sampleUniform(s);
    }
    std::vector<char> free(samples);
    std::vector<double> clearance(samples);
    cpu = cpuSeconds();
    for (std::size_t i = 0; i < samples; ++i) free[i] = scene->isCollisionFree(states[i]);
    const double fclTime = cpuSeconds() - cpu;
    cpu = cpuSeconds();
    for (std::size_t i = 0; i < samples; ++i) clearance[i] = scene->signedClearance(states[i]);
    const double clrTime = cpuSeconds() - cpu;
    std::size_t agree = 0, freeCount = 0, missed = 0, phantom = 0;
    for (std::size_t i = 0; i < samples; ++i) {
      const bool sdfCollides = clearance[i] > 0.0;
      freeCount += free[i];
      if (sdfCollides == !free[i])
        ++agree;
      else if (free[i])
        ++phantom;  // field says collision, FCL says free
      else
        ++missed;  // FCL says collision, field says free
    }
    for (auto* s : states) si->freeState(s);
    const auto& f = scene->field();
    std::printf(
        "%-14s load %.3f s; scene build %.3f s wall, %.3f s cpu, of which sdf %.3f s wall; grid %dx%dx%d "
        "cell "
        "%.3g, %.1f MB; robot points %zu; agreement %.2f%% of %zu (free %.1f%%, missed %zu, phantom %zu); "
        "cpu per "
        "state: signedClearance %.2f us, isCollisionFree %.2f us\n",
        description.name.c_str(), loadTime, buildTime, buildCpu, f.buildSeconds(), f.dimensions().x(),
        f.dimensions().y(), f.dimensions().z(), f.cellSize(), f.memoryBytes() / 1e6,
        scene->robotPoints().size(), 100.0 * agree / samples, samples, 100.0 * freeCount / samples, missed,
        phantom, 1e6 * clrTime / samples, 1e6 * fclTime / samples);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A scene that does not load or cannot be built ends with its message, not an abort.
  try {
    return measure(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rmpd_scene_benchmark: %s\n", e.what());
    return 1;
  }
}
