// `marionette model info|kin`: inspect a robot description.

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "marionette/core/kinematics/forward_kinematics.h"
#include "robot_description.h"

namespace marionette::cli {
namespace {

using nlohmann::json;

constexpr const char* kModelHelp = R"(usage: marionette model info FILE
       marionette model kin FILE --link NAME [--q v1,v2,...]

Inspect a robot description (URDF or MJCF).
  info   JSON: root link, links (file order) and movable joints in file order with type and
         limits (lower/upper in rad or m, velocity, effort; null = unlimited).
  kin    JSON: pose of link NAME's origin in the root link frame at configuration q
         (values in the joint order of `info`; default all zeros) and its 6xN geometric
         Jacobian (rows: linear x,y,z then angular x,y,z; one column per movable joint).
)";

json Limit(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

int Info(const RobotDescription& d) {
  const KinematicModel& m = d.model;
  json joints = json::array();
  for (int j : m.movable_joints()) {
    const Joint& joint = m.joint(j);
    const json limits = {{"lower", Limit(joint.limits.lower)},
                         {"upper", Limit(joint.limits.upper)},
                         {"velocity", Limit(joint.limits.velocity)},
                         {"effort", Limit(joint.limits.effort)}};
    json entry = {{"name", joint.name}, {"type", std::string(ToString(joint.type))}, {"limits", limits},
                  {"parent", m.link(joint.parent_link).name}, {"child", m.link(joint.child_link).name}};
    for (const auto& [key, value] : limits.items()) entry[key] = value;
    joints.push_back(entry);
  }
  json links = json::array();
  for (const Link& l : m.links()) links.push_back(l.name);
  json out = {{"name", d.name}, {"format", d.format}, {"root", m.link(m.root_link()).name},
              {"joints", joints}, {"links", links}, {"num_q", m.num_q()}, {"warnings", d.warnings}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

int Kin(const RobotDescription& d, const Args& args) {
  const KinematicModel& m = d.model;
  if (!args.Has("--link")) throw std::invalid_argument("model kin: --link NAME is required");
  const int link = m.LinkIndex(args.Get("--link"));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.num_q());
  if (args.Has("--q") && !args.Get("--q").empty()) {
    const std::vector<double> values = ParseNumberList("--q", args.Get("--q"));
    if (static_cast<int>(values.size()) != m.num_q())
      throw std::invalid_argument("--q: expected " + std::to_string(m.num_q()) +
                                  " values (one per movable joint, in `model info` order), got " +
                                  std::to_string(values.size()));
    for (int i = 0; i < m.num_q(); ++i) q[i] = values[i];
  } else if (args.Has("--q") && m.num_q() > 0) {
    throw std::invalid_argument("--q: expected " + std::to_string(m.num_q()) + " values, got none");
  }
  KinematicData data(m);
  ForwardKinematics(m, q, &data);
  Eigen::MatrixXd J(6, m.num_q());
  PointJacobian(m, data, link, Eigen::Vector3d::Zero(), J);
  const RigidTransform& X = data.X_RL[link];
  json rotation = json::array(), jacobian = json::array(), names = json::array();
  for (int r = 0; r < 3; ++r) rotation.push_back({X.rotation(r, 0), X.rotation(r, 1), X.rotation(r, 2)});
  for (int r = 0; r < 6; ++r) {
    json row = json::array();
    for (int c = 0; c < m.num_q(); ++c) row.push_back(J(r, c));
    jacobian.push_back(row);
  }
  for (int j : m.movable_joints()) names.push_back(m.joint(j).name);
  json out = {{"link", m.link(link).name},
              {"position", {X.translation.x(), X.translation.y(), X.translation.z()}},
              {"rotation", rotation}, {"jacobian", jacobian}, {"joints", names}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int RunModelCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--link", "--q"}, {});
  if (args.help || args.positional.empty()) {
    std::cout << kModelHelp;
    return args.help ? 0 : 2;
  }
  const std::string& verb = args.positional[0];
  if (verb != "info" && verb != "kin") throw std::invalid_argument("model: unknown verb '" + verb + "', expected info or kin");
  if (args.positional.size() != 2) throw std::invalid_argument("model " + verb + ": expected one FILE argument");
  const RobotDescription d = LoadRobotDescription(args.positional[1]);
  return verb == "info" ? Info(d) : Kin(d, args);
}

}  // namespace marionette::cli
