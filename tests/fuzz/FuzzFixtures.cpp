#include "tests/fuzz/FuzzFixtures.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "common/bitmap/BitmapImage.h"
#include "common/core/OccupancyGrid.h"

namespace rmpd::fuzz {

namespace {

namespace fs = std::filesystem;

void writeBoxObj(const fs::path& file, double half) {
  std::ofstream out(file);
  for (int i = 0; i < 8; ++i)
    out << "v " << ((i & 1) ? half : -half) << ' ' << ((i & 2) ? half : -half) << ' ' << ((i & 4) ? half : -half)
        << '\n';
  // Twelve triangles, two per face; OBJ counts vertices from 1.
  const int faces[12][3] = {{1, 3, 2}, {2, 3, 4}, {5, 6, 7}, {6, 8, 7}, {1, 2, 5}, {2, 6, 5},
                            {3, 7, 4}, {4, 7, 8}, {1, 5, 3}, {3, 5, 7}, {2, 4, 6}, {4, 8, 6}};
  for (const auto& f : faces) out << "f " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
}

fs::path writeFixtures() {
  std::string pattern = (fs::temp_directory_path() / "rmpd-fuzz-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    std::perror("rmpd fuzz: cannot create the fixture directory");
    std::abort();
  }
  const fs::path dir(pattern);
  writeBoxObj(dir / "robot.obj", 0.5);
  writeBoxObj(dir / "world.obj", 10.0);
  OccupancyGrid map;
  map.width = 16;
  map.height = 12;
  map.occupied.assign(16 * 12, 0);
  for (int y = 3; y < 9; ++y) map.occupied[static_cast<std::size_t>(y * 16 + 8)] = 1;
  writePgm(map, (dir / "map.pgm").string());
  return dir;
}

}  // namespace

const fs::path& fixtureDirectory() {
  static const fs::path dir = [] {
    const fs::path written = writeFixtures();
    // Removed at exit so that repeated fuzzing runs do not fill /tmp.
    std::atexit([] { std::error_code ec; fs::remove_all(fixtureDirectory(), ec); });
    return written;
  }();
  return dir;
}

bool namesOnlyFixtureFiles(std::string_view text) {
  return text.find('/') == std::string_view::npos && text.find('\\') == std::string_view::npos;
}

void requireMessage(const std::exception& refusal) {
  if (refusal.what() == nullptr || refusal.what()[0] == '\0') {
    std::fprintf(stderr, "rmpd fuzz: an input was refused without a message\n");
    std::abort();
  }
  // For the one who curates the corpus: which seeds are refused, and why.
  static const bool verbose = std::getenv("RMPD_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "refused: %s\n", refusal.what());
}

}  // namespace rmpd::fuzz
