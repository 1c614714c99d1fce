#include <filesystem>
#include <fstream>
#include <ostream>

#include "client/cli/CliCommands.h"
#include "common/tools/MatrixPathFile.h"
#include "client/cli/SceneSource.h"
#include "client/view/ViewerPage.h"
#include "common/problems/ProblemBuilder.h"
#include "common/tools/PathMetrics.h"

namespace rmpd {

namespace {


/** The path file's states, with its length and q_smt measured here (the file holds states only). */
ViewerPath viewerPath(const Problem& problem, const std::string& file) {
  ViewerPath path;
  path.name = std::filesystem::path(file).filename().string();
  path.states = readMatrixPath(file);
  const auto si = problem.makeSpaceInformation();
  ompl::geometric::PathGeometric geometric(si);
  for (std::size_t i = 0; i < path.states.size(); ++i)
    geometric.append(problem.toState(si, path.states[i], file + ": state " + std::to_string(i + 1)).get());
  path.numbers["length"] = viewerNumber(pathLength(geometric));
  path.numbers["q_smt"] = viewerNumber(smoothnessQsmt(geometric));
  path.numbers["states"] = std::to_string(path.states.size());
  return path;
}

}  // namespace

int runView(const CliArguments& args, std::ostream& out, std::ostream& err) {
  SceneDescription scene;
  std::vector<ViewerPath> paths;
  std::string page;
  try {
    scene = loadSceneSource(args.sceneSpec);
    const ProblemPtr problem = buildProblem(scene);
    for (const auto& file : args.pathFiles) paths.push_back(viewerPath(*problem, file));
    page = viewerHtml(scene, paths);
  } catch (const std::exception& e) {
    err << "rmpd: " << e.what() << '\n';
    return CLI_BAD_INPUT;
  }
  std::ofstream html(args.outFile, std::ios::binary | std::ios::trunc);
  html << page;
  html.close();
  if (!html) {
    err << "rmpd: cannot write " << args.outFile << '\n';
    return CLI_BAD_INPUT;
  }
  out << "wrote " << args.outFile << ": scene " << scene.name << ", " << paths.size() << " path(s)\n";
  return CLI_OK;
}

}  // namespace rmpd
