#include "marionette/core/kinematics/kinematic_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace marionette {
namespace {

std::string ListSome(const std::vector<std::string>& names) {
  std::string out;
  const std::size_t n = std::min<std::size_t>(names.size(), 8);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) out += ", ";
    out += names[i];
  }
  if (names.size() > n) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return out;
}

}  // namespace

std::string_view ToString(JointType type) {
  switch (type) {
    case JointType::kFixed: return "fixed";
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
  }
  return "unknown";
}

int KinematicModelBuilder::AddLink(std::string name) {
  if (name.empty()) throw std::invalid_argument("link name is empty");
  if (FindLink(name) >= 0) throw std::invalid_argument("duplicate link name '" + name + "'");
  links_.push_back(Link{std::move(name), -1, {}});
  return static_cast<int>(links_.size()) - 1;
}

void KinematicModelBuilder::SetLinkInertia(int link, const LinkInertia& inertia) {
  if (link < 0 || link >= static_cast<int>(links_.size())) throw std::invalid_argument("SetLinkInertia: no link " + std::to_string(link));
  const std::string where = "link '" + links_[link].name + "' inertial";
  if (!std::isfinite(inertia.mass) || inertia.mass < 0)
    throw std::invalid_argument(where + ": mass " + std::to_string(inertia.mass) + ", expected a finite number >= 0");
  if (!inertia.com_L.allFinite()) throw std::invalid_argument(where + ": centre of mass has a non-finite value");
  const Eigen::Matrix3d& I = inertia.inertia_Cm_L;
  if (!I.allFinite()) throw std::invalid_argument(where + ": inertia has a non-finite value");
  const double scale = std::max(1e-12, I.cwiseAbs().maxCoeff());
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) throw std::invalid_argument(where + ": inertia is not symmetric");
  const Eigen::Vector3d d = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
  const double tolerance = 1e-9 * scale;
  if (d.minCoeff() < -tolerance)
    throw std::invalid_argument(where + ": inertia has a negative principal moment " + std::to_string(d.minCoeff()) +
                                ", expected a positive semi-definite matrix");
  if (d[0] + d[1] < d[2] - tolerance)
    throw std::invalid_argument(where + ": principal moments " + std::to_string(d[0]) + ", " + std::to_string(d[1]) + ", " +
                                std::to_string(d[2]) + " violate the triangle inequality (no physical body has them)");
  links_[link].inertia = inertia;
  links_[link].has_inertia = true;
}

