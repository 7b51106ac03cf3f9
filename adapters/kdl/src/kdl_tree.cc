#include "kdl_tree.h"

#include <stdexcept>
#include <system_error>

#include <kdl_parser/kdl_parser.hpp>

namespace marionette::kdl_internal {
namespace {

// A few link names of `tree`, for error messages.
std::string SomeLinkNames(const KDL::Tree& tree) {
  std::string names;
  int count = 0;
  for (const auto& [name, element] : tree.getSegments()) {
    if (count == 8) {
      names += ", ...";
      break;
    }
    names += (count++ == 0 ? "" : ", ") + name;
  }
  return names;
}

}  // namespace

KDL::Frame ToKdl(const RigidTransform& X) {
  const Eigen::Matrix3d& R = X.rotation;
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation.x(), X.translation.y(), X.translation.z()));
}

KDL::Vector ToKdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

ExtractedChain ExtractChain(const KDL::Tree& tree, std::string_view base_link, std::string_view tip_link,
                            const std::string& source) {
  ExtractedChain result{KDL::Chain(), std::string(base_link), std::string(tip_link)};
  const std::string& base = result.base_link;
  const std::string& tip = result.tip_link;
  const KDL::SegmentMap& segments = tree.getSegments();
  for (const auto& [role, name] : {std::pair{"base", &base}, std::pair{"tip", &tip}}) {
    if (segments.find(*name) == segments.end()) {
      throw std::invalid_argument(source + ": unknown " + role + " link '" + *name +
                                  "'; links include " + SomeLinkNames(tree));
    }
  }
  // Walk up from the tip until the base or the root (whose parent iterator KDL leaves unset).
  const std::string& root = tree.getRootSegment()->first;
  auto it = segments.find(tip);
  while (it->first != base && it->first != root) it = GetTreeElementParent(it->second);
  if (it->first != base) {
    throw std::invalid_argument(source + ": tip link '" + tip + "' is not below base link '" + base +
                                "' (a chain runs from a link down to one of its descendants)");
  }
  // An empty chain (base == tip) is valid; KDL's getChain is only asked for real ones.
  if (base != tip && !tree.getChain(base, tip, result.chain)) {
    throw std::invalid_argument(source + ": KDL could not extract the chain from link '" + base +
                                "' to link '" + tip + "'");
  }
  return result;
}

KDL::Tree TreeFromModel(const KinematicModel& model, bool with_inertia) {
  // One KDL segment per joint, named after the child link, hooked onto the parent link's segment.
  // KDL::Segment(joint, f_tip) has pose(q) = joint.pose(q) * joint.pose(0)⁻¹ * f_tip; with the
  // joint placed at p_PJ with axis R_PJ * axis_J (both in P) and f_tip = X_PJ * X_JC this is
  // X_PJ * M(q) * X_JC.
  KDL::Tree tree(model.link(model.root_link()).name);
  for (int j : model.topological_joints()) {
    const Joint& joint = model.joint(j);
    const KDL::Vector origin_P = ToKdl(joint.X_PJ.translation);
    const KDL::Vector axis_P = ToKdl(joint.X_PJ.rotation * joint.axis_J);
    KDL::Joint kdl_joint(joint.name, KDL::Joint::None);
    switch (joint.type) {
      case JointType::kFixed:
        break;
      case JointType::kRevolute:
      case JointType::kContinuous:
        kdl_joint = KDL::Joint(joint.name, origin_P, axis_P, KDL::Joint::RotAxis);
        break;
      case JointType::kPrismatic:
        kdl_joint = KDL::Joint(joint.name, origin_P, axis_P, KDL::Joint::TransAxis);
        break;
    }
    KDL::RigidBodyInertia inertia = KDL::RigidBodyInertia::Zero();
    if (with_inertia) {
      const LinkInertia& in = model.link(joint.child_link).inertia;
      const Eigen::Matrix3d& I = in.inertia_Cm_L;
      inertia = KDL::RigidBodyInertia(in.mass, ToKdl(in.com_L),
                                      KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    }
    const KDL::Segment segment(model.link(joint.child_link).name, kdl_joint, ToKdl(joint.X_PJ * joint.X_JC),
                               inertia);
    if (!tree.addSegment(segment, model.link(joint.parent_link).name)) {
      throw std::invalid_argument("KinematicModel: KDL rejected joint '" + joint.name + "' (child link '" +
                                  model.link(joint.child_link).name + "')");
    }
  }
  return tree;
}

KDL::Tree TreeFromUrdfFile(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw std::invalid_argument(path.string() + ": URDF file does not exist or is not a regular file");
  }
  KDL::Tree tree;
  if (!kdl_parser::treeFromFile(path.string(), tree)) {
    throw std::invalid_argument(path.string() + ": kdl_parser could not read the URDF (its reasons are on stderr)");
  }
  return tree;
}

KDL::Tree TreeFromUrdfString(const std::string& xml, std::string_view source_name) {
  KDL::Tree tree;
  if (!kdl_parser::treeFromString(xml, tree)) {
    throw std::invalid_argument(std::string(source_name) +
                                ": kdl_parser could not read the URDF (its reasons are on stderr)");
  }
  return tree;
}

}  // namespace marionette::kdl_internal
