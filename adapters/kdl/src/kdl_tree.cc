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
