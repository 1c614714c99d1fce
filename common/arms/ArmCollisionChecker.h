#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "common/arms/ArmModel.h"
#include "common/core/TriangleMesh.h"
#include "common/geometry/FclModel.h"

namespace rmpd {

/** Whether an arm configuration is free: every link's shapes against the environment (a mesh in the
 * arm's base frame) and against the other links, with FCL's exact queries.
 *
 * Link pairs that cannot matter are left out once, when the checker is built, as MoveIt's setup
 * assistant does for its SRDF: adjacent links (parent and child, links fixed together counting as
 * one), pairs in contact in the all-zero configuration (built touching) or in every sample (always
 * touching), and pairs never in contact over `selfCollisionSamples` random configurations. Read-only
 * once built: isValid() is safe from every planner thread. */
class ArmCollisionChecker {
 public:
  struct Settings {
    unsigned selfCollisionSamples = 2000;  ///< MoveIt's setup assistant samples 10,000 by default
    std::uint64_t seed = 1;                ///< the samples', so that one robot always gets one matrix
  };

  ArmCollisionChecker(std::shared_ptr<const ArmModel> arm, const TriangleMesh& environment, Settings settings);
  ArmCollisionChecker(std::shared_ptr<const ArmModel> arm, const TriangleMesh& environment)
      : ArmCollisionChecker(std::move(arm), environment, Settings{}) {}

  /** True when no link touches the environment or a link it is checked against. */
  bool isValid(const std::vector<double>& q) const;

  /** The link pairs (lower index first) checked against each other. */
  const std::vector<std::pair<int, int>>& checkedPairs() const { return checkedPairs_; }

  const ArmModel& arm() const { return *arm_; }
  /// The environment's BVH in the arm's root frame; nullptr for an empty environment.
  const BvhModel* environment() const { return environment_.get(); }

 private:
  bool linksTouch(const std::vector<Eigen::Isometry3d>& poses, int a, int b) const;
  bool linkTouchesEnvironment(const std::vector<Eigen::Isometry3d>& poses, int link) const;
  bool adjacent(int a, int b) const;
  void chooseCheckedPairs(const Settings& settings);

  std::shared_ptr<const ArmModel> arm_;
  std::shared_ptr<const BvhModel> environment_;  ///< null for an empty environment
  std::vector<std::pair<int, int>> checkedPairs_;
};

}  // namespace rmpd
