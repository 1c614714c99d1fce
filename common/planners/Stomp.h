#pragma once

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "common/planners/SeedablePlanner.h"

namespace rmpd {

/** STOMP, Table 1 of
 *   M. Kalakrishnan, S. Chitta, E. Theodorou, P. Pastor, S. Schaal, "STOMP: Stochastic Trajectory
 *   Optimization for Motion Planning", ICRA 2011.
 * A trajectory of num_timesteps waypoints from the start to one goal state (the first goal state, or
 * the first sample of a sampleable goal: STOMP plans to an IK solution, the caller gives goal states),
 * start and goal fixed, initialised by linear interpolation. Each iteration draws num_rollouts noisy
 * trajectories theta + eps_k, eps_k ~ N(0, R^-1) per dimension with R = A^T A (A the paper's
 * finite-difference acceleration matrix over the free waypoints), scales them by that dimension's
 * stddev, costs every timestep, weights the rollouts per timestep by
 * P = exp(-h (S - min S) / (max S - min S)) and moves theta by M sum_k P_k eps_k, where M is R^-1 with
 * each column scaled so that its largest element is 1/N.
 *
 * Costs per timestep i (S): the paper's obstacle cost max(epsilon - clearance, 0) * |theta_dot_i|, with
 * the clearance from the validity checker's clearance() (OMPL's sign: the distance to the obstacles,
 * negative inside them), taken as the least over waypoint i and the states of the half segments on
 * either side of it sampled at the space's longest valid segment (so that a thin wall between two
 * waypoints still costs), and |theta_dot_i| = |theta_{i+1} - theta_{i-1}| / 2; plus control_cost_weight
 * times the smoothness cost 1/2 |theta_{i-1} - 2 theta_i + theta_{i+1}|^2 (the paper's 1/2 theta^T R theta
 * per timestep, with the fixed ends in it: a straight line costs nothing). A checker without clearance
 * (OMPL's default clearance type NONE) gets stomp_moveit's binary collision cost instead: 1 when a
 * state of waypoint i's half segments is invalid, times the same speed term.
 *
 * Defaults: ros-industrial's stomp_moveit (ROS 1, the plugin with h = 10), its parseConfig() in
 * stomp_planner.cpp (docs.ros.org/en/kinetic/api/stomp_moveit/html/stomp__planner_8cpp_source.html):
 *   num_timesteps 40, num_iterations 50, num_iterations_after_valid 0, num_rollouts 10,
 *   max_rollouts 100, exponentiated_cost_sensitivity (h) 10, control_cost_weight 0 (1 gives the
 *   paper's Q = sum q + 1/2 theta^T R theta), linear interpolation, delta_t 1 (one step per timestep).
 * MoveIt 2's port (moveit2 moveit_planners/stomp/res/stomp_moveit.yaml) differs: 1000 iterations,
 * 15/25 rollouts, h 0.5, control_cost_weight 0.1, and a hard-coded stddev of 0.1 per joint.
 * Not given by either, chosen here:
 *   stddev      "auto": 0.1 of each dimension's extent (bounds; 2 pi for an SO(2) joint). ROS 1 makes
 *               it a required per-joint list (its examples: 0.05 to 1.2 rad), MoveIt 2 fixes 0.1 rad;
 *               a fixed radian value means nothing in a 400-pixel map, so the default scales with the
 *               space. Or a comma-separated list in the space's own units: one value for every
 *               dimension, or one per dimension.
 *   epsilon_fraction  0.05: the paper's epsilon (the margin where the obstacle cost starts) as a
 *               fraction of the space's maximum extent; stomp_moveit's ObstacleDistanceGradient
 *               example uses 0.2 m, which has no unit-free equivalent.
 * As stomp_core (ros-industrial/stomp, src/stomp.cpp): the best earlier rollouts are kept, up to
 * max_rollouts together with the new ones and the current trajectory (itself a rollout with no
 * noise); noisy rollouts are clipped to the bounds (stomp_moveit's JointLimits filter), as is the
 * updated trajectory; at least one iteration runs; once the trajectory is valid, an update that does
 * not lower its cost Q = sum_i S_i is undone; STOMP stops num_iterations_after_valid iterations after
 * the trajectory became valid. Not in stomp_core: when the final trajectory is not valid but an earlier
 * one was (a lower sampled cost can hide a colliding motion), the last valid one is the solution.
 *
 * Valid means: every waypoint valid and every motion between consecutive waypoints valid by
 * si->checkMotion. Spaces: RealVectorStateSpace, or a CompoundStateSpace of RealVectorStateSpace and
 * SO2StateSpace components (an arm's joint space, SE(2)): states copied to reals, SO(2) angles of the
 * goal unwrapped to within pi of the start's, so that the straight line takes the short way round.
 *
 * Status: EXACT_SOLUTION (the trajectory, num_timesteps states, valid as above); INVALID_START,
 * INVALID_GOAL, UNRECOGNIZED_GOAL_TYPE as Rmpd (SingleQueryEndpoints); UNRECOGNIZED_GOAL_TYPE too, with
 * an OMPL_ERROR naming the space, for a space STOMP cannot plan in (SE(3): quaternions are not a vector
 * space); APPROXIMATE_SOLUTION with the valid prefix of the final trajectory (from the start, as far as
 * it is valid) when the iterations or the time ran out before the trajectory became valid; TIMEOUT
 * when no iteration ran or not even the first motion is valid. */
class Stomp : public ompl::base::Planner, public SeedablePlanner {
 public:
  explicit Stomp(const ompl::base::SpaceInformationPtr& si);
  ~Stomp() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void setup() override;
  void clear() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;
  void setLocalSeed(std::uint64_t seed) override;

