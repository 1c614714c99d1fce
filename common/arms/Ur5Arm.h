#pragma once

#include <string>

namespace rmpd {

/** URDF of a UR5-like arm, generated here: the joint frames of Universal Robots' published UR5
 * kinematics (DH d1 0.089159, a2 -0.425, a3 -0.39225, d4 0.10915, d5 0.09465, d6 0.0823, with the
 * shoulder and elbow offsets of ROS-Industrial's ur_description), joint limits of +-2 pi (the elbow
 * +-pi), and simple collision shapes: a cylinder per link and a thin pruning tool along the flange's
 * x axis (ee_link). The base link's frame is the arm's; its x axis is DH's -x. */
std::string ur5Urdf();

}  // namespace rmpd
