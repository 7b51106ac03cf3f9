#pragma once
// Small hand-built kinematic trees shared by the core tests.

#include "marionette/core/kinematics/kinematic_model.h"

namespace marionette::testing {

// A branching tree: base -> (x slide) -> cart -> (yaw revolute) -> torso, torso -> 3-joint arm
// "a" (revolute, revolute offset, prismatic) -> fixed tool; torso -> 2-joint arm "b".
inline KinematicModel BranchingRobot() {
  KinematicModelBuilder b;
  for (const char* name : {"base", "cart", "torso", "a1", "a2", "a3", "a_tool", "b1", "b2"}) b.AddLink(name);
  auto joint = [](const char* name, JointType type, Eigen::Vector3d xyz, Eigen::Vector3d rpy,
                  Eigen::Vector3d axis, double lo, double hi) {
    Joint j;
    j.name = name;
    j.type = type;
    j.X_PJ.translation = xyz;
    j.X_PJ.rotation = RotationFromRpy(rpy.x(), rpy.y(), rpy.z());
    j.axis_J = axis;
    j.limits = {lo, hi, 2.0, 50.0};
    return j;
  };
  using V = Eigen::Vector3d;
  b.AddJoint(joint("slide", JointType::kPrismatic, V(0, 0, 0.1), V(0, 0, 0), V(1, 0, 0), -2, 2), "base", "cart");
  b.AddJoint(joint("yaw", JointType::kRevolute, V(0.1, 0, 0.5), V(0, 0, 0.3), V(0, 0, 1), -3, 3), "cart", "torso");
  b.AddJoint(joint("a_j1", JointType::kRevolute, V(0, 0.2, 0.3), V(0.3, 0, -0.5), V(0, 1, 0), -2.5, 2.5), "torso", "a1");
  b.AddJoint(joint("a_j2", JointType::kContinuous, V(0.3, 0, 0), V(0, 0.2, 0), V(1, 1, 0), 0, 0), "a1", "a2");
  b.AddJoint(joint("a_j3", JointType::kPrismatic, V(0.25, 0.0, 0.05), V(0.1, 0.1, 0.1), V(0, 0, 1), -0.1, 0.2), "a2", "a3");
  b.AddJoint(joint("a_fixed", JointType::kFixed, V(0.1, 0, 0), V(0, 0.5, 0), V(1, 0, 0), 0, 0), "a3", "a_tool");
  b.AddJoint(joint("b_j1", JointType::kRevolute, V(0, -0.2, 0.3), V(-0.3, 0, 0.5), V(0, 1, 0), -2.5, 2.5), "torso", "b1");
  b.AddJoint(joint("b_j2", JointType::kRevolute, V(0.3, 0, 0), V(0, 0, 0), V(0, 0, 1), -2.5, 2.5), "b1", "b2");
  return std::move(b).Build();
}

// A joint at `xyz` (no rotation) in its parent, about/along `axis`.
inline Joint SimpleJoint(const char* name, JointType type, Eigen::Vector3d xyz, Eigen::Vector3d axis, double lo,
                         double hi, double velocity = 1.0) {
  Joint j;
  j.name = name;
  j.type = type;
  j.X_PJ.translation = xyz;
  j.axis_J = axis;
  j.limits = {lo, hi, velocity, 50.0};
  return j;
}

// A planar mobile base (x, y slides, yaw) carrying a 2-joint arm "arm1" -> "arm2" -> fixed "tool".
inline KinematicModel PlanarBaseRobot() {
  KinematicModelBuilder b;
  for (const char* name : {"world", "base_x_link", "base_y_link", "pelvis", "arm1", "arm2", "tool"}) b.AddLink(name);
  auto joint = [](const char* name, JointType type, Eigen::Vector3d xyz, Eigen::Vector3d axis, double lo, double hi) {
    return SimpleJoint(name, type, xyz, axis, lo, hi);
  };
  using V = Eigen::Vector3d;
  b.AddJoint(joint("base_x", JointType::kPrismatic, V(0, 0, 0), V(1, 0, 0), -100, 100), "world", "base_x_link");
  b.AddJoint(joint("base_y", JointType::kPrismatic, V(0, 0, 0), V(0, 1, 0), -100, 100), "base_x_link", "base_y_link");
  b.AddJoint(joint("base_yaw", JointType::kContinuous, V(0, 0, 0), V(0, 0, 1), 0, 0), "base_y_link", "pelvis");
  b.AddJoint(joint("arm_j1", JointType::kRevolute, V(0.2, 0, 1.0), V(0, 1, 0), -2.5, 2.5), "pelvis", "arm1");
  b.AddJoint(joint("arm_j2", JointType::kRevolute, V(0.4, 0, 0), V(0, 1, 0), -2.5, 2.5), "arm1", "arm2");
  b.AddJoint(joint("tool", JointType::kFixed, V(0.3, 0, 0), V(1, 0, 0), 0, 0), "arm2", "tool");
  return std::move(b).Build();
}

// world -> base_x -> base_y -> base_yaw -> pelvis_z (slide, -0.3..0.1) -> 3-joint arm
// (shoulder yaw, shoulder pitch, elbow pitch) -> hand.
inline KinematicModel MobileArm() {
  KinematicModelBuilder b;
  for (const char* name : {"world", "bx", "by", "base", "pelvis", "a1", "a2", "a3", "hand"}) b.AddLink(name);
  auto joint = [](const char* name, JointType type, Eigen::Vector3d xyz, Eigen::Vector3d axis, double lo, double hi) {
    return SimpleJoint(name, type, xyz, axis, lo, hi, 2.0);
  };
  using V = Eigen::Vector3d;
  b.AddJoint(joint("base_x", JointType::kPrismatic, V(0, 0, 0), V(1, 0, 0), -100, 100), "world", "bx");
  b.AddJoint(joint("base_y", JointType::kPrismatic, V(0, 0, 0), V(0, 1, 0), -100, 100), "bx", "by");
  b.AddJoint(joint("base_yaw", JointType::kContinuous, V(0, 0, 0), V(0, 0, 1), 0, 0), "by", "base");
  b.AddJoint(joint("pelvis_z", JointType::kPrismatic, V(0, 0, 0.7), V(0, 0, 1), -0.3, 0.1), "base", "pelvis");
  b.AddJoint(joint("sh_yaw", JointType::kRevolute, V(0.1, 0.2, 0.3), V(0, 0, 1), -2.5, 2.5), "pelvis", "a1");
  b.AddJoint(joint("sh_pitch", JointType::kRevolute, V(0, 0, 0), V(0, 1, 0), -2.5, 2.5), "a1", "a2");
  b.AddJoint(joint("elbow", JointType::kRevolute, V(0.4, 0, 0), V(0, 1, 0), -2.8, 2.8), "a2", "a3");
  b.AddJoint(joint("tool", JointType::kFixed, V(0.4, 0, 0), V(1, 0, 0), 0, 0), "a3", "hand");
  return std::move(b).Build();
}

}  // namespace marionette::testing
