#include "tests/benchmarks/HtmlPlot.h"

#include <sstream>

#include "client/view/ViewerPage.h"

namespace rmpd::bench {

namespace {


/** `text` as an HTML attribute value in double quotes. */
std::string attribute(const std::string& text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

/** The shortest solved run of each planner, as a viewer path. */
std::vector<ViewerPath> bestPaths(const std::vector<PlannerRuns>& planners) {
  std::vector<ViewerPath> paths;
  for (const auto& planner : planners) {
    const RunRecord* best = nullptr;
    for (const auto& run : planner.runs)
      if (run.solved && !run.path.empty() && (best == nullptr || run.length < best->length)) best = &run;
    if (best == nullptr) continue;
    ViewerPath path;
    path.name = planner.name;
    path.states = best->path;
    path.numbers["length"] = viewerNumber(best->length);
    path.numbers["q_smt"] = viewerNumber(best->qsmt);
    path.numbers["time (s)"] = viewerNumber(best->time);
    path.numbers["#CC"] = std::to_string(best->collisionChecks);
    paths.push_back(std::move(path));
  }
  return paths;
}

}  // namespace

std::string renderHtmlPlot(const PlotInput& input, const SceneDescription& scene) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << input.title
       << "</title>\n<style>body { font: 14px sans-serif; margin: 16px; } iframe { width: 100%; height: 640px; "
          "border: 1px solid #ccc; }</style></head>\n<body>\n<h2>"
       << input.title << "</h2>\n"
       << renderSvgPlot(input) << '\n';
  // The viewer draws rigid bodies and arms; bitmaps are in the SVG already.
  if (scene.space != SpaceKind::R2) {
    const std::vector<ViewerPath> paths = bestPaths(input.planners);
    if (!paths.empty())
      html << "<h3>The shortest path of each planner (pick one in the viewer)</h3>\n<iframe srcdoc=\""
           << attribute(viewerHtml(scene, paths)) << "\"></iframe>\n";
  }
  html << "</body></html>\n";
  return html.str();
}

}  // namespace rmpd::bench
