#pragma once

#include <string>
#include <vector>

#include "common/core/SceneDescription.h"
#include "tests/benchmarks/SvgPlot.h"

namespace rmpd::bench {

/** `--plot FILE.html`: the SVG plot's box plots (renderSvgPlot) in a page, and for a 3D problem the
 * shortest post-processed path of each planner in the viewer (rmpd view's page, in a frame of its
 * own), with its planner, length, q_smt and checks beside it. Opens from disk with no network. */
std::string renderHtmlPlot(const PlotInput& input, const SceneDescription& scene);

}  // namespace rmpd::bench
