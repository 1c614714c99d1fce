#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/State.h>

namespace rmpd {

/** What a MidpointSampler knows of the validity of the state it returns. */
enum class CandidateValidity { VALID, INVALID, UNCHECKED };

/** The step of RMPD that replaces a colliding mid-point (Algorithm 1, line 7): RMPD's
 * GaussianFreeStateSampler or cRMPD's CostAwareFreeStateSampler. */
class MidpointSampler {
 public:
  virtual ~MidpointSampler() = default;

  /** Writes into `out` a replacement for the colliding mid-point `pm` of the segment (ps, pg) and says
   * whether it has been validated. `out` is a state of the same space, distinct from the inputs.
   * Returns promptly (with whatever candidate it holds) once `ptc` fires. */
  virtual CandidateValidity displace(const ompl::base::State* ps, const ompl::base::State* pm,
                                     const ompl::base::State* pg, ompl::base::State* out,
                                     const ompl::base::PlannerTerminationCondition& ptc) = 0;
};

}  // namespace rmpd
