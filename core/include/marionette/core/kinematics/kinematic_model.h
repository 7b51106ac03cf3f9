#pragma once
// KinematicModel: the fixed description of a robot's kinematic tree (links joined by joints),
// built once from a robot description (URDF, MJCF) and validated at build time. It holds no
// per-configuration state; see KinematicData and forward_kinematics.h for that.
//
// Conventions
// - Each joint connects a parent link P to a child link C. At configuration q the pose of C in P
//   is X_PC(q) = X_PJ * M(q) * X_JC, with X_PJ the joint frame in the parent at q = 0, M(q) a
//   rotation about (revolute, continuous) or a translation along (prismatic) the unit axis given
//   in the joint frame, and X_JC the child frame in the moved joint frame (identity for URDF;
//   MJCF joints anchored away from the body origin use it).
// - Movable joints are numbered in the order they were added (the file order): joint j with
//   `q_index >= 0` reads q[q_index]. Fixed joints have q_index = -1.
// - The root link is the unique link without a parent joint; all poses are in its frame.
// - Units: metres, radians, seconds, N and N·m.

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/core/kinematics/rigid_transform.h"

namespace marionette {

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

std::string_view ToString(JointType type);

struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();     // rad or m
  double upper = std::numeric_limits<double>::infinity();      // rad or m
  double velocity = std::numeric_limits<double>::infinity();   // rad/s or m/s
  double effort = std::numeric_limits<double>::infinity();     // N·m or N
};

// Mass properties of a link, in the link frame L: mass (kg), centre of mass p_LCm (m), and the
// rotational inertia about the centre of mass, expressed in L (kg·m²). A link without an
// inertial (a frame, or a description that gives none) has mass 0.
struct LinkInertia {
  double mass = 0.0;
  Eigen::Vector3d com_L = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_Cm_L = Eigen::Matrix3d::Zero();
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  RigidTransform X_PJ;                                  // joint frame in parent link frame
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitX();   // unit axis in the joint frame
  RigidTransform X_JC;                                  // child link frame in moved joint frame
  JointLimits limits;
  // Reflected rotor inertia (kg·m² or kg): adds armature·q̈ to the joint's torque, as MuJoCo's
  // joint armature does. URDF has none (0).
  double armature = 0.0;
  int q_index = -1;  // index into q, -1 for fixed joints
  bool has_child_offset = false;  // X_JC is not the identity (set by Build)
  bool has_frame_rotation = true;  // X_PJ's rotation is not the identity (set by Build)
  int aligned_axis = -1;           // 0, 1, 2: axis_J is ±x, ±y, ±z (set by Build); -1: general

  bool is_movable() const { return type != JointType::kFixed; }
};

struct Link {
  std::string name;
  int parent_joint = -1;          // -1 for the root link
  std::vector<int> child_joints;  // joint indices
  LinkInertia inertia;
  bool has_inertia = false;       // the description gave one (SetLinkInertia)
};

// Collects links and joints, then Build() validates them into a KinematicModel.
// All errors are std::invalid_argument with a message naming the offending element.
class KinematicModelBuilder {
 public:
  // Adds a link; throws if the name is empty or already used.
  int AddLink(std::string name);
  // Adds a joint between two links added before (by name); throws on unknown links, duplicate
  // names, a child link that already has a parent, non-finite numbers, a zero axis, or
  // lower > upper. The axis is normalised.
  int AddJoint(Joint joint, std::string_view parent_link, std::string_view child_link);
  // Sets a link's mass properties; throws naming the link on a negative or non-finite mass, a
  // non-finite centre of mass, or an inertia that is not symmetric positive semi-definite and
  // satisfying the triangle inequality (what a physical body has).
  void SetLinkInertia(int link, const LinkInertia& inertia);
  int FindLink(std::string_view name) const;
  // Validates the tree (exactly one root, every link reachable, no cycles) and returns the model.
  class KinematicModel Build() &&;

 private:
  std::vector<Link> links_;
  std::vector<Joint> joints_;
};

class KinematicModel {
 public:
  KinematicModel() = default;

  int num_q() const { return static_cast<int>(movable_joints_.size()); }
  int num_links() const { return static_cast<int>(links_.size()); }
  int num_joints() const { return static_cast<int>(joints_.size()); }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const Link& link(int index) const { return links_.at(index); }
  const Joint& joint(int index) const { return joints_.at(index); }
  int root_link() const { return root_link_; }

  // Joint indices of the movable joints in q order (movable_joints()[i].q_index == i).
  const std::vector<int>& movable_joints() const { return movable_joints_; }
  // Joint indices in an order where every joint comes after the joint of its parent link.
  const std::vector<int>& topological_joints() const { return topological_joints_; }

  // Index or -1.
  int FindLink(std::string_view name) const;
  int FindJoint(std::string_view name) const;
  // Index or throws std::invalid_argument naming the link and listing a few valid ones.
  int LinkIndex(std::string_view name) const;
  int JointIndex(std::string_view name) const;
  // q index of a movable joint by name, or throws.
  int QIndex(std::string_view joint_name) const;

  // q indices of the movable joints between the root and `link`, root first.
  const std::vector<int>& ChainQIndices(int link) const { return chain_q_.at(link); }
  // All joint indices (fixed included) from the root to `link`, root first.
  std::vector<int> ChainJoints(int link) const;

  // Joint-space limits in q order (size num_q()).
  Eigen::VectorXd LowerLimits() const;
  Eigen::VectorXd UpperLimits() const;
  Eigen::VectorXd VelocityLimits() const;
  Eigen::VectorXd EffortLimits() const;
  // The configuration nearest to zero inside the position limits.
  Eigen::VectorXd NeutralConfiguration() const;

  // Total mass of all links (kg).
  double TotalMass() const;
  // Scales one link's mass and rotational inertia by `factor` (finite, > 0; the centre of mass
  // stays): a model error for robustness studies. DynamicsData made before keep the old values.
  // Throws std::invalid_argument for a bad link or factor.
  void ScaleLinkInertia(int link, double factor);
  // Throws std::invalid_argument when the model cannot carry dynamics: a movable joint that
  // moves no mass and has no armature (its row of the mass matrix would be zero), naming the
  // joint and its child link.
  void CheckDynamics() const;

 private:
  friend class KinematicModelBuilder;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> movable_joints_;
  std::vector<int> topological_joints_;
  std::vector<std::vector<int>> chain_q_;  // per link
  int root_link_ = -1;
};

// The serial chain from `base_link` down to `tip_link` as a model of its own: root `base_link`,
// the links on the path with their inertials and the joints between them (fixed ones included);
// side branches are left out, as in a KDL::Chain. Throws naming the link when either is unknown
// or the tip is not below the base.
KinematicModel ChainModel(const KinematicModel& model, std::string_view base_link, std::string_view tip_link);

}  // namespace marionette