  void setNumTimesteps(unsigned v);
  unsigned getNumTimesteps() const { return numTimesteps_; }
  void setNumIterations(unsigned v) { numIterations_ = v; }
  unsigned getNumIterations() const { return numIterations_; }
  void setNumIterationsAfterValid(unsigned v) { numIterationsAfterValid_ = v; }
  unsigned getNumIterationsAfterValid() const { return numIterationsAfterValid_; }
  void setNumRollouts(unsigned v);
  unsigned getNumRollouts() const { return numRollouts_; }
  void setMaxRollouts(unsigned v);
  unsigned getMaxRollouts() const { return maxRollouts_; }
  void setExponentiatedCostSensitivity(double v);
  double getExponentiatedCostSensitivity() const { return h_; }
  void setControlCostWeight(double v);
  double getControlCostWeight() const { return controlCostWeight_; }
  /** "auto" or comma-separated positive values (see the class comment); throws std::invalid_argument. */
  void setStddev(const std::string& v);
  std::string getStddev() const { return stddevText_; }
  void setEpsilonFraction(double v);
  double getEpsilonFraction() const { return epsilonFraction_; }

  /** Why STOMP cannot plan in `space`, empty when it can (see the class comment). */
  static std::string unsupportedSpace(const ompl::base::StateSpace& space);

 private:
  /** One real of a state: a dimension of a RealVectorStateSpace (the space's own, or a compound's
   * component `subspace`) or an SO(2) angle. */
  struct Axis {
    unsigned subspace = 0;
    unsigned index = 0;
    bool so2 = false;
    double lower = 0.0;
    double upper = 0.0;
  };
  /** A noisy trajectory (D x N), its noise about the trajectory it was drawn around, its costs S per
   * timestep and their sum. */
  struct Rollout {
    Eigen::MatrixXd values;
    Eigen::MatrixXd noise;
    Eigen::VectorXd costs;
    double total = 0.0;
  };

  void describeSpace();
  Eigen::VectorXd toReals(const ompl::base::State* state) const;
  void fromReals(const Eigen::VectorXd& reals, ompl::base::State* state) const;
  /** R^-1's Cholesky factor (normalised to a largest element of 1) and M, for `free` free waypoints. */
  void buildMatrices(unsigned free);
  std::vector<double> stddevs() const;
  void clipToBounds(Eigen::MatrixXd& values) const;
  /** S per timestep of `values` (D x N); the ends cost 0, as they never move. */
  Eigen::VectorXd costs(const Eigen::MatrixXd& values);
  bool valid(const Eigen::MatrixXd& values);
  /** The last index of the valid prefix of `values` from the start (0: not even the first motion). */
  unsigned validPrefix(const Eigen::MatrixXd& values);
  /** Step 1 of an iteration: the kept rollouts, num_rollouts new ones around `theta`, and `theta`
   * itself; false when the termination condition fired. */
  bool rollouts(const Eigen::MatrixXd& theta, const Eigen::VectorXd& thetaCosts,
                const ompl::base::PlannerTerminationCondition& ptc);
  /** The waypoints 0..last of `values` as the solution, with `start` and `goal` as given. */
  void reportPath(const Eigen::MatrixXd& values, unsigned last, const ompl::base::State* start,
                  const ompl::base::State* goal, bool approximate);
  void freeSolution();

  unsigned numTimesteps_ = 40;
  unsigned numIterations_ = 50;
  unsigned numIterationsAfterValid_ = 0;
  unsigned numRollouts_ = 10;
  unsigned maxRollouts_ = 100;
  double h_ = 10.0;
  double controlCostWeight_ = 0.0;
  std::string stddevText_ = "auto";
  std::vector<double> stddevValues_;  ///< parsed stddevText_; empty for "auto"
  double epsilonFraction_ = 0.05;

  std::vector<Axis> axes_;
  bool compound_ = false;
  std::string spaceProblem_;  ///< unsupportedSpace() of si_'s space, found by setup()
  bool clearanceCost_ = true;
  double epsilon_ = 0.0;
  Eigen::MatrixXd noiseFactor_;  ///< L with L L^T = R^-1 / max|R^-1|, free x free
  Eigen::MatrixXd projection_;   ///< M, free x free
  std::vector<Rollout> rollouts_;
  unsigned activeRollouts_ = 0;

  ompl::RNG rng_;
  ompl::base::State* work_ = nullptr;
  std::vector<ompl::base::State*> waypoints_;  ///< N states for converting a trajectory
  std::vector<ompl::base::State*> solution_;   ///< the last reported path, for getPlannerData()
  bool solutionReachesGoal_ = false;
  unsigned iterations_ = 0;
  double bestCost_ = 0.0;
};

}  // namespace rmpd
