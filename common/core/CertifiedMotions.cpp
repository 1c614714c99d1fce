#include "common/core/CertifiedMotions.h"

#include <utility>

#include "common/core/ContinuousMotionValidator.h"
#include "common/core/CountingValidityChecker.h"
#include "common/core/ExactMotionValidator.h"
#include "common/core/MemoizedMotionValidator.h"

namespace ob = ompl::base;

namespace rmpd {

namespace {

// In units of the oracle's length scale (the robot's radius). A distance query capped at a quarter
// of the radius costs a few collision checks and proves a stretch half a radius long; asking for more
// costs as much as an exact distance and proves little more on paths that run close to walls. Below
// 1e-5 of the radius a distance proves nothing: a motion that grazes an obstacle that closely is
// rejected rather than bisected without end.
constexpr double kMaxQueryDistance = 0.25;
constexpr double kContactTolerance = 1e-5;
// What post-processing's own motions keep: a shortcut or smoothed motion that the proof finds within
// 0.5 % of the radius of a wall is rejected as soon as it is found there, instead of being proved in
// ever shorter stretches (the queries a stretch needs grow as the distance shrinks). Such a motion
// leaves no room to execute it, and rejecting it costs only its operator's gain. The planner's own
// motions keep the contact tolerance: one of them that cannot be proved needs a detour. Measured on
// Apartment in docs/certified-motions.md.
constexpr double kGrazingSlack = 0.005;

}  // namespace

ob::MotionValidatorPtr makeCertifyingMotionValidator(ob::SpaceInformation* si) {
  const auto* checker = dynamic_cast<const CountingValidityChecker*>(si->getStateValidityChecker().get());
  if (checker == nullptr) return nullptr;
  if (const ClearanceOracle* oracle = checker->scene()->clearanceOracle()) {
    const double scale = oracle->lengthScale();
    ContinuousMotionValidator::Settings settings;
    settings.margin = checker->margin();
    settings.contactTolerance = kContactTolerance * scale;
    settings.maxQueryDistance = kMaxQueryDistance * scale;
    return std::make_shared<ContinuousMotionValidator>(si, *oracle, settings);
  }
  auto own = si->getMotionValidator();
  if (std::dynamic_pointer_cast<ExactMotionValidator>(own)) return own;
  return nullptr;
}

ScopedCertifiedMotions::ScopedCertifiedMotions(const ob::SpaceInformationPtr& si, bool remember) {
  const ob::MotionValidatorPtr current = si->getMotionValidator();
  ob::MotionValidatorPtr certifying = makeCertifyingMotionValidator(si.get());
  certifying_ = certifying != nullptr;
  // Exact already (bitmaps) or only sampled: the installed validator stays, behind the memory.
  const bool replaces = certifying && certifying != current;
  if (replaces) continuous_ = std::dynamic_pointer_cast<ContinuousMotionValidator>(certifying);
  piecesAreValid_ = continuous_ != nullptr;
  ob::MotionValidatorPtr installed = replaces ? std::move(certifying) : current;
  if (remember) installed = std::make_shared<MemoizedMotionValidator>(si.get(), std::move(installed));
  if (installed == current) return;  // nothing to install
  si_ = si;
  original_ = current;
  if (replaces) replaced_ = current;
  si_->setMotionValidator(installed);
}

void ScopedCertifiedMotions::rejectGrazingMotions() {
  if (continuous_) continuous_->setGrazingSlack(kGrazingSlack * continuous_->oracle().lengthScale());
}

void ScopedCertifiedMotions::stopProvingWhen(const ob::PlannerTerminationCondition& ptc) {
  if (continuous_) continuous_->setStopCondition([ptc] { return ptc(); });
}

ScopedCertifiedMotions::~ScopedCertifiedMotions() {
  if (!si_) return;
  si_->setMotionValidator(original_);
  si_->setup();  // setMotionValidator() marks the SpaceInformation as not set up; nothing else changed
}

}  // namespace rmpd
