#pragma once

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include <atomic>
#include <cstdint>
#include <memory>

namespace rmpd {

/** Allocates OMPL's own state samplers for R^n, SO(2), SO(3) and their compounds (SE2, SE3), each
 * with a local seed drawn from one deterministic sequence.
 *
 * Why: OMPL seeds every sampler from one process-wide generator, so with several planner instances
 * on several threads the seeds each instance gets depend on thread timing. Installing this allocator
 * on an instance's own state space makes that instance's sampling a function of its seed alone.
 * Thread safe (PRM allocates samplers from two threads). */
class SeededSamplerAllocator {
 public:
  explicit SeededSamplerAllocator(std::uint64_t seed) : seed_(seed) {}

  ompl::base::StateSamplerPtr operator()(const ompl::base::StateSpace* space);

  /** The i-th seed of the sequence that starts at `seed` (splitmix64): well spread even for
   * consecutive request seeds. */
  static std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t i);

 private:
  ompl::base::StateSamplerPtr allocate(const ompl::base::StateSpace* space);

  std::uint64_t seed_;
  std::atomic<std::uint64_t> next_{0};
};

/** Installs a SeededSamplerAllocator on `space` (shared by its copies of the allocator). */
void installSeededSamplers(ompl::base::StateSpace& space, std::uint64_t seed);

}  // namespace rmpd
