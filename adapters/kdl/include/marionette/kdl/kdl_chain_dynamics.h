#pragma once
// KdlChainDynamics: inverse dynamics, mass matrix, Coriolis and gravity terms of one serial
// chain computed by Orocos KDL (ChainIdSolver_RNE, ChainDynParam), read from a URDF by
// kdl_parser; and KdlTreeInverseDynamics, KDL's TreeIdSolver_RNE on the whole tree. They exist
// to cross-check marionette::core dynamics against an independent implementation (its own URDF
// parser included) and as the baseline of `marionette bench dynamics`; KDL types never appear in
// this header.
//
// The chain runs from base link B (fixed in an inertial frame) down to tip link T; side
// branches are not part of a KDL chain (compare with core's ChainModel). Gravity is given in B.
// Joint order: the chain's movable joints, base first (joint_names()); no armature (URDF has
// none). Evaluation does not allocate (outputs of their final sizes) and does not throw; a
// wrong size aborts with a message. Construction throws std::invalid_argument naming the file
// or link.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "marionette/core/kinematics/kinematic_model.h"

namespace marionette {

class KdlChainDynamics {
 public:
  // From our model (inertials on KDL segments as kdl_parser would put them; armature dropped).
  KdlChainDynamics(const KinematicModel& model, std::string_view base_link, std::string_view tip_link,
                   const Eigen::Vector3d& gravity_B);
  static KdlChainDynamics FromUrdfFile(const std::filesystem::path& path, std::string_view base_link,
                                       std::string_view tip_link, const Eigen::Vector3d& gravity_B);
  KdlChainDynamics(KdlChainDynamics&&) noexcept;
  KdlChainDynamics& operator=(KdlChainDynamics&&) noexcept;
  ~KdlChainDynamics();

  int num_joints() const;
  const std::vector<std::string>& joint_names() const;

  // τ = M q̈ + C q̇ + g (ChainIdSolver_RNE, no external wrenches).
  void InverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                       Eigen::VectorXd* tau);
  // M(q) (ChainDynParam::JntToMass).
  void MassMatrix(const Eigen::VectorXd& q, Eigen::MatrixXd* M);
  // C(q, q̇) q̇ (ChainDynParam::JntToCoriolis) and g(q) (JntToGravity).
  void Coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd* c);
  void Gravity(const Eigen::VectorXd& q, Eigen::VectorXd* g);

 private:
  struct Impl;
  explicit KdlChainDynamics(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class KdlTreeInverseDynamics {
 public:
  KdlTreeInverseDynamics(const KinematicModel& model, const Eigen::Vector3d& gravity_root);
  // The whole tree from the URDF's root link (fixed in an inertial frame), gravity in it.
  static KdlTreeInverseDynamics FromUrdfFile(const std::filesystem::path& path, const Eigen::Vector3d& gravity_root);
  KdlTreeInverseDynamics(KdlTreeInverseDynamics&&) noexcept;
  KdlTreeInverseDynamics& operator=(KdlTreeInverseDynamics&&) noexcept;
  ~KdlTreeInverseDynamics();

  // Joint names in KDL's q order (the order of q, v, a, tau below).
  const std::vector<std::string>& joint_names() const;
  void InverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                       Eigen::VectorXd* tau);

 private:
  struct Impl;
  explicit KdlTreeInverseDynamics(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace marionette