int KinematicModelBuilder::FindLink(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int KinematicModelBuilder::AddJoint(Joint joint, std::string_view parent_link,
                                    std::string_view child_link) {
  const std::string where = "joint '" + joint.name + "'";
  if (joint.name.empty()) throw std::invalid_argument("joint name is empty");
  for (const Joint& other : joints_)
    if (other.name == joint.name) throw std::invalid_argument("duplicate joint name '" + joint.name + "'");
  const int parent = FindLink(parent_link);
  const int child = FindLink(child_link);
  if (parent < 0)
    throw std::invalid_argument(where + ": unknown parent link '" + std::string(parent_link) + "'");
  if (child < 0)
    throw std::invalid_argument(where + ": unknown child link '" + std::string(child_link) + "'");
  if (parent == child)
    throw std::invalid_argument(where + ": parent and child are the same link '" +
                                std::string(child_link) + "'");
  if (links_[child].parent_joint >= 0)
    throw std::invalid_argument(where + ": link '" + std::string(child_link) +
                                "' already has parent joint '" +
                                joints_[links_[child].parent_joint].name + "'");
  if (!joint.X_PJ.AllFinite() || !joint.X_JC.AllFinite() || !joint.axis_J.allFinite())
    throw std::invalid_argument(where + ": origin or axis has a non-finite value");
  if (joint.is_movable()) {
    const double norm = joint.axis_J.norm();
    if (norm < 1e-9) throw std::invalid_argument(where + ": axis is zero, expected a non-zero vector");
    joint.axis_J /= norm;
  }
  const JointLimits& l = joint.limits;
  if (std::isnan(l.lower) || std::isnan(l.upper) || std::isnan(l.velocity) || std::isnan(l.effort))
    throw std::invalid_argument(where + ": limit is NaN");
  if (joint.type == JointType::kContinuous) {
    joint.limits.lower = -std::numeric_limits<double>::infinity();
    joint.limits.upper = std::numeric_limits<double>::infinity();
  }
  if (joint.limits.lower > joint.limits.upper)
    throw std::invalid_argument(where + ": lower limit " + std::to_string(l.lower) +
                                " is above upper limit " + std::to_string(l.upper));
  if (l.velocity < 0 || l.effort < 0)
    throw std::invalid_argument(where + ": velocity and effort limits must be >= 0");
  joint.parent_link = parent;
  joint.child_link = child;
  joints_.push_back(std::move(joint));
  const int index = static_cast<int>(joints_.size()) - 1;
  links_[child].parent_joint = index;
  links_[parent].child_joints.push_back(index);
  return index;
}

KinematicModel KinematicModelBuilder::Build() && {
  if (links_.empty()) throw std::invalid_argument("robot description has no links");
  KinematicModel model;
  std::vector<std::string> roots;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].parent_joint < 0) {
      roots.push_back(links_[i].name);
      model.root_link_ = static_cast<int>(i);
    }
  }
  if (roots.size() != 1)
    throw std::invalid_argument("expected exactly one root link (a link that is no joint's child), found " +
                                std::to_string(roots.size()) + (roots.empty() ? "" : ": " + ListSome(roots)));
  // Breadth-first from the root gives the topological order and detects unreachable links
  // (which can only be on a cycle since every other link has exactly one parent).
  std::vector<int> link_queue{model.root_link_};
  for (std::size_t head = 0; head < link_queue.size(); ++head) {
    for (int j : links_[link_queue[head]].child_joints) {
      model.topological_joints_.push_back(j);
      link_queue.push_back(joints_[j].child_link);
    }
  }
  if (link_queue.size() != links_.size()) {
    std::vector<std::string> unreachable;
    std::vector<bool> seen(links_.size(), false);
    for (int l : link_queue) seen[l] = true;
    for (std::size_t i = 0; i < links_.size(); ++i)
      if (!seen[i]) unreachable.push_back(links_[i].name);
    throw std::invalid_argument("kinematic loop: links not reachable from root '" +
                                links_[model.root_link_].name + "': " + ListSome(unreachable));
  }
  // q indices in the order joints were added.
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    joints_[j].has_child_offset = !joints_[j].X_JC.IsIdentity();
    joints_[j].has_frame_rotation = !joints_[j].X_PJ.rotation.isIdentity(0.0);
    joints_[j].aligned_axis = -1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(joints_[j].axis_J[k]) == 1.0) joints_[j].aligned_axis = k;
    if (joints_[j].is_movable()) {
      joints_[j].q_index = static_cast<int>(model.movable_joints_.size());
      model.movable_joints_.push_back(static_cast<int>(j));
    } else {
      joints_[j].q_index = -1;
    }
  }
  model.links_ = std::move(links_);
  model.joints_ = std::move(joints_);
  // Chains (movable q indices, root first) per link, in topological order.
  model.chain_q_.assign(model.links_.size(), {});
  for (int j : model.topological_joints_) {
    const Joint& joint = model.joints_[j];
    std::vector<int> chain = model.chain_q_[joint.parent_link];
    if (joint.q_index >= 0) chain.push_back(joint.q_index);
    model.chain_q_[joint.child_link] = std::move(chain);
  }
  return model;
}

