#include "bottle_scene.h"

#include <cmath>
#include <string>

#include "marionette/mujoco/contacts.h"
#include "marionette/mujoco/free_body.h"

namespace marionette {
namespace {

constexpr double kCollisionGap_s = 0.5;  // contact-free this long: the next touch is a new failure

// The right arm ready to grasp: the gripper horizontal, jaws opening sideways (the right
// end-effector point at (0.75, -0.30, 0.95) in the base frame), joints j_arm2_1..7.
constexpr std::array<double, 7> kReadyRightArm = {0.720, -0.493, -0.543, -2.417, 0.341, 0.534, 0.520};

using G = BottleGeometry;

}  // namespace

BottleScene::BottleScene(SimulatedRobot* robot, std::mt19937_64* rng) : robot_(robot) {
  Simulation& sim = robot->sim();
  mjModel* m = sim.model();
  m_ = m;
  d_ = sim.data();
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(*rng); };
  table_ = sim.BodyId("bottle_table");
  obstacle_ = sim.BodyId("obstacle");
  box_drawer_ = sim.BodyId("box_drawer");
  button_drawer_ = sim.BodyId("button_drawer");
  auto place = [&](int body, double x_lo, double x_hi, double y_lo, double y_hi) {
    m->body_pos[3 * body + 0] = uniform(x_lo, x_hi);
    m->body_pos[3 * body + 1] = uniform(y_lo, y_hi);
  };
  place(table_, 1.04, 1.08, -0.27, -0.23);
  place(obstacle_, 0.50, 0.60, 0.90, 1.00);
  place(box_drawer_, 0.93, 0.97, 1.55, 1.65);
  place(button_drawer_, 0.82, 0.88, 2.80, 2.90);
  bottle_joint_ = sim.JointId("bottle_free");
  bottle_qpos_ = m->jnt_qposadr[bottle_joint_];
  m->qpos0[bottle_qpos_ + 0] = uniform(0.90, 0.94);
  m->qpos0[bottle_qpos_ + 1] = uniform(-0.33, -0.27);
  m->qpos0[bottle_qpos_ + 2] = m->body_pos[3 * table_ + 2] + G::kBottleHalfHeight;
  mj_resetData(m, sim.data());
  // Jaws open (qpos, not qpos0: a hinge's qpos0 is its zero angle).
  sim.data()->qpos[m->jnt_qposadr[sim.JointId(robot->config().gripper_joint)]] = robot->config().gripper_open;
  sim.Forward();
  Eigen::VectorXd q0 = robot->config().Posture("home");
  for (int k = 0; k < 7; ++k) q0[robot->config().JointIndex("j_arm2_" + std::to_string(k + 1))] = kReadyRightArm[k];
  robot->SetJointPositions(q0);
  robot->SetStaticObstacleAvoidance(true, {"button"});  // the hand presses the button's cap

  bottle_body_ = sim.BodyId("bottle");
  box_ = sim.BodyId("box");
  button_ = sim.BodyId("button");
  press_qpos_ = m->jnt_qposadr[sim.JointId("button_press")];
  const int cap_geom = sim.GeomId("button_cap_geom");
  cap_top_ = Eigen::Map<const Eigen::Vector3d>(d_->geom_xpos + 3 * cap_geom) + Eigen::Vector3d(0, 0, m->geom_size[3 * cap_geom + 1]);
  box_centre_ = Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * box_);
  forbidden_ = {obstacle_, table_, box_drawer_, box_, button_drawer_, button_};
  bottle_forbidden_ = {obstacle_, box_drawer_, button_drawer_};
  last_touch_.fill(-1e9);
}

Eigen::Vector3d BottleScene::bottle() const {
  return Eigen::Vector3d(d_->qpos[bottle_qpos_], d_->qpos[bottle_qpos_ + 1], d_->qpos[bottle_qpos_ + 2]);
}

bool BottleScene::bottle_touches(int body) const {
  return CountTouchingContacts(m_, d_, [&](int b1, int b2) {
           return (b1 == bottle_body_ && b2 == body) || (b2 == bottle_body_ && b1 == body);
         }) > 0;
}

