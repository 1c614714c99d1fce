#include "common/core/SeededStateSampler.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

namespace rmpd {

namespace {

// OMPL's samplers keep their RNG protected; these subclasses only re-seed it.
template <typename Base>
class Seeded : public Base {
 public:
  Seeded(const ompl::base::StateSpace* space, std::uint64_t seed) : Base(space) {
    this->rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed ^ (seed >> 32)));
  }
};

class SeededCompound : public ompl::base::CompoundStateSampler {
 public:
  SeededCompound(const ompl::base::StateSpace* space, std::uint64_t seed) : CompoundStateSampler(space) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed ^ (seed >> 32)));
  }
};

}  // namespace

std::uint64_t SeededSamplerAllocator::deriveSeed(std::uint64_t seed, std::uint64_t i) {
  std::uint64_t z = seed + (i + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

ompl::base::StateSamplerPtr SeededSamplerAllocator::operator()(const ompl::base::StateSpace* space) {
  return allocate(space);
}

ompl::base::StateSamplerPtr SeededSamplerAllocator::allocate(const ompl::base::StateSpace* space) {
  const std::uint64_t seed = deriveSeed(seed_, next_.fetch_add(1));
  namespace ob = ompl::base;
  if (space->isCompound()) {
    const auto* compound = space->as<ob::CompoundStateSpace>();
    auto sampler = std::make_shared<SeededCompound>(space, seed);
    for (unsigned i = 0; i < compound->getSubspaceCount(); ++i)
      sampler->addSampler(allocate(compound->getSubspace(i).get()), compound->getSubspaceWeight(i));
    return sampler;
  }
  switch (space->getType()) {
    case ob::STATE_SPACE_REAL_VECTOR:
      return std::make_shared<Seeded<ob::RealVectorStateSampler>>(space, seed);
    case ob::STATE_SPACE_SO2:
      return std::make_shared<Seeded<ob::SO2StateSampler>>(space, seed);
    case ob::STATE_SPACE_SO3:
      return std::make_shared<Seeded<ob::SO3StateSampler>>(space, seed);
    default:
      return space->allocDefaultStateSampler();
  }
}

void installSeededSamplers(ompl::base::StateSpace& space, std::uint64_t seed) {
  auto allocator = std::make_shared<SeededSamplerAllocator>(seed);
  space.setStateSamplerAllocator(
      [allocator](const ompl::base::StateSpace* s) { return (*allocator)(s); });
}

}  // namespace rmpd
