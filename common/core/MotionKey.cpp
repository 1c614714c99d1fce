#include "common/core/MotionKey.h"

#include <bit>
#include <cstdint>

namespace rmpd {

StateValues stateValues(const ompl::base::StateSpace& space, const ompl::base::State* state) {
  StateValues values;
  space.copyToReals(values, state);
  return values;
}

StateValues motionValues(const ompl::base::StateSpace& space, const ompl::base::State* from,
                         const ompl::base::State* to) {
  StateValues values = stateValues(space, from);
  StateValues second = stateValues(space, to);
  values.insert(values.end(), second.begin(), second.end());
  return values;
}

std::size_t StateValuesHash::operator()(const StateValues& values) const {
  // FNV-1a over 64-bit words: the values are few (at most 14 for an SE(3) motion).
  std::uint64_t hash = 14695981039346656037ull;
  for (double v : values) {
    if (v == 0.0) v = 0.0;
    hash ^= std::bit_cast<std::uint64_t>(v);
    hash *= 1099511628211ull;
  }
  return static_cast<std::size_t>(hash ^ (hash >> 32));
}

}  // namespace rmpd
