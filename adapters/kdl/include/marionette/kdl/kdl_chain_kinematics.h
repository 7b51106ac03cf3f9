#pragma once
// KdlChainKinematics: forward kinematics and the geometric Jacobian of one serial chain, computed
// by Orocos KDL (ChainFkSolverPos_recursive, ChainJntToJacSolver). It exists to cross-check
// marionette::core kinematics against an independent implementation and to give benchmarks a
// baseline; KDL types never appear in this header.
//
// The chain runs from a base link B down the tree to a tip link T (B must be T or an ancestor
// of T). Its joints are the movable joints on that path, base first; fixed joints are kept as
// KDL::Joint::None segments and have no q entry.
//
// Conventions
// - Pose: X_BT(q) = (R_BT, p_BoTo_B), the tip frame in the base frame; metres, radians.
// - Jacobian: J_BT (6 x num_joints), [v_To; ω_T] = J q̇, velocity of the tip origin To and
//   angular velocity of T relative to B, both expressed in B; rows vx vy vz wx wy wz. This is
//   KDL's Jacobian with reference point To, and equals marionette's PointJacobian (p_LP = 0)
//   rotated into B and restricted to the chain's columns.
//
// Construction throws std::invalid_argument naming the file or link: unreadable or malformed
// URDF, unknown base or tip link, or a tip that is not below the base.
// Evaluation (ForwardKinematics, Jacobian, FkAndJacobian) does not allocate when the outputs
// already have their final sizes and does not throw; a q_chain of the wrong size is a broken
// precondition and aborts with a message. Evaluation mutates KDL solver scratch memory, so one
// object must not be evaluated from two threads at once.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "marionette/core/kinematics/kinematic_model.h"

namespace marionette {

class KdlChainKinematics {
 public:
  // Converts `model` into a KDL tree (each joint X_PJ * M(q) * X_JC becomes one KDL::Segment
  // named after its child link; revolute and continuous → RotAxis, prismatic → TransAxis, fixed
  // → None) and extracts the chain base_link → tip_link.
  KdlChainKinematics(const KinematicModel& model, std::string_view base_link,
                     std::string_view tip_link);

  // Reads the tree with kdl_parser (which, like ReadUrdfFile, turns floating and planar joints
  // into fixed ones) and extracts the chain base_link → tip_link.
  static KdlChainKinematics FromUrdfFile(const std::filesystem::path& path,
                                         std::string_view base_link, std::string_view tip_link);
  // Same, from URDF text; `source_name` names it in error messages.
  static KdlChainKinematics FromUrdfString(const std::string& xml, std::string_view base_link,
                                           std::string_view tip_link,
                                           std::string_view source_name = "<string>");

  KdlChainKinematics(KdlChainKinematics&&) noexcept;
  KdlChainKinematics& operator=(KdlChainKinematics&&) noexcept;
  ~KdlChainKinematics();

  // Number of movable joints on the chain (the size of q_chain).
  int num_joints() const;
  // Names of the chain's movable joints in q_chain order (base first).
  const std::vector<std::string>& joint_names() const;
  const std::string& base_link() const;
  const std::string& tip_link() const;

  // Tip pose in the base frame: R = R_BT, p = p_BoTo_B (m). q_chain: joint positions
  // (num_joints), rad or m.
  void ForwardKinematics(const Eigen::VectorXd& q_chain, Eigen::Matrix3d* R, Eigen::Vector3d* p);

  // J_BT (6 x num_joints) as described above; J is resized (allocating) only if its column
  // count differs.
  void Jacobian(const Eigen::VectorXd& q_chain, Eigen::Matrix<double, 6, Eigen::Dynamic>* J);

  // ForwardKinematics followed by Jacobian, the way a KDL user computes both; for benchmarks.
  void FkAndJacobian(const Eigen::VectorXd& q_chain, Eigen::Matrix3d* R, Eigen::Vector3d* p,
                     Eigen::Matrix<double, 6, Eigen::Dynamic>* J);

 private:
  struct Impl;
  explicit KdlChainKinematics(std::unique_ptr<Impl> impl);

  std::unique_ptr<Impl> impl_;
};

}  // namespace marionette
