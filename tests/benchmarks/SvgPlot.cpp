#include "tests/benchmarks/SvgPlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>

#include "tests/benchmarks/PlannerSummary.h"

namespace rmpd::bench {

namespace {

// Distinct, colour-blind-friendly colours (Okabe-Ito, then Tableau).
const std::vector<std::string> kColours = {"#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7",
                                           "#56B4E9", "#F0E442", "#000000", "#8C564B", "#7F7F7F"};

const std::string& colour(std::size_t index) { return kColours[index % kColours.size()]; }

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

std::string label(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

/** A value axis mapped onto [bottom, top] pixels, logarithmic when the values span decades. */
struct Axis {
  double low = 0.0;
  double high = 1.0;
  bool logarithmic = false;
  double bottom = 0.0;
  double top = 0.0;

  double pixel(double value) const {
    const double a = logarithmic ? std::log10(low) : low;
    const double b = logarithmic ? std::log10(high) : high;
    const double v = logarithmic ? std::log10(std::max(value, low)) : value;
    return bottom + (v - a) / (b - a) * (top - bottom);
  }

  std::vector<double> ticks() const {
    std::vector<double> result;
    if (logarithmic) {
      for (double t = std::pow(10.0, std::floor(std::log10(low))); t <= high * 1.0001; t *= 10.0)
        if (t >= low * 0.9999) result.push_back(t);
      return result;
    }
    const double raw = (high - low) / 5.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0})
      if (m * magnitude >= raw) {
        step = m * magnitude;
        break;
      }
    for (double t = std::ceil(low / step) * step; t <= high + step * 1e-9; t += step) result.push_back(t);
    return result;
  }
};

Axis makeAxis(const std::vector<std::vector<double>>& series, double bottom, double top) {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const auto& values : series)
    for (double v : values) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  Axis axis;
  axis.bottom = bottom;
  axis.top = top;
  if (!std::isfinite(low)) return axis;  // nothing solved: an empty frame
  if (low > 0.0 && high / low > 20.0) {
    axis.logarithmic = true;
    axis.low = std::pow(10.0, std::floor(std::log10(low)));
    axis.high = std::pow(10.0, std::ceil(std::log10(high)));
    return axis;
  }
  const double margin = high > low ? 0.08 * (high - low) : std::max(0.05 * std::abs(high), 1e-6);
  axis.low = std::max(0.0, low - margin);
  axis.high = high + margin;
  return axis;
}

