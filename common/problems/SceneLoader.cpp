#include "common/problems/SceneLoader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "common/bitmap/BitmapImage.h"
#include "common/bitmap/Narrow2dMap.h"
#include "common/problems/BuiltinScenes.h"
#include "common/problems/OmplAppConfig.h"
#include "common/problems/PruningScene.h"

namespace rmpd {

namespace {

constexpr const char* kBuiltinPrefix = "builtin:";

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// The centre of the free cell nearest to corner cell (cx, cy), in world coordinates.
std::vector<double> freeCellNear(const OccupancyGrid& g, int cx, int cy, const std::string& path) {
  long best = std::numeric_limits<long>::max();
  int bx = -1, by = -1;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (g.isOccupied(x, y)) continue;
      const long d = static_cast<long>(x - cx) * (x - cx) + static_cast<long>(y - cy) * (y - cy);
      if (d < best) {
        best = d;
        bx = x;
        by = y;
      }
    }
  if (bx < 0) throw std::invalid_argument("bitmap '" + path + "' has no free cell");
  return {g.originX + (bx + 0.5) * g.cellSize, g.originY + (by + 0.5) * g.cellSize};
}

SceneDescription loadBitmapScene(const std::string& path) {
  SceneDescription scene;
  scene.name = std::filesystem::path(path).stem().string();
  scene.space = SpaceKind::R2;
  scene.bitmap = loadBitmapImage(path);
  const OccupancyGrid& g = scene.bitmap;
  // From corner to corner: the free cells nearest the bottom-left and the top-right corners.
  scene.defaultQuery = Query{freeCellNear(g, 0, 0, path), freeCellNear(g, g.width - 1, g.height - 1, path)};
  scene.validate();
  return scene;
}

}  // namespace

std::vector<std::string> builtinSceneNames() {
  return {"narrow2d", "wallhole", "corridor", "cage", "pruning"};
}

SceneDescription builtinScene(const std::string& name) {
  if (name == "narrow2d") return makeNarrow2dScene();
  if (name == "wallhole") return makeWallholeScene();
  if (name == "corridor") return makeCorridorScene();
  if (name == "cage") return makeCageScene();
  if (name == "pruning") return makePruningScene();
  std::string known;
  for (const auto& n : builtinSceneNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown built-in scene '" + name + "' (known: " + known + ")");
}

SceneDescription loadScene(const std::string& spec) {
  if (spec.rfind(kBuiltinPrefix, 0) == 0)
    return builtinScene(spec.substr(std::char_traits<char>::length(kBuiltinPrefix)));
  const auto names = builtinSceneNames();
  if (std::find(names.begin(), names.end(), spec) != names.end()) return builtinScene(spec);

  const std::string extension = lowerCase(std::filesystem::path(spec).extension().string());
  if (extension == ".cfg") return loadOmplAppConfig(spec);
  if (extension == ".pgm" || extension == ".ppm" || extension == ".pbm") return loadBitmapScene(spec);
  std::error_code ec;
  if (!std::filesystem::exists(spec, ec))
    throw std::runtime_error("scene '" + spec + "' is neither a built-in scene nor an existing file");
  throw std::invalid_argument(
      "scene file '" + spec +
      "' is of an unknown kind (expected an OMPL.app .cfg or a .pgm/.ppm/.pbm bitmap)");
}

}  // namespace rmpd
