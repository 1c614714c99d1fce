#include "common/arms/JointSpace.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <cmath>

namespace rmpd {

namespace ob = ompl::base;

namespace {

class ArmValidityChecker : public ob::StateValidityChecker {
 public:
  ArmValidityChecker(const ob::SpaceInformationPtr& si, std::shared_ptr<const ArmCollisionChecker> checker)
      : ob::StateValidityChecker(si), checker_(std::move(checker)) {}

  bool isValid(const ob::State* state) const override {
    return si_->satisfiesBounds(state) && checker_->isValid(jointValues(*si_->getStateSpace(), state));
  }

 private:
  std::shared_ptr<const ArmCollisionChecker> checker_;
};

}  // namespace

ob::StateSpacePtr makeJointSpace(const ArmModel& arm) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (const ArmJoint& joint : arm.joints()) {
    if (joint.type == ArmJointType::CONTINUOUS) {
      space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
      continue;
    }
    auto axis = std::make_shared<ob::RealVectorStateSpace>(1);
    axis->setBounds(joint.lower, joint.upper);
    space->addSubspace(axis, 1.0);
  }
  space->lock();
  return space;
}

std::vector<double> jointValues(const ob::StateSpace& space, const ob::State* state) {
  const auto& compound = static_cast<const ob::CompoundStateSpace&>(space);
  const auto* values = state->as<ob::CompoundState>();
  std::vector<double> out(compound.getSubspaceCount());
  for (unsigned i = 0; i < compound.getSubspaceCount(); ++i) {
    const ob::State* part = values->components[i];
    out[i] = compound.getSubspace(i)->getType() == ob::STATE_SPACE_SO2 ? part->as<ob::SO2StateSpace::StateType>()->value
                                                                      : part->as<ob::RealVectorStateSpace::StateType>()->values[0];
  }
  return out;
}

void setJointValues(const ob::StateSpace& space, ob::State* state, const std::vector<double>& values) {
  const auto& compound = static_cast<const ob::CompoundStateSpace&>(space);
  auto* parts = state->as<ob::CompoundState>();
  for (unsigned i = 0; i < compound.getSubspaceCount() && i < values.size(); ++i) {
    if (compound.getSubspace(i)->getType() == ob::STATE_SPACE_SO2) {
      auto* angle = parts->components[i]->as<ob::SO2StateSpace::StateType>();
      angle->value = values[i];
      compound.getSubspace(i)->enforceBounds(angle);
    } else {
      parts->components[i]->as<ob::RealVectorStateSpace::StateType>()->values[0] = values[i];
    }
  }
}

ob::SpaceInformationPtr makeArmSpaceInformation(std::shared_ptr<const ArmCollisionChecker> checker, double resolution) {
  auto si = std::make_shared<ob::SpaceInformation>(makeJointSpace(checker->arm()));
  si->setStateValidityChecker(std::make_shared<ArmValidityChecker>(si, std::move(checker)));
  si->setStateValidityCheckingResolution(resolution);
  si->setup();
  return si;
}

}  // namespace rmpd
