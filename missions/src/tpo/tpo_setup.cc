#include "marionette/missions/tpo_setup.h"

#include <cmath>
#include <stdexcept>


namespace marionette {

TpoParams ResolveTpoConfig(const TpoConfig& config, const SimulatedRobot& robot) {
  const KinematicModel& model = robot.model();
  const int n = model.num_q();
  TpoParams p;
  p.suit.k_cam = config.k_cam;
  p.suit.dead_zone_m = config.dead_zone_m;
  p.suit.filter_time_constant_s = config.filter_time_constant_s;
  p.suit.stale_timeout_s = config.stale_timeout_s;
  p.suit.R_BR = RotationFromRpy(config.operator_to_robot_rpy.x(), config.operator_to_robot_rpy.y(),
                                config.operator_to_robot_rpy.z());
  p.stop_time_s = config.stop_time_s;
  const std::string file = config.source.string();
  p.base_link = model.FindLink(config.base_link);
  if (p.base_link < 0) throw std::invalid_argument(file + ": base_link: '" + config.base_link + "' is not a robot link");
  p.initial_control_point = config.initial_control_point;
  for (const TpoControlPointConfig& c : config.control_points) {
    const std::string where = file + ":" + std::to_string(c.line) + ": control point '" + c.name + "'";
    ControlPointParams cp;
    cp.name = c.name;
    cp.kind = c.cartesian ? ControlPointKind::kCartesian : ControlPointKind::kPostural;
    if (!c.site.empty()) {
      try {
        const LinkFrame frame = robot.SiteFrame(c.site);
        cp.link = frame.link;
        cp.p_LP = frame.X_LP.translation;
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(where + ": " + e.what());
      }
    } else {
      cp.link = model.FindLink(c.link);
      if (cp.link < 0) throw std::invalid_argument(where + ": link '" + c.link + "' is not a robot link");
      cp.p_LP = c.point;
    }
    for (const std::string& j : c.joints) {
      const int joint = model.FindJoint(j);
      if (joint < 0 || model.joint(joint).q_index < 0)
        throw std::invalid_argument(where + ": joint '" + j + "' is not a movable robot joint");
      cp.joints.push_back(model.joint(joint).q_index);
    }
    cp.linear_gain = c.linear_gain;
    cp.yaw_gain = c.yaw_gain;
    cp.task_rows = c.task_rows;
    cp.twin = c.twin;
    p.control_points.push_back(cp);
  }
  // Admittance per model joint; equilibrium from a robot.yaml posture or the start pose.
  p.admittance.mass = Eigen::VectorXd::Constant(n, config.admittance_default.mass);
  p.admittance.stiffness = Eigen::VectorXd::Constant(n, config.admittance_default.stiffness);
  p.admittance.damping = Eigen::VectorXd::Constant(n, config.admittance_default.damping);
  for (const auto& [name, a] : config.admittance_joints) {
    const int joint = model.FindJoint(name);
    if (joint < 0 || model.joint(joint).q_index < 0)
      throw std::invalid_argument(file + ": admittance.joints: '" + name + "' is not a movable robot joint");
    const int qi = model.joint(joint).q_index;
    p.admittance.mass[qi] = a.mass;
    p.admittance.stiffness[qi] = a.stiffness;
    p.admittance.damping[qi] = a.damping;
  }
  p.admittance.q_eq = robot.controller().q();
  if (!config.equilibrium_posture.empty()) {
    const Eigen::VectorXd& posture = robot.config().Posture(config.equilibrium_posture);
    const std::vector<int>& io_q = robot.controller().params().io_joint_q;
    for (std::size_t i = 0; i < io_q.size(); ++i) p.admittance.q_eq[io_q[i]] = posture[static_cast<Eigen::Index>(i)];
  }
  return p;
}

VtrShaperParams ResolveVtrConfig(const TpoConfig& config, const SimulatedRobot& robot, TpoParams* tpo) {
  const TpoVtrConfig& v = config.vtr;
  const std::string where = config.source.string() + ":" + std::to_string(v.line) + ": vtr";
  auto index = [&](const std::string& name) {
    for (std::size_t i = 0; i < tpo->control_points.size(); ++i)
      if (tpo->control_points[i].name == name) return static_cast<int>(i);
    throw std::invalid_argument(where + ": '" + name + "' is not a control point");
  };
  VtrShaperParams p;
  p.thresholds.d = v.d;
  p.thresholds.delta = v.delta;
  p.normalised = v.normalised;
  p.postural_base_gain = v.base_gain;
  p.base_link = tpo->base_link;
  for (const std::string& name : v.control_points) p.control_points.push_back(index(name));
  auto cartesian = [&](const std::string& field, const std::string& name) {
    if (name.empty()) return -1;
    const int i = index(name);
    if (tpo->control_points[i].kind != ControlPointKind::kCartesian)
      throw std::invalid_argument(where + ": " + field + " '" + name + "' must be a Cartesian control point");
    return i;
  };
  tpo->base_share_planar_control_point = cartesian("planar_control_point", v.planar_control_point);
  tpo->base_share_height_control_point = cartesian("height_control_point", v.height_control_point);
  if (tpo->base_share_height_control_point >= 0) {
    const ControlPointParams& h = tpo->control_points[tpo->base_share_height_control_point];
    if (h.joints.size() == 1) {
      p.height_joint = h.joints[0];
      p.height_lower = robot.model().LowerLimits()[p.height_joint];
      p.height_upper = robot.model().UpperLimits()[p.height_joint];
      if (!std::isfinite(p.height_lower) || !std::isfinite(p.height_upper)) p.height_joint = -1;
    }
  }
  if (p.normalised) {
    // β_max per axis: the largest over the shaped control points (one set of thresholds
    // serves both arms of a symmetric robot).
    Eigen::Vector3d beta_max = Eigen::Vector3d::Zero();
    for (int cp : p.control_points) {
      const ControlPointParams& c = tpo->control_points[cp];
      beta_max = beta_max.cwiseMax(EstimateMaxVtr(robot.model(), c.link, c.p_LP, c.joints, tpo->base_link));
    }
    p.beta_max = beta_max.cwiseMax(Eigen::Vector3d::Constant(1e-6));
  }
  try {
    VtrForceShaper check(robot.model(), *tpo, p);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
  return p;
}

Eigen::Vector3d ControlPointPosition(const ControlPointParams& cp, const SimulatedRobot& robot) {
  // Where the simulated robot really is (MuJoCo body pose): what an operator watching it sees.
  const mjData* d = robot.sim().data();
  const int b = robot.BodyOfLink(cp.link);
  if (b >= 0) {
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
    const Eigen::Map<const Eigen::Vector3d> p(d->xpos + 3 * b);
    return p + R * cp.p_LP;
  }
  return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace marionette
