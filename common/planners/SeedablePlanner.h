#pragma once

#include <cstdint>

namespace rmpd {

/** A planner whose own random choices (beyond its state samplers, which Problem seeds) come from an
 * RNG it can be given a seed for. The parallel runner seeds every instance through this, so that a
 * request's seed reproduces the run. OMPL's planners keep a private RNG seeded process-wide; they
 * are reproducible only through their samplers. */
class SeedablePlanner {
 public:
  virtual ~SeedablePlanner() = default;
  virtual void setLocalSeed(std::uint64_t seed) = 0;
};

}  // namespace rmpd
