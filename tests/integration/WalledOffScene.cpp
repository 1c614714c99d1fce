#include "tests/integration/WalledOffScene.h"

namespace rmpd::test {

SceneDescription walledOffScene() {
  SceneDescription scene;
  scene.name = "walled-off";
  scene.space = SpaceKind::R2;
  scene.bitmap.width = 64;
  scene.bitmap.height = 64;
  scene.bitmap.cellSize = 0.25;
  scene.bitmap.occupied.assign(64 * 64, 0);
  for (int y = 0; y < 64; ++y) scene.bitmap.occupied[static_cast<std::size_t>(y) * 64 + 32] = 1;
  scene.defaultQuery = Query{{2.0, 8.0}, {14.0, 8.0}};
  return scene;
}

}  // namespace rmpd::test
