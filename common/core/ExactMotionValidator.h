#pragma once

#include <ompl/base/MotionValidator.h>

namespace rmpd {

/** A motion validator whose answer does not depend on a resolution (e.g. a cell traversal on a
 * bitmap). Refining it would only repeat checks it has made, so RefinedMotionValidator leaves it
 * alone. */
class ExactMotionValidator : public ompl::base::MotionValidator {
 public:
  using MotionValidator::MotionValidator;
};

}  // namespace rmpd
