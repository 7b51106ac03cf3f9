#pragma once
// Internal to marionette::kdl: reading a KDL tree and extracting a chain, shared by the
// kinematics and dynamics wrappers.

#include <filesystem>
#include <string>
#include <string_view>

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/tree.hpp>

#include "marionette/core/kinematics/kinematic_model.h"

namespace marionette::kdl_internal {

KDL::Frame ToKdl(const RigidTransform& X);
KDL::Vector ToKdl(const Eigen::Vector3d& v);

struct ExtractedChain {
  KDL::Chain chain;
  std::string base_link;
  std::string tip_link;
};

// Extracts base_link → tip_link from `tree`; throws naming the link when either is unknown or
// the tip is not below the base. `source` names the model in messages.
ExtractedChain ExtractChain(const KDL::Tree& tree, std::string_view base_link, std::string_view tip_link,
                            const std::string& source);

// The model as a KDL tree: one segment per joint, named after its child link, hooked onto the
// parent link's segment; with_inertia: each link's inertial on its segment (in the child link
// frame, as kdl_parser puts a URDF link's). Throws when KDL rejects a joint.
KDL::Tree TreeFromModel(const KinematicModel& model, bool with_inertia);

// Reads a URDF with kdl_parser; throws naming the file when it is missing or unreadable.
KDL::Tree TreeFromUrdfFile(const std::filesystem::path& path);
KDL::Tree TreeFromUrdfString(const std::string& xml, std::string_view source_name);

}  // namespace marionette::kdl_internal
