// rmpd-render SCENE PATH_FILE OUT.svg [--title TEXT]
// Draws a path (OMPL matrix format, e.g. from `rmpd plan --out`) in its scene (a `scene put`
// argument: builtin:NAME, FILE.cfg, FILE.pbtxt) as SVG. Used by deploy/demo.sh.
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "common/tools/MatrixPathFile.h"
#include "client/cli/SceneSource.h"
#include "client/render/PathSvg.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string title;
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == "--title") {
      title = args[i + 1];
      args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
      break;
    }
  }
  if (args.size() != 3) {
    std::cerr << "usage: rmpd-render SCENE PATH_FILE OUT.svg [--title TEXT]\n"
                 "  SCENE: builtin:NAME, FILE.cfg or FILE.pbtxt; PATH_FILE: OMPL matrix format\n";
    return 2;
  }
  try {
    const rmpd::SceneDescription scene = rmpd::loadSceneSource(args[0]);
    const auto path = rmpd::readMatrixPath(args[1]);
    if (title.empty()) title = scene.name + ": " + std::to_string(path.size()) + " states";
    const std::string svg = rmpd::renderPathSvg(scene, path, title);
    std::ofstream out(args[2]);
    out << svg;
    out.flush();
    if (!out) {
      std::cerr << "rmpd-render: cannot write '" << args[2] << "'\n";
      return 3;
    }
  } catch (const std::exception& e) {
    std::cerr << "rmpd-render: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