void boxPanel(std::ostringstream& svg, double x0, double y0, double width, double height, const std::string& title,
              const std::vector<std::string>& names, const std::vector<std::vector<double>>& series,
              const std::vector<unsigned>& runs) {
  const double left = x0 + 70, right = x0 + width - 10, top = y0 + 30, bottom = y0 + height - 45;
  const Axis axis = makeAxis(series, bottom, top);
  svg << "<text x=\"" << num(x0 + width / 2) << "\" y=\"" << num(y0 + 18)
      << "\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">" << escape(title)
      << (axis.logarithmic ? " (log scale)" : "") << "</text>\n";
  svg << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(right - left) << "\" height=\""
      << num(bottom - top) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (double t : axis.ticks()) {
    const double y = axis.pixel(t);
    svg << "<line x1=\"" << num(left) << "\" x2=\"" << num(right) << "\" y1=\"" << num(y) << "\" y2=\"" << num(y)
        << "\" stroke=\"#ddd\"/>\n";
    svg << "<text x=\"" << num(left - 6) << "\" y=\"" << num(y + 4) << "\" text-anchor=\"end\" font-size=\"11\">"
        << label(t) << "</text>\n";
  }
  const double slot = (right - left) / std::max<std::size_t>(names.size(), 1);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double cx = left + slot * (i + 0.5);
    const double half = std::min(slot * 0.3, 30.0);
    std::vector<double> values = series[i];
    std::sort(values.begin(), values.end());
    svg << "<text x=\"" << num(cx) << "\" y=\"" << num(bottom + 16) << "\" text-anchor=\"middle\" font-size=\"12\">"
        << escape(names[i]) << "</text>\n";
    svg << "<text x=\"" << num(cx) << "\" y=\"" << num(bottom + 31)
        << "\" text-anchor=\"middle\" font-size=\"10\" fill=\"#666\">" << values.size() << "/" << runs[i]
        << " solved</text>\n";
    if (values.empty()) {
      svg << "<text x=\"" << num(cx) << "\" y=\"" << num((top + bottom) / 2)
          << "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#999\">no solution</text>\n";
      continue;
    }
    const double q1 = quantileSorted(values, 0.25), q2 = quantileSorted(values, 0.5), q3 = quantileSorted(values, 0.75);
    const double iqr = q3 - q1;
    double whiskerLow = q1, whiskerHigh = q3;
    for (double v : values)
      if (v >= q1 - 1.5 * iqr) {
        whiskerLow = v;
        break;
      }
    for (auto it = values.rbegin(); it != values.rend(); ++it)
      if (*it <= q3 + 1.5 * iqr) {
        whiskerHigh = *it;
        break;
      }
    const std::string& c = colour(i);
    svg << "<line x1=\"" << num(cx) << "\" x2=\"" << num(cx) << "\" y1=\"" << num(axis.pixel(whiskerLow))
        << "\" y2=\"" << num(axis.pixel(whiskerHigh)) << "\" stroke=\"" << c << "\"/>\n";
    for (double w : {whiskerLow, whiskerHigh})
      svg << "<line x1=\"" << num(cx - half / 2) << "\" x2=\"" << num(cx + half / 2) << "\" y1=\"" << num(axis.pixel(w))
          << "\" y2=\"" << num(axis.pixel(w)) << "\" stroke=\"" << c << "\"/>\n";
    const double boxTop = axis.pixel(q3), boxBottom = axis.pixel(q1);
    svg << "<rect x=\"" << num(cx - half) << "\" y=\"" << num(boxTop) << "\" width=\"" << num(2 * half)
        << "\" height=\"" << num(std::max(boxBottom - boxTop, 1.0)) << "\" fill=\"" << c
        << "\" fill-opacity=\"0.35\" stroke=\"" << c << "\"/>\n";
    svg << "<line x1=\"" << num(cx - half) << "\" x2=\"" << num(cx + half) << "\" y1=\"" << num(axis.pixel(q2))
        << "\" y2=\"" << num(axis.pixel(q2)) << "\" stroke=\"" << c << "\" stroke-width=\"2.5\"/>\n";
    for (double v : values)
      if (v < whiskerLow || v > whiskerHigh)
        svg << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(axis.pixel(v)) << "\" r=\"2.5\" fill=\"none\" stroke=\""
            << c << "\"/>\n";
  }
}

