#pragma once

#include <ompl/base/StateSpace.h>

#include <cstddef>
#include <vector>

namespace rmpd {

/** The exact values of one state, or of a motion's two end states in order: equal keys mean the
 * same states bit for bit, so a deterministic check of one gives the same answer for the other. */
using StateValues = std::vector<double>;

StateValues stateValues(const ompl::base::StateSpace& space, const ompl::base::State* state);
StateValues motionValues(const ompl::base::StateSpace& space, const ompl::base::State* from,
                         const ompl::base::State* to);

/** Hashes the values' bit patterns, with -0.0 taken as 0.0 so that keys equal as doubles hash equal. */
struct StateValuesHash {
  std::size_t operator()(const StateValues& values) const;
};

}  // namespace rmpd
