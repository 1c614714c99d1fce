// cRMPD's sampler asks the scene for f_clr only up to the cost a candidate would need to matter (the
// batch's cheapest so far, and the costs finish() reads): that must change nothing it returns. The same
// sampler, seed and segments on a scene and on a wrapper of it that always reads f_clr whole
// (Scene's default signedClearanceUpTo) must give the same states, bit for bit, and the same verdicts,
// with the sampler's settings in crmpd-rrt and the paper's (on these spaces, the greedy update).
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateSampler.h>

#include <filesystem>
#include <memory>
#include <string>

#include "common/core/Problem.h"
#include "common/planners/CostAwareFreeStateSampler.h"
#include "common/planners/CrmpdRrt.h"
#include "common/planners/LocalGaussianSampler.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"

namespace fs = std::filesystem;
namespace ob = ompl::base;

namespace rmpd {
namespace {

/** `inner`, but f_clr is always read whole. */
class WholeClearanceScene : public Scene {
 public:
  explicit WholeClearanceScene(std::shared_ptr<const Scene> inner) : inner_(std::move(inner)) {}
  bool isCollisionFree(const ob::State* state) const override { return inner_->isCollisionFree(state); }
  double signedClearance(const ob::State* state) const override { return inner_->signedClearance(state); }
  ob::StateSpacePtr makeStateSpace() const override { return inner_->makeStateSpace(); }

 private:
  std::shared_ptr<const Scene> inner_;
};

using SettingsFor = CostAwareFreeStateSampler::Settings (*)(const ob::SpaceInformationPtr&);

CostAwareFreeStateSampler::Settings crmpdRrtSettings(const ob::SpaceInformationPtr& si) {
  return CrmpdRrt::defaultSamplerSettings(si);
}

CostAwareFreeStateSampler::Settings papersSettings(const ob::SpaceInformationPtr& /*si*/) {
  return {};
}

void expectSameDisplacements(const ProblemPtr& problem, SettingsFor settingsFor) {
  const Problem whole(problem->name(), problem->space(), problem->lowerBounds(), problem->upperBounds(),
                      std::make_shared<WholeClearanceScene>(problem->scene()), problem->defaultQuery(),
                      problem->resolution());
  constexpr std::uint64_t kSeed = 23;
  const auto siBounded = problem->makeSpaceInformation(kSeed);
  const auto siWhole = whole.makeSpaceInformation(kSeed);
  LocalGaussianSampler gaussianBounded(siBounded);
  LocalGaussianSampler gaussianWhole(siWhole);
  CostAwareFreeStateSampler bounded(siBounded, gaussianBounded, settingsFor(siBounded));
  CostAwareFreeStateSampler reference(siWhole, gaussianWhole, settingsFor(siWhole));

  // Segments between valid states, as RMPD's recursion gives the sampler.
  const auto segments = problem->makeSpaceInformation(5);
  auto uniform = segments->allocStateSampler();
  ob::ScopedState<> ps(segments), pg(segments), pm(segments);
  ob::ScopedState<> outBounded(siBounded), outWhole(siWhole);
  int displaced = 0;
  for (int attempt = 0; displaced < 150 && attempt < 20000; ++attempt) {
    uniform->sampleUniform(ps.get());
    uniform->sampleUniformNear(pg.get(), ps.get(), 0.3 * segments->getMaximumExtent());
    if (!segments->isValid(ps.get()) || !segments->isValid(pg.get())) continue;
    segments->getStateSpace()->interpolate(ps.get(), pg.get(), 0.5, pm.get());
    ++displaced;
    const auto a = bounded.displace(ps.get(), pm.get(), pg.get(), outBounded.get(),
                                    ob::plannerNonTerminatingCondition());
    const auto b = reference.displace(ps.get(), pm.get(), pg.get(), outWhole.get(),
                                      ob::plannerNonTerminatingCondition());
    ASSERT_EQ(a, b) << "segment " << displaced;
    ASSERT_EQ(problem->toValues(siBounded, outBounded.get()), whole.toValues(siWhole, outWhole.get()))
        << "segment " << displaced;
  }
  ASSERT_EQ(displaced, 150);
  // The same candidates are ruled out; the bounded sampler may make a few more of them exact later,
  // as its bounds are lower than the reference's whole values.
  EXPECT_EQ(bounded.cost().evaluationsAboveCeiling(), reference.cost().evaluationsAboveCeiling());
  EXPECT_GT(bounded.cost().evaluationsAboveCeiling(), bounded.cost().evaluations() / 10)
      << "the ceilings should rule out a good share of the candidates";
}

class BuiltinBoundedCost : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinBoundedCost, ChangesNoDisplacementOfCrmpdRrtOrOfThePapersSampler) {
  const auto problem = buildProblem(builtinScene(GetParam()));
  expectSameDisplacements(problem, crmpdRrtSettings);
  expectSameDisplacements(problem, papersSettings);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BuiltinBoundedCost, ::testing::Values("wallhole", "cage", "pruning"));

TEST(SharedBoundedCost, ChangesNoDisplacementOnTwistycooler) {
  const fs::path cfg = fs::path(RMPD_SHARED_DIR) / "omplapp" / "3D" / "Twistycooler.cfg";
  if (!fs::exists(cfg)) GTEST_SKIP() << "shared OMPL.app problem not found at " << cfg;
  const auto problem = buildProblem(loadScene(cfg.string()));
  expectSameDisplacements(problem, crmpdRrtSettings);
  expectSameDisplacements(problem, papersSettings);
}

}  // namespace
}  // namespace rmpd
