// `rmpd view` in a real browser: headless Chromium (software WebGL) opens the page the CLI wrote for
// wallhole, narrow2d, the pruning arm and Apartment, and the page's own probe says what it drew: pixels that are not background,
// pixels that changed between two scrubber positions (the robot moved), the console's errors, the
// time a frame takes (real time: the probe runs while the page loads, with no virtual clock). A
// screenshot of each is left in the test's work directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "common/tools/MatrixPathFile.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "common/tools/ParallelPlanner.h"
#include "tests/integration/Json.h"
#include "tests/integration/Service.h"
#include "tests/integration/Subprocess.h"

namespace fs = std::filesystem;

namespace {

using rmpd::test::Service;

const char* const kChromium = "/usr/bin/chromium";

std::vector<std::string> chromium(const std::string& workDir, std::vector<std::string> args) {
  std::vector<std::string> argv = {kChromium, "--headless=new", "--no-sandbox", "--use-angle=swiftshader",
                                   "--enable-unsafe-swiftshader", "--window-size=1000,700",
                                   "--user-data-dir=" + workDir + "/chromium"};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

/** Plans `scene`'s default query here and writes the path where `rmpd view` can read it. */
std::string plannedPath(const rmpd::SceneDescription& scene, const std::string& file) {
  const auto problem = rmpd::buildProblem(scene);
  rmpd::PlanOptions options;
  options.timeLimit = 30.0;
  options.seed = 3;
  const rmpd::PlanOutcome outcome = rmpd::planParallel(*problem, *problem->defaultQuery(), options);
  if (outcome.path.empty()) throw std::runtime_error("no path for " + scene.name + ": " + outcome.message);
  rmpd::writeMatrixPath(file, outcome.path);
  return file;
}

/** An arm's path without planning it: from the default start, two joints turned. What is drawn is
 * tested here, not whether it collides. */
std::string armSweepPath(const rmpd::SceneDescription& scene, const std::string& file) {
  std::vector<double> turned = scene.defaultQuery.value().start;
  turned.at(0) += 0.9;
  turned.at(1) += 0.4;
  rmpd::writeMatrixPath(file, {scene.defaultQuery->start, turned});
  return file;
}

/** `mode` is how the page says it drew the robot: "rigid", "bitmap" or "arm". */
void viewInBrowser(const std::string& spec, const std::string& name, const std::string& mode) {
  ASSERT_TRUE(fs::exists(kChromium)) << kChromium << " is missing: deploy/install-deps.sh installs it";
  const std::string work = (fs::temp_directory_path() / ("rmpd-viewer-" + name + "-" + std::to_string(getpid()))).string();
  fs::create_directories(work);
  const rmpd::SceneDescription scene = rmpd::loadScene(spec);
  const std::string file = work + "/" + name + ".path";
  const std::string path = scene.space == rmpd::SpaceKind::JOINTS ? armSweepPath(scene, file) : plannedPath(scene, file);
  const std::string html = work + "/" + name + ".html";
  const auto view = rmpd::test::runCommand({Service::binary("rmpd"), "view", spec, path, "--out", html}, {}, 60.0);
  ASSERT_EQ(view.exitCode, 0) << view.err;

  const auto dom = rmpd::test::runCommand(chromium(work, {"--dump-dom", "file://" + html + "#probe"}), {{"HOME", work}}, 120.0);
  ASSERT_EQ(dom.exitCode, 0) << dom.err;
  const auto begin = dom.out.find("<pre id=\"rmpd-probe\">");
  ASSERT_NE(begin, std::string::npos) << "the page never ran its probe; chromium said:\n" << dom.err;
  const auto start = begin + std::string("<pre id=\"rmpd-probe\">").size();
  const auto probe = rmpd::test::parseJson(dom.out.substr(start, dom.out.find("</pre>", start) - start));
  const double pixels = probe.at("width").get<double>() * probe.at("height").get<double>();
  EXPECT_GT(probe.at("drawn").get<double>(), 0.02 * pixels) << "the canvas is (nearly) blank";
  EXPECT_GT(probe.at("changed").get<double>(), 50.0) << "the robot did not move between two scrubber positions";
  EXPECT_EQ(probe.at("mode").get<std::string>(), mode);
  EXPECT_TRUE(probe.at("errors").empty()) << "the page logged an error: " << probe.at("errors").front().get<std::string>();
  EXPECT_EQ(dom.err.find("Uncaught"), std::string::npos) << dom.err;
  std::printf("[viewer] %s: %.0f x %.0f, %.0f pixels drawn, %.0f changed between t = 0.1 and 0.9, frame %.2f ms\n",
              name.c_str(), probe.at("width").get<double>(), probe.at("height").get<double>(), probe.at("drawn").get<double>(),
              probe.at("changed").get<double>(), probe.at("frameMs").get<double>());

  const std::string png = work + "/" + name + ".png";
  // The screenshot waits for a few frames of virtual time: the page draws on animation frames.
  const auto shot = rmpd::test::runCommand(
      chromium(work, {"--virtual-time-budget=5000", "--screenshot=" + png, "file://" + html + "#t=0.4"}), {{"HOME", work}},
      120.0);
  EXPECT_EQ(shot.exitCode, 0) << shot.err;
  EXPECT_TRUE(fs::exists(png) && fs::file_size(png) > 10000) << png;
  std::printf("[viewer] screenshot %s\n", png.c_str());
}

TEST(Viewer, WallholeInHeadlessChromium) { viewInBrowser("builtin:wallhole", "wallhole", "rigid"); }

TEST(Viewer, Narrow2dBitmapDrawnFlatInHeadlessChromium) { viewInBrowser("builtin:narrow2d", "narrow2d", "bitmap"); }

TEST(Viewer, PruningArmPosedAlongItsPathInHeadlessChromium) { viewInBrowser("builtin:pruning", "pruning", "arm"); }

TEST(Viewer, ApartmentInHeadlessChromium) {
  const std::string cfg = Service::sharedDir() + "/omplapp/3D/Apartment.cfg";
  if (!fs::exists(cfg)) GTEST_SKIP() << "shared OMPL.app problems not found at " << cfg << " (set RMPD_SHARED_DIR)";
  viewInBrowser(cfg, "apartment", "rigid");
}

}  // namespace
