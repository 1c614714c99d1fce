#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "common/bitmap/BitmapImage.h"

namespace fs = std::filesystem;

namespace {

class BitmapImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rmpd_bitmap_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& bytes) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path.string();
  }

  fs::path dir_;
};

// The 3x2 test image used throughout, top row first as images store it:
//   dark  light dark
//   light light dark
// so the grid (row 0 = bottom) is: row 0 = {0, 0, 1}, row 1 = {1, 0, 1}.
void expectTestImage(const rmpd::OccupancyGrid& grid) {
  ASSERT_EQ(grid.width, 3);
  ASSERT_EQ(grid.height, 2);
  EXPECT_EQ(grid.cellSize, 1.0);
  EXPECT_EQ(grid.originX, 0.0);
  EXPECT_EQ(grid.originY, 0.0);
  EXPECT_FALSE(grid.isOccupied(0, 0));
  EXPECT_FALSE(grid.isOccupied(1, 0));
  EXPECT_TRUE(grid.isOccupied(2, 0));
  EXPECT_TRUE(grid.isOccupied(0, 1));
  EXPECT_FALSE(grid.isOccupied(1, 1));
  EXPECT_TRUE(grid.isOccupied(2, 1));
}

TEST_F(BitmapImageTest, AsciiPgmWithCommentsFlipsRows) {
  expectTestImage(
      rmpd::loadBitmapImage(write("a.pgm", "P2\n# a comment\n3 2 # inline\n255\n10 200 127\n128 255 0\n")));
}

TEST_F(BitmapImageTest, BinaryPgm8And16Bit) {
  expectTestImage(rmpd::loadBitmapImage(
      write("b8.pgm", std::string("P5 3 2 255\n") + std::string("\x05\xf0\x10\xff\x80\x00", 6))));
  // 16 bit, big-endian: 0x7fff < 65535/2 is dark, 0x8000 is light.
  const std::string raster(
      "\x00\x01\xff\xff\x7f\xff"
      "\x80\x00\xc0\x00\x00\x00",
      12);
  expectTestImage(rmpd::loadBitmapImage(write("b16.pgm", "P5\n3 2\n65535\n" + raster)));
}

TEST_F(BitmapImageTest, PpmUsesLuminance) {
  // Pure blue (luma 0.114) is dark; pure green (0.587) is light; pure red (0.299) is dark.
  expectTestImage(rmpd::loadBitmapImage(write("a.ppm",
                                              "P3 3 2 255\n0 0 255  0 255 0  255 0 0\n"
                                              "255 255 255  0 255 0  0 0 0\n")));
  const std::string raster(
      "\x00\x00\xff\x00\xff\x00\xff\x00\x00"
      "\xff\xff\xff\x00\xff\x00\x00\x00\x00",
      18);
  expectTestImage(rmpd::loadBitmapImage(write("b.ppm", "P6\n3 2\n255\n" + raster)));
}

TEST_F(BitmapImageTest, PbmAsciiAndPacked) {
  expectTestImage(rmpd::loadBitmapImage(write("a.pbm", "P1\n3 2\n101\n0 0 1\n")));
  // One byte per row: 101xxxxx and 001xxxxx.
  expectTestImage(rmpd::loadBitmapImage(write("b.pbm", std::string("P4\n3 2\n") + "\xa0\x20")));
}

TEST_F(BitmapImageTest, WritePgmRoundTrips) {
  rmpd::OccupancyGrid grid;
  grid.width = 5;
  grid.height = 3;
  grid.occupied = {1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 1, 1, 1, 0, 1};
  const std::string path = (dir_ / "round.pgm").string();
  rmpd::writePgm(grid, path);
  const rmpd::OccupancyGrid back = rmpd::loadBitmapImage(path);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.occupied, grid.occupied);
}

void expectErrorNaming(const std::string& path, const std::string& problem) {
  try {
    rmpd::loadBitmapImage(path);
    FAIL() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << what;
  }
}

TEST_F(BitmapImageTest, BadFilesGiveErrorsNamingTheFile) {
  expectErrorNaming((dir_ / "missing.pgm").string(), "cannot open");
  expectErrorNaming(write("empty.pgm", ""), "not a PBM/PGM/PPM");
  expectErrorNaming(write("text.pgm", "hello world"), "not a PBM/PGM/PPM");
  expectErrorNaming(write("truncated.pgm", std::string("P5 3 2 255\n") + "\x05\xf0"), "truncated");
  expectErrorNaming(write("short.pgm", "P2 3 2 255\n1 2 3 4\n"), "ends before");
  expectErrorNaming(write("range.pgm", "P2 3 2 100\n1 2 3 4 5 101\n"), "exceeds the maximum");
  expectErrorNaming(write("zero.pgm", "P2 0 2 255\n"), "size");
  expectErrorNaming(write("huge.pgm", "P5 100000 100000 255\n"), "size");
  expectErrorNaming(write("maxval.pgm", "P2 1 1 70000\n1\n"), "maximum value");
  expectErrorNaming(write("garbage.pgm", "P2 3 x 255\n"), "expected a number");
  expectErrorNaming(write("bits.pbm", "P1 2 1\n0 2\n"), "neither 0 nor 1");
}

}  // namespace