bool BottleScene::bottle_on_box_floor() const {
  return bottle_touches(box_) && bottle().z() - G::kBottleHalfHeight < box_centre_.z() + G::kBoxFloorTop + 0.01;
}

double BottleScene::button_travel() const { return -d_->qpos[press_qpos_]; }

void BottleScene::Track(double now, const TpoController& tpo, MissionRecorder* recorder) {
  auto collision = [&](std::size_t k, bool touching, const char* what, int body) {
    if (!touching) return;
    if (now - last_touch_[k] > kCollisionGap_s) {
      ++collisions_;
      failure_log_.push_back({{"t", now}, {"failure", std::string(what) + mj_id2name(m_, mjOBJ_BODY, body)}});
    }
    last_touch_[k] = now;
  };
  for (std::size_t k = 0; k < forbidden_.size(); ++k) {
    const bool touching = robot_->TouchingContactsWith(forbidden_[k]) > 0;
    if (touching) recorder->CountForbiddenContact();
    collision(k, touching, "robot touched ", forbidden_[k]);
  }
  for (std::size_t k = 0; k < bottle_forbidden_.size(); ++k)
    collision(forbidden_.size() + k, bottle_touches(bottle_forbidden_[k]), "bottle touched ", bottle_forbidden_[k]);
  const bool on_floor = bottle_touches(0);  // the floor is the world body's only geom
  if (!bottle_down_ && (on_floor || d_->xmat[9 * bottle_body_ + 8] < std::cos(M_PI / 4))) {
    bottle_down_ = true;
    ++drops_;
    failure_log_.push_back({{"t", now}, {"failure", on_floor ? "bottle on the floor" : "bottle fell over"}});
  }
  if (first_active_s_ < 0 && (tpo.inputs()[0].active || tpo.inputs()[1].active)) first_active_s_ = now;
  max_travel_ = std::max(max_travel_, button_travel());
  if (pressed_s_ < 0 && button_pressed()) pressed_s_ = now;
}

void BottleScene::Judge(MissionChecks* checks) const {
  const Eigen::Vector3d b = bottle();
  const Eigen::Vector2d offset = (b - box_centre_).head<2>();
  const double speed = FreeBodySpeed(m_, d_, bottle_joint_);
  const double slack = G::kBoxInnerHalf - G::kBottleRadius;
  const bool inside = std::abs(offset.x()) <= slack && std::abs(offset.y()) <= slack &&
                      std::abs(b.z() - (box_centre_.z() + G::kBoxFloorTop + G::kBottleHalfHeight)) < 0.01;
  const bool upright = d_->xmat[9 * bottle_body_ + 8] > std::cos(10.0 * M_PI / 180.0);
  const int robot_contacts = robot_->TouchingContactsWith(bottle_body_);
  const bool at_rest = speed < 0.02 && robot_contacts == 0;
  checks->Add("bottle_in_box", inside && upright && at_rest,
              "offset (" + FormatMeasure(offset.x()) + ", " + FormatMeasure(offset.y()) + ") m within " +
                  FormatMeasure(slack) + " m, centre " + FormatMeasure(b.z() - box_centre_.z()) + " m above the box, " +
                  (upright ? "upright" : "tilted") + ", speed " + FormatMeasure(speed) + ", robot contacts " +
                  std::to_string(robot_contacts));
  checks->AddAtLeast("button_pressed", max_travel_, G::kPressedTravel, "m of cap travel");
  checks->AddAtMost("no_failures", static_cast<double>(failures()), 0.0, "failures (collisions, bottle falls)");
}

void BottleScene::AddSummary(nlohmann::json* s) const {
  const Eigen::Vector3d b = bottle();
  (*s)["completion_time_s"] = first_active_s_ >= 0 && pressed_s_ >= 0 ? pressed_s_ - first_active_s_ : -1.0;
  (*s)["failures"] = failures();
  (*s)["collisions"] = collisions_;
  (*s)["bottle_drops"] = drops_;
  (*s)["failure_log"] = failure_log_;
  (*s)["bottle_final"] = {b.x(), b.y(), b.z()};
  (*s)["box_centre"] = {box_centre_.x(), box_centre_.y(), box_centre_.z()};
  (*s)["button_max_travel_m"] = max_travel_;
}

}  // namespace marionette
