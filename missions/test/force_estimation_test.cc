// Contact forces on the hands estimated from the simulated joint torque sensors (noise, bias,
// quantisation: robot.yaml's defaults) by the momentum observer and ContactForceEstimator, with
// the controller's own model, compared with MuJoCo's contact forces, which only this test reads:
// a plate (mocap body) is lowered onto one hand and then both, held still and then moved.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <vector>

#include "marionette/core/dynamics/momentum_observer.h"
#include "marionette/missions/simulated_robot.h"
#include "marionette/mujoco/contacts.h"

namespace marionette {
namespace {

class ForcePlate : public ::testing::Test {
 protected:
  ForcePlate()
      : robot_(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "worlds/force_plate.xml",
               std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "robots/centauro_like/robot.yaml"),
        observer_(robot_.model(), MomentumObserverParams{}) {
    robot_.SetStaticObstacleAvoidance(false);
    robot_.SetJointPositions(robot_.Posture("home", {}));
    const mjModel* m = robot_.sim().model();
    plate_body_ = robot_.sim().BodyId("force_plate");
    plate_mocap_ = m->body_mocapid[plate_body_];
    left_arm_ = robot_.sim().BodyId("arm1_1");
    right_arm_ = robot_.sim().BodyId("arm2_1");
    left_ = robot_.SiteFrame(robot_.config().end_effectors.at("left").site);
    right_ = robot_.SiteFrame(robot_.config().end_effectors.at("right").site);
  }

  void Cycle() {
    robot_.BeginCycle();
    robot_.MeasuredConfiguration(&q_);
    robot_.MeasuredVelocity(&v_);
    robot_.MeasuredJointTorques(&tau_);
    observer_.Update(q_, v_, tau_, robot_.dt());
    robot_.EndCycle();
  }
  void Run(double seconds, const std::function<void(double)>& each = {}) {
    const int steps = static_cast<int>(std::round(seconds / robot_.dt()));
    for (int k = 0; k < steps; ++k) {
      if (each) each(k * robot_.dt());
      Cycle();
    }
  }
  void PlacePlate(const Eigen::Vector3d& p) {
    mjData* d = robot_.sim().data();
    for (int k = 0; k < 3; ++k) d->mocap_pos[3 * plate_mocap_ + k] = p[k];
  }
  // The plate's force on the arm whose subtree starts at `arm` (world frame), from MuJoCo.
  Eigen::Vector3d TrueForceOn(int arm) const {
    return ContactForceOn(robot_.sim().model(), robot_.sim().data(), plate_body_, arm);
  }
  // Wrenches at the end-effectors from the tared residual.
  std::vector<ContactWrench> Estimate(ContactForceEstimator* estimator) {
    KinematicData kd(robot_.model());
    ForwardKinematics(robot_.model(), q_, &kd);
    std::vector<ContactWrench> w;
    estimator->Estimate(kd, observer_.external_torque(), &w);
    return w;
  }
  Eigen::Vector3d Tip(const LinkFrame& f) const { return robot_.FramePoseNow(f).translation; }
  // Lowers the plate from 5 cm above `over` (its bottom) onto the hands (the highest points of
  // the arms in the home posture) until it has pushed `press` m past the moment every arm in
  // `arms` touched.
  void LowerUntilPressed(Eigen::Vector3d over, const std::vector<int>& arms, double press, Eigen::Vector3d* plate) {
    *plate = over + Eigen::Vector3d(0, 0, 0.05 + 0.02);  // plate half-thickness 0.02
    double all_touched_at = std::nan("");
    for (int k = 0; k < 20000 && !(plate->z() < all_touched_at - press); ++k) {
      plate->z() -= 0.02 * 1e-3;  // 2 cm/s
      PlacePlate(*plate);
      Run(1e-3);
      bool all = true;
      for (int arm : arms) all = all && TrueForceOn(arm).norm() > 0.5;
      if (std::isnan(all_touched_at) && all) all_touched_at = plate->z();
    }
    ASSERT_FALSE(std::isnan(all_touched_at)) << "the plate never touched every hand";
  }
  // Every touching contact of the plate is on an end-effector link's subtree (not the forearm).
  void ExpectOnlyHandsTouch() const {
    const mjModel* m = robot_.sim().model();
    const mjData* d = robot_.sim().data();
    const int left_hand = robot_.BodyOfLink(left_.link), right_hand = robot_.BodyOfLink(right_.link);
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if (!IsTouching(c)) continue;
      const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
      const int other = b1 == plate_body_ ? b2 : b2 == plate_body_ ? b1 : -1;
      if (other < 0) continue;
      EXPECT_TRUE(InSubtree(m, other, left_hand) || InSubtree(m, other, right_hand))
          << "the plate touches " << mj_id2name(m, mjOBJ_BODY, other);
    }
  }

