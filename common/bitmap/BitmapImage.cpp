#include "common/bitmap/BitmapImage.h"

#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace rmpd {

namespace {

// Same limit as OccupancyGrid::validate(), checked here first so that a corrupt header cannot make
// us allocate gigabytes before the size is rejected.
constexpr long kMaxSide = 16384;

/** A cursor over the file's bytes that knows Netpbm's header syntax: whitespace-separated decimal
 * numbers, with '#' comments running to the end of the line. */
class NetpbmReader {
 public:
  NetpbmReader(std::string_view data, const std::string& path) : data_(data), path_(path) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error("bitmap '" + path_ + "': " + problem);
  }

  void skipSeparators() {
    while (pos_ < data_.size()) {
      const char c = data_[pos_];
      if (c == '#') {
        while (pos_ < data_.size() && data_[pos_] != '\n' && data_[pos_] != '\r') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  long readNumber(const char* what) {
    skipSeparators();
    if (pos_ >= data_.size()) fail(std::string("ends before the ") + what);
    if (!std::isdigit(static_cast<unsigned char>(data_[pos_])))
      fail(std::string("expected a number for the ") + what + " at byte " + std::to_string(pos_));
    long value = 0;
    while (pos_ < data_.size() && std::isdigit(static_cast<unsigned char>(data_[pos_]))) {
      value = value * 10 + (data_[pos_] - '0');
      if (value > std::numeric_limits<int>::max()) fail(std::string("the ") + what + " is too large");
      ++pos_;
    }
    return value;
  }

  /** One P1 pixel: a single '0' or '1' digit; P1 allows them without separators. */
  int readBit() {
    skipSeparators();
    if (pos_ >= data_.size()) fail("pixel data is truncated");
    const char c = data_[pos_++];
    if (c != '0' && c != '1') fail("P1 pixel is neither 0 nor 1 at byte " + std::to_string(pos_ - 1));
    return c - '0';
  }

  /** The raster of a binary image starts after exactly one whitespace byte following the header. */
  void endBinaryHeader() {
    if (pos_ >= data_.size() || !std::isspace(static_cast<unsigned char>(data_[pos_])))
      fail("no whitespace between the header and the binary pixel data");
    ++pos_;
  }

  std::string_view binary(std::size_t bytes) {
    if (data_.size() - pos_ < bytes)
      fail("pixel data is truncated: " + std::to_string(bytes) + " bytes expected, " +
           std::to_string(data_.size() - pos_) + " present");
    const std::string_view raster = data_.substr(pos_, bytes);
    pos_ += bytes;
    return raster;
  }

 private:
  std::string_view data_;
  const std::string& path_;
  std::size_t pos_ = 2;  // after the magic number
};

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("bitmap '" + path + "': cannot open the file (missing or unreadable)");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("bitmap '" + path + "': read error");
  return data;
}

}  // namespace

OccupancyGrid loadBitmapImage(const std::string& path) { return bitmapImageFromBytes(readWholeFile(path), path); }

OccupancyGrid bitmapImageFromBytes(std::string_view data, const std::string& path) {
  if (data.size() < 2 || data[0] != 'P' || data[1] < '1' || data[1] > '6')
    throw std::runtime_error("bitmap '" + path + "': not a PBM/PGM/PPM image (no P1..P6 magic number)");
  const int format = data[1] - '0';
  const bool ascii = format <= 3;
  const bool bitmap = format == 1 || format == 4;
  const int channels = (format == 3 || format == 6) ? 3 : 1;

  NetpbmReader reader(data, path);
  const long width = reader.readNumber("width");
  const long height = reader.readNumber("height");
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    reader.fail("size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1.." +
                std::to_string(kMaxSide));
  long maxValue = 1;
  if (!bitmap) {
    maxValue = reader.readNumber("maximum value");
    if (maxValue < 1 || maxValue > 65535)
      reader.fail("maximum value " + std::to_string(maxValue) + " is outside 1..65535");
  }

  // Every sample takes at least one byte (a digit of an ASCII image, P1's without separators; a byte
  // or two of a binary one), P4 packs eight pixels a byte: a header that promises more than the data
  // can hold is refused before the grid is allocated, so that a few bytes cannot make us allocate a
  // quarter gigabyte.
  const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t bytesPerSample = ascii || maxValue < 256 ? 1 : 2;
  const std::size_t leastBytes = format == 4 ? static_cast<std::size_t>((width + 7) / 8) * static_cast<std::size_t>(height)
                                             : pixels * static_cast<std::size_t>(channels) * bytesPerSample;
  if (data.size() < leastBytes)
    reader.fail("pixel data is truncated: " + std::to_string(width) + "x" + std::to_string(height) +
                " pixels need at least " + std::to_string(leastBytes) + " bytes, the image has " +
                std::to_string(data.size()));

  OccupancyGrid grid;
  grid.width = static_cast<int>(width);
  grid.height = static_cast<int>(height);
  grid.occupied.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  // Images store the top row first; the grid's row 0 is the bottom one.
  auto cell = [&](long x, long yFromTop) -> std::uint8_t& {
    return grid.occupied[static_cast<std::size_t>(height - 1 - yFromTop) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)];
  };

