#pragma once

#include <ompl/base/MotionValidator.h>

namespace rmpd {

/** A motion validator whose answer does not depend on a resolution (e.g. a cell traversal on a
 * bitmap). Proving its motions again would only repeat checks it has made, so
 * ScopedCertifiedMotions keeps it in place of the continuous proof (CertifiedMotions.cpp). */
class ExactMotionValidator : public ompl::base::MotionValidator {
 public:
  using MotionValidator::MotionValidator;
};

}  // namespace rmpd