void mapPanel(std::ostringstream& svg, double x0, double y0, double size, const OccupancyGrid& grid,
              const std::optional<Query>& query, const std::vector<PlannerRuns>& planners) {
  const double worldWidth = grid.width * grid.cellSize, worldHeight = grid.height * grid.cellSize;
  const double scale = size / std::max(worldWidth, worldHeight);
  const double mapHeight = worldHeight * scale;
  const auto px = [&](double x) { return x0 + (x - grid.originX) * scale; };
  const auto py = [&](double y) { return y0 + mapHeight - (y - grid.originY) * scale; };

  svg << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << num(worldWidth * scale)
      << "\" height=\"" << num(mapHeight) << "\" fill=\"#fff\" stroke=\"#444\"/>\n";
  // Runs of occupied cells per row keep the file small even for large bitmaps.
  svg << "<g fill=\"#333\" shape-rendering=\"crispEdges\">\n";
  for (int iy = 0; iy < grid.height; ++iy) {
    int ix = 0;
    while (ix < grid.width) {
      if (!grid.isOccupied(ix, iy)) {
        ++ix;
        continue;
      }
      const int first = ix;
      while (ix < grid.width && grid.isOccupied(ix, iy)) ++ix;
      const double x = grid.originX + first * grid.cellSize, y = grid.originY + (iy + 1) * grid.cellSize;
      svg << "<rect x=\"" << num(px(x)) << "\" y=\"" << num(py(y)) << "\" width=\""
          << num((ix - first) * grid.cellSize * scale) << "\" height=\"" << num(grid.cellSize * scale + 0.02)
          << "\"/>\n";
    }
  }
  svg << "</g>\n";

  double legendY = y0 + 10;
  for (std::size_t i = 0; i < planners.size(); ++i) {
    const RunRecord* best = nullptr;
    for (const auto& run : planners[i].runs)
      if (run.solved && run.path.size() >= 2 && (!best || run.length < best->length)) best = &run;
    const double lx = x0 + worldWidth * scale + 20;
    svg << "<line x1=\"" << num(lx) << "\" x2=\"" << num(lx + 24) << "\" y1=\"" << num(legendY) << "\" y2=\""
        << num(legendY) << "\" stroke=\"" << colour(i) << "\" stroke-width=\"3\"/>\n";
    svg << "<text x=\"" << num(lx + 30) << "\" y=\"" << num(legendY + 4) << "\" font-size=\"12\">"
        << escape(planners[i].name) << (best ? " (length " + label(std::round(best->length * 1000) / 1000) + ")" : " (no solution)")
        << "</text>\n";
    legendY += 20;
    if (!best) continue;
    svg << "<polyline fill=\"none\" stroke=\"" << colour(i) << "\" stroke-width=\"2\" stroke-opacity=\"0.85\" points=\"";
    for (const auto& state : best->path) svg << num(px(state[0])) << "," << num(py(state[1])) << " ";
    svg << "\"/>\n";
  }
  if (query && query->start.size() >= 2 && query->goal.size() >= 2) {
    svg << "<circle cx=\"" << num(px(query->start[0])) << "\" cy=\"" << num(py(query->start[1]))
        << "\" r=\"5\" fill=\"#2ca02c\" stroke=\"#000\"/>\n";
    svg << "<circle cx=\"" << num(px(query->goal[0])) << "\" cy=\"" << num(py(query->goal[1]))
        << "\" r=\"5\" fill=\"#d62728\" stroke=\"#000\"/>\n";
  }
}

}  // namespace

std::string renderSvgPlot(const PlotInput& input) {
  const double width = std::max<double>(900.0, 110.0 * input.planners.size() + 90.0);
  const double panelHeight = 340.0;
  const double mapSize = 600.0;
  const bool withMap = input.bitmap && !input.bitmap->empty();
  const double height = 50 + 2 * panelHeight + (withMap ? mapSize + 60 : 0);

  std::vector<std::string> names;
  std::vector<std::vector<double>> times, lengths;
  std::vector<unsigned> runs;
  for (const auto& planner : input.planners) {
    names.push_back(planner.name);
    runs.push_back(static_cast<unsigned>(planner.runs.size()));
    times.emplace_back();
    lengths.emplace_back();
    for (const auto& run : planner.runs)
      if (run.solved) {
        times.back().push_back(run.time);
        lengths.back().push_back(run.length);
      }
  }

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\"" << num(height)
      << "\" viewBox=\"0 0 " << num(width) << " " << num(height) << "\" font-family=\"sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n"
      << "<text x=\"" << num(width / 2) << "\" y=\"28\" text-anchor=\"middle\" font-size=\"18\">"
      << escape(input.title) << "</text>\n";
  boxPanel(svg, 0, 45, width, panelHeight,
           "time to first solution + post-processing (s), solved runs; limit " + label(input.timeLimit) + " s",
           names, times, runs);
  boxPanel(svg, 0, 45 + panelHeight, width, panelHeight, "post-processed path length, solved runs", names, lengths,
           runs);
  if (withMap) {
    svg << "<text x=\"80\" y=\"" << num(45 + 2 * panelHeight + 22)
        << "\" font-size=\"15\" font-weight=\"bold\">shortest post-processed path of each planner</text>\n";
    mapPanel(svg, 80, 45 + 2 * panelHeight + 35, mapSize, *input.bitmap, input.query, input.planners);
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace rmpd::bench