int KinematicModel::FindLink(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int KinematicModel::FindJoint(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

int KinematicModel::LinkIndex(std::string_view name) const {
  const int index = FindLink(name);
  if (index < 0) {
    std::vector<std::string> names;
    for (const Link& l : links_) names.push_back(l.name);
    throw std::invalid_argument("unknown link '" + std::string(name) + "'; links are: " + ListSome(names));
  }
  return index;
}

int KinematicModel::JointIndex(std::string_view name) const {
  const int index = FindJoint(name);
  if (index < 0) {
    std::vector<std::string> names;
    for (const Joint& j : joints_) names.push_back(j.name);
    throw std::invalid_argument("unknown joint '" + std::string(name) + "'; joints are: " + ListSome(names));
  }
  return index;
}

int KinematicModel::QIndex(std::string_view joint_name) const {
  const Joint& j = joints_[JointIndex(joint_name)];
  if (j.q_index < 0) throw std::invalid_argument("joint '" + j.name + "' is fixed, expected a movable joint");
  return j.q_index;
}

std::vector<int> KinematicModel::ChainJoints(int link) const {
  std::vector<int> chain;
  for (int l = link; links_.at(l).parent_joint >= 0; l = joints_[links_[l].parent_joint].parent_link)
    chain.push_back(links_[l].parent_joint);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

Eigen::VectorXd KinematicModel::LowerLimits() const {
  Eigen::VectorXd v(num_q());
  for (int i = 0; i < num_q(); ++i) v[i] = joints_[movable_joints_[i]].limits.lower;
  return v;
}
Eigen::VectorXd KinematicModel::UpperLimits() const {
  Eigen::VectorXd v(num_q());
  for (int i = 0; i < num_q(); ++i) v[i] = joints_[movable_joints_[i]].limits.upper;
  return v;
}
Eigen::VectorXd KinematicModel::VelocityLimits() const {
  Eigen::VectorXd v(num_q());
  for (int i = 0; i < num_q(); ++i) v[i] = joints_[movable_joints_[i]].limits.velocity;
  return v;
}
Eigen::VectorXd KinematicModel::EffortLimits() const {
  Eigen::VectorXd v(num_q());
  for (int i = 0; i < num_q(); ++i) v[i] = joints_[movable_joints_[i]].limits.effort;
  return v;
}
Eigen::VectorXd KinematicModel::NeutralConfiguration() const {
  return Eigen::VectorXd::Zero(num_q()).cwiseMax(LowerLimits()).cwiseMin(UpperLimits());
}

void KinematicModel::ScaleLinkInertia(int link, double factor) {
  if (link < 0 || link >= num_links()) throw std::invalid_argument("ScaleLinkInertia: link index out of range");
  if (!std::isfinite(factor) || !(factor > 0.0))
    throw std::invalid_argument("ScaleLinkInertia: factor for link '" + links_[link].name + "' must be finite and > 0");
  links_[link].inertia.mass *= factor;
  links_[link].inertia.inertia_Cm_L *= factor;
}

double KinematicModel::TotalMass() const {
  double mass = 0.0;
  for (const Link& link : links_) mass += link.inertia.mass;
  return mass;
}

void KinematicModel::CheckDynamics() const {
  // Mass carried by each link's subtree, leaves first.
  std::vector<double> subtree(links_.size(), 0.0);
  for (std::size_t i = 0; i < links_.size(); ++i) subtree[i] = links_[i].inertia.mass;
  for (auto it = topological_joints_.rbegin(); it != topological_joints_.rend(); ++it)
    subtree[joints_[*it].parent_link] += subtree[joints_[*it].child_link];
  for (int j : movable_joints_) {
    const Joint& joint = joints_[j];
    if (subtree[joint.child_link] <= 0.0 && joint.armature <= 0.0)
      throw std::invalid_argument("joint '" + joint.name + "' moves no mass: link '" + links_[joint.child_link].name +
                                  "' and the links below it have no inertial (mass), expected one");
  }
}

KinematicModel ChainModel(const KinematicModel& model, std::string_view base_link, std::string_view tip_link) {
  const int base = model.LinkIndex(base_link);
  const int tip = model.LinkIndex(tip_link);
  std::vector<int> path;  // joints from the tip up to the base
  for (int link = tip; link != base;) {
    const int j = model.link(link).parent_joint;
    if (j < 0)
      throw std::invalid_argument("tip link '" + std::string(tip_link) + "' is not below base link '" +
                                  std::string(base_link) + "'");
    path.push_back(j);
    link = model.joint(j).parent_link;
  }
  KinematicModelBuilder builder;
  auto add_link = [&](int l) {
    const int index = builder.AddLink(model.link(l).name);
    if (model.link(l).has_inertia) builder.SetLinkInertia(index, model.link(l).inertia);
  };
  add_link(base);
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const Joint& joint = model.joint(*it);
    add_link(joint.child_link);
    builder.AddJoint(joint, model.link(joint.parent_link).name, model.link(joint.child_link).name);
  }
  return std::move(builder).Build();
}

}  // namespace marionette