  if (format == 4) {
    // Packed bits, most significant first, each row padded to whole bytes; 1 is black.
    const std::size_t rowBytes = static_cast<std::size_t>((width + 7) / 8);
    reader.endBinaryHeader();
    const std::string_view raster = reader.binary(rowBytes * static_cast<std::size_t>(height));
    for (long y = 0; y < height; ++y)
      for (long x = 0; x < width; ++x) {
        const auto byte = static_cast<unsigned char>(raster[static_cast<std::size_t>(y) * rowBytes + x / 8]);
        cell(x, y) = (byte >> (7 - x % 8)) & 1u;
      }
    return grid;
  }
  if (format == 1) {
    for (long y = 0; y < height; ++y)
      for (long x = 0; x < width; ++x) cell(x, y) = static_cast<std::uint8_t>(reader.readBit());
    return grid;
  }

  const int sampleBytes = maxValue < 256 ? 1 : 2;
  std::string_view raster;
  if (!ascii) {
    reader.endBinaryHeader();
    raster = reader.binary(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * channels *
                           sampleBytes);
  }
  std::size_t next = 0;  // sample index into the binary raster
  auto sample = [&]() -> long {
    long value = 0;
    if (ascii) {
      value = reader.readNumber("pixel value");
    } else {
      value = static_cast<unsigned char>(raster[next * sampleBytes]);
      if (sampleBytes == 2) value = value * 256 + static_cast<unsigned char>(raster[next * sampleBytes + 1]);
      ++next;
    }
    if (value > maxValue)
      reader.fail("pixel value " + std::to_string(value) + " exceeds the maximum value " +
                  std::to_string(maxValue));
    return value;
  };
  for (long y = 0; y < height; ++y)
    for (long x = 0; x < width; ++x) {
      bool dark = false;
      if (channels == 1) {
        dark = 2 * sample() < maxValue;
      } else {
        // Rec. 601 luma in thousandths, compared with half of the maximum value.
        const long r = sample(), g = sample(), b = sample();
        dark = 299 * r + 587 * g + 114 * b < 500 * maxValue;
      }
      cell(x, y) = dark ? 1 : 0;
    }
  return grid;
}

void writePgm(const OccupancyGrid& grid, const std::string& path) {
  grid.validate("bitmap '" + path + "'");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("bitmap '" + path + "': cannot open the file for writing");
  out << "P5\n" << grid.width << ' ' << grid.height << "\n255\n";
  std::string row(static_cast<std::size_t>(grid.width), '\0');
  for (int y = grid.height - 1; y >= 0; --y) {
    for (int x = 0; x < grid.width; ++x)
      row[static_cast<std::size_t>(x)] = grid.isOccupied(x, y) ? '\0' : '\xff';
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
  if (!out.flush()) throw std::runtime_error("bitmap '" + path + "': write error");
}

}  // namespace rmpd