  SimulatedRobot robot_;
  MomentumObserver observer_;
  Eigen::VectorXd q_, v_, tau_;
  int plate_body_ = -1, plate_mocap_ = -1, left_arm_ = -1, right_arm_ = -1;
  LinkFrame left_, right_;
};

TEST_F(ForcePlate, OneHandStaticAndMovingContactForceMatchesMujoco) {
  Run(1.5);  // settle; the observer starts at the first cycle
  observer_.Tare();
  ContactForceEstimator estimator(robot_.model(), {{right_.link, right_.X_LP.translation, true}}, robot_.sensed_joints());
  const Eigen::Vector3d hand = Tip(right_);
  Eigen::Vector3d plate;
  LowerUntilPressed(Eigen::Vector3d(hand.x(), hand.y(), hand.z() + 0.02), {right_arm_}, 0.002, &plate);
  Run(1.0);
  ExpectOnlyHandsTouch();
  // Static: averaged over 0.3 s.
  Eigen::Vector3d truth = Eigen::Vector3d::Zero(), estimate = Eigen::Vector3d::Zero();
  for (int k = 0; k < 300; ++k) {
    Run(1e-3);
    truth += TrueForceOn(right_arm_) / 300.0;
    estimate += Estimate(&estimator)[0].force / 300.0;
  }
  ASSERT_LT(truth.z(), -5.0) << "the plate should push the hand down";
  std::printf("one hand, static: truth %.2f %.2f %.2f N, estimate %.2f %.2f %.2f N, error %.2f N\n", truth.x(), truth.y(),
              truth.z(), estimate.x(), estimate.y(), estimate.z(), (estimate - truth).norm());
  EXPECT_LT((estimate - truth).norm(), 0.03 * truth.norm() + 0.5) << "estimate " << estimate.transpose()
                                                                     << " truth " << truth.transpose();
  // Moving: the plate slides sideways and bobs while pressing; the estimate is a first-order lag
  // of τ_ext (bandwidth K_O), so the truth is filtered the same way for the comparison.
  const double gain = observer_.params().gain, dt = robot_.dt();
  Eigen::Vector3d filtered = TrueForceOn(right_arm_);
  double error2 = 0.0, truth2 = 0.0;
  const Eigen::Vector3d base = plate;
  Run(2.0, [&](double t) {
    plate = base + Eigen::Vector3d(0.0, 0.03 * std::sin(2 * M_PI * 0.5 * t), 0.004 * std::sin(2 * M_PI * 1.0 * t));
    PlacePlate(plate);
  });
  for (int k = 0; k < 2000; ++k) {
    const double t = 2.0 + k * dt;
    PlacePlate(base + Eigen::Vector3d(0.0, 0.03 * std::sin(2 * M_PI * 0.5 * t), 0.004 * std::sin(2 * M_PI * 1.0 * t)));
    Run(dt);
    filtered += gain * dt * (TrueForceOn(right_arm_) - filtered);
    error2 += (Estimate(&estimator)[0].force - filtered).squaredNorm();
    truth2 += filtered.squaredNorm();
  }
  std::printf("one hand, moving: RMS error %.1f %% of the (filtered) contact force, RMS %.1f N\n",
              100.0 * std::sqrt(error2 / truth2), std::sqrt(truth2 / 2000));
  EXPECT_LT(std::sqrt(error2 / truth2), 0.08) << "RMS relative error while moving; truth RMS " << std::sqrt(truth2 / 2000);
  EXPECT_GT(v_.cwiseAbs().maxCoeff(), 0.005) << "the arm should have moved";
}

TEST_F(ForcePlate, TwoHandsAreToldApart) {
  Run(1.5);
  observer_.Tare();
  ContactForceEstimator estimator(
      robot_.model(), {{left_.link, left_.X_LP.translation, true}, {right_.link, right_.X_LP.translation, true}},
      robot_.sensed_joints());
  const Eigen::Vector3d l = Tip(left_), r = Tip(right_);
  // The plate over both hands: the higher hand touches first, then both.
  const Eigen::Vector3d over(0.5 * (l.x() + r.x()), 0.5 * (l.y() + r.y()), std::max(l.z(), r.z()) + 0.02);
  Eigen::Vector3d plate;
  ASSERT_LT(std::abs(l.x() - r.x()), 0.08) << "both hands must be under the plate: " << l.transpose() << ", " << r.transpose();
  LowerUntilPressed(over, {left_arm_, right_arm_}, 0.002, &plate);
  Run(1.0);
  ExpectOnlyHandsTouch();
  Eigen::Vector3d truth_l = Eigen::Vector3d::Zero(), truth_r = Eigen::Vector3d::Zero();
  Eigen::Vector3d est_l = Eigen::Vector3d::Zero(), est_r = Eigen::Vector3d::Zero();
  for (int k = 0; k < 300; ++k) {
    Run(1e-3);
    truth_l += TrueForceOn(left_arm_) / 300.0;
    truth_r += TrueForceOn(right_arm_) / 300.0;
    const std::vector<ContactWrench> w = Estimate(&estimator);
    est_l += w[0].force / 300.0;
    est_r += w[1].force / 300.0;
  }
  ASSERT_LT(truth_l.z(), -2.0) << truth_l.transpose();
  ASSERT_LT(truth_r.z(), -2.0) << truth_r.transpose();
  std::printf("two hands: left truth %.2f %.2f %.2f, estimate %.2f %.2f %.2f; right truth %.2f %.2f %.2f, estimate %.2f %.2f %.2f N\n",
              truth_l.x(), truth_l.y(), truth_l.z(), est_l.x(), est_l.y(), est_l.z(), truth_r.x(), truth_r.y(), truth_r.z(),
              est_r.x(), est_r.y(), est_r.z());
  EXPECT_LT((est_l - truth_l).norm(), 0.05 * truth_l.norm() + 0.7) << est_l.transpose() << " vs " << truth_l.transpose();
  EXPECT_LT((est_r - truth_r).norm(), 0.05 * truth_r.norm() + 0.7) << est_r.transpose() << " vs " << truth_r.transpose();
}

TEST(MomentumObserver, RejectsABadGainAndAModelWithoutMasses) {
  KinematicModelBuilder b;
  b.AddLink("base");
  b.AddLink("arm");
  Joint j;
  j.name = "j";
  j.type = JointType::kContinuous;
  b.AddJoint(j, "base", "arm");
  const KinematicModel massless = std::move(b).Build();
  EXPECT_THROW(MomentumObserver(massless, MomentumObserverParams{}), std::invalid_argument);
  MomentumObserverParams bad;
  bad.gain = -1.0;
  SimulatedRobot robot(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "worlds/force_plate.xml",
                       std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "robots/centauro_like/robot.yaml");
  EXPECT_THROW(MomentumObserver(robot.model(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace marionette
