#pragma once

#include <vector>

namespace rmpd {

/** A start and a goal state in OMPL's matrix format (see stateDimension()). */
struct Query {
  std::vector<double> start;
  std::vector<double> goal;
};

}  // namespace rmpd
