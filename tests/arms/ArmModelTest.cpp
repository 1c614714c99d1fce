// Forward kinematics of the built-in UR5 against Universal Robots' published DH parameters, computed
// independently here.
#include <gtest/gtest.h>

#include <random>

#include "common/arms/ArmModel.h"
#include "common/arms/UrdfLoader.h"
#include "common/arms/Ur5Arm.h"

namespace rmpd {
namespace {

/** The flange in DH's base frame: T = prod Rz(theta) Tz(d) Tx(a) Rx(alpha). */
Eigen::Vector3d dhFlange(const std::vector<double>& q) {
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    t.rotate(Eigen::AngleAxisd(q[static_cast<std::size_t>(i)], Eigen::Vector3d::UnitZ()));
    t.translate(Eigen::Vector3d(a[i], 0, d[i]));
    t.rotate(Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
  }
  return t.translation();
}

TEST(ArmModelTest, Ur5FlangeMatchesThePublishedDhKinematics) {
  const ArmModel arm = armFromUrdf(ur5Urdf(), ".", "ur5");
  ASSERT_EQ(arm.dimension(), 6u);
  const int ee = arm.linkIndex("ee_link");
  ASSERT_GE(ee, 0);
  // ur_description's base_link is DH's base turned half a turn about z.
  const Eigen::Matrix3d baseToDh = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> q(6);
    for (auto& v : q) v = trial == 0 ? 0.0 : angle(random);
    const Eigen::Vector3d urdf = arm.linkPoses(q)[static_cast<std::size_t>(ee)].translation();
    EXPECT_LT((baseToDh * urdf - dhFlange(q)).norm(), 1e-6) << "trial " << trial;
  }
  // Stretched out at zero: 0.817 m along x, the wrist offsets along y.
  const Eigen::Vector3d zero = arm.linkPoses(std::vector<double>(6, 0.0))[static_cast<std::size_t>(ee)].translation();
  EXPECT_NEAR(zero.x(), 0.81725, 1e-6);
  EXPECT_NEAR(zero.y(), 0.19145, 1e-6);
}

TEST(ArmModelTest, RefusesTheWrongNumberOfJointValues) {
  const ArmModel arm = armFromUrdf(ur5Urdf(), ".", "ur5");
  EXPECT_THROW(arm.linkPoses({0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace rmpd
