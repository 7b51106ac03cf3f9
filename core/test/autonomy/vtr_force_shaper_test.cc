// VtrForceShaper on the TPO controller: the arm keeps a force's components where its VTR is
// high, hands the rest to the base (x, y) and the pelvis (z) as Cartesian tasks, moves the base
// only along commanded components, gives z back to the arm when the pelvis is at a limit, and
// shapes a Cartesian control point's velocity as ẋ* = K W f, ν = (I − W) K f.
#include <gtest/gtest.h>

#include <memory>

#include "marionette/core/autonomy/vtr_force_shaper.h"
#include "marionette/core/control/whole_body_controller.h"
#include "marionette/core/kinematics/forward_kinematics.h"
#include "../test_robots.h"

namespace marionette {
namespace {

constexpr int kBaseX = 0, kBaseY = 1, kPelvis = 3, kShYaw = 4, kShPitch = 5, kElbow = 6;

class VtrShaperTest : public ::testing::Test {
 protected:
  VtrShaperTest() : model_(testing::MobileArm()) {
    const int n = model_.num_q();
    TpoParams p;
    p.suit.dead_zone_m = 0.0;
    p.suit.filter_time_constant_s = 0.0;
    p.admittance.mass = Eigen::VectorXd::Ones(n);
    p.admittance.stiffness = Eigen::VectorXd::Zero(n);
    p.admittance.damping = Eigen::VectorXd::Constant(n, 5.0);
    p.admittance.q_eq = Eigen::VectorXd::Zero(n);
    ControlPointParams hand{"hand", ControlPointKind::kPostural, model_.LinkIndex("hand")};
    hand.joints = {kShYaw, kShPitch, kElbow};
    ControlPointParams hand_cart{"hand_cartesian", ControlPointKind::kCartesian, model_.LinkIndex("hand")};
    hand_cart.joints = {kShYaw, kShPitch, kElbow};
    hand_cart.linear_gain = Eigen::Vector3d(0.5, 0.5, 0.5);
    hand_cart.task_rows << 1, 1, 1, 0, 0, 0;
    ControlPointParams locomotion{"locomotion", ControlPointKind::kCartesian, model_.LinkIndex("base")};
    locomotion.joints = {kBaseX, kBaseY, 2};
    locomotion.linear_gain = Eigen::Vector3d(0.8, 0.8, 0);
    locomotion.task_rows << 1, 1, 0, 0, 0, 1;
    ControlPointParams squat{"squat", ControlPointKind::kCartesian, model_.LinkIndex("pelvis")};
    squat.joints = {kPelvis};
    squat.linear_gain = Eigen::Vector3d(0, 0, 0.3);
    squat.task_rows << 0, 0, 1, 0, 0, 0;
    p.control_points = {hand, hand_cart, locomotion, squat};
    p.initial_control_point = {"hand", "hand"};
    p.base_link = model_.LinkIndex("base");
    p.base_share_planar_control_point = 2;
    p.base_share_height_control_point = 3;
    controller_ = std::make_unique<TpoController>(model_, p);
    VtrShaperParams v;
    v.thresholds.d = Eigen::Vector3d::Constant(0.25);
    v.thresholds.delta = Eigen::Vector3d::Constant(0.05);
    v.postural_base_gain = Eigen::Vector3d(0.8, 0.8, 0.3);
    v.control_points = {0, 1};
    v.base_link = p.base_link;
    v.height_joint = kPelvis;
    v.height_lower = -0.3;
    v.height_upper = 0.1;
    shaper_ = std::make_unique<VtrForceShaper>(model_, controller_->params(), v);
    controller_->SetForceShaper(shaper_.get());
    WholeBodyParams wb;
    wb.velocity_limit = Eigen::VectorXd::Constant(n, 10.0);
    wb.acceleration_limit = Eigen::VectorXd::Constant(n, 1e4);
    wb.driven.assign(n, 1);
    for (int i = 0; i < n; ++i) wb.io_joint_q.push_back(i);
    wb_ = std::make_unique<WholeBodyController>(model_, wb);
    state_.q = Eigen::VectorXd::Zero(n);
    state_.qdot = Eigen::VectorXd::Zero(n);
  }
  void Pose(double sh_pitch, double elbow, double pelvis = 0.0) {
    state_.q[kShPitch] = sh_pitch;
    state_.q[kElbow] = elbow;
    state_.q[kPelvis] = pelvis;
    wb_->Reset(state_);
  }
  // One input pulling with force f (base frame: robot yaw 0, k_cam 1.8 N/m) on `cp`.
  void Push(const Eigen::Vector3d& f, const std::string& cp = "hand") {
    controller_->HandleEvent({0.0, InputSide::kRight, OperatorEventType::kSetControlPoint, cp}, wb_->data());
    controller_->HandleEvent({0.0, InputSide::kRight, OperatorEventType::kActivate}, wb_->data());
    const Eigen::Vector3d r = f / 1.8;
    RigidTransform X;
    controller_->HandleSample({0.99, InputSide::kRight, X});
    X.translation = r;
    controller_->HandleSample({1.0, InputSide::kRight, X});
    wb_->Update(state_);
    controller_->Step(1.0, wb_->q(), wb_.get());
    RobotCommand command;
    command.q_ref.resize(model_.num_q());
    command.qdot_ref.resize(model_.num_q());
    wb_->Solve(&command);
    controller_->AfterSolve(*wb_);
  }
  const AppliedForce& Applied() { return controller_->applied_forces().at(0); }

  KinematicModel model_;
  std::unique_ptr<TpoController> controller_;
  std::unique_ptr<VtrForceShaper> shaper_;
  std::unique_ptr<WholeBodyController> wb_;
  RobotState state_;
};

TEST_F(VtrShaperTest, ABentArmKeepsTheWholeForceAndTheBaseStaysStill) {
  Pose(-0.5, 1.8);  // elbow well bent: every β above d + Δ
  Push(Eigen::Vector3d(0.3, -0.2, 0.1));
  const VtrShapingState& s = shaper_->state(0);
  ASSERT_TRUE(s.shaped);
  EXPECT_GT(s.beta.minCoeff(), 0.3);
  EXPECT_TRUE(Applied().W.isIdentity(0.0));
  EXPECT_TRUE(Applied().f_shaped_B.isApprox(Eigen::Vector3d(0.3, -0.2, 0.1), 1e-9));
  EXPECT_TRUE(controller_->base_share().isZero(0.0));
  for (int qi : {kBaseX, kBaseY, kPelvis}) EXPECT_EQ(wb_->qdot()[qi], 0.0) << qi;
}

TEST_F(VtrShaperTest, AStretchedArmHandsTheLowVtrComponentToTheBase) {
  Pose(0.0, 0.05);  // arm straight ahead: it can hardly move along x
  Push(Eigen::Vector3d(0.5, 0.0, 0.0));
  const VtrShapingState& s = shaper_->state(0);
  EXPECT_LT(s.beta.x(), 0.2);
  EXPECT_EQ(s.weights.x(), 0.0);
  EXPECT_NEAR(Applied().f_shaped_B.x(), 0.0, 1e-12);
  // ν_x = K_ν,x (1 − w_x) f_x, driven by the locomotion control point's task.
  EXPECT_NEAR(controller_->base_share().x(), 0.8 * 0.5, 1e-9);
  EXPECT_NEAR(wb_->qdot()[kBaseX], 0.4, 1e-6);
  EXPECT_NEAR(wb_->qdot()[kBaseY], 0.0, 1e-9);
  EXPECT_NEAR(wb_->qdot()[kPelvis], 0.0, 1e-9);
}

TEST_F(VtrShaperTest, NothingMovesAlongAnAxisTheOperatorDidNotCommand) {
  Pose(0.0, 0.05);  // β_x low, but the force has no x component
  Push(Eigen::Vector3d(0.0, 0.0, 0.4));
  EXPECT_EQ(shaper_->state(0).weights.x(), 0.0);
  EXPECT_EQ(controller_->base_share().x(), 0.0);
  EXPECT_EQ(controller_->base_share().y(), 0.0);
  EXPECT_EQ(wb_->qdot()[kBaseX], 0.0);
  EXPECT_EQ(wb_->qdot()[kBaseY], 0.0);
}

TEST_F(VtrShaperTest, ThePelvisTakesZUntilItsLimitThenTheArmDoes) {
  Pose(-1.5, 0.05);  // arm straight up: β_z low
  Push(Eigen::Vector3d(0.0, 0.0, 0.5));
  EXPECT_LT(shaper_->state(0).weights.z(), 1.0);
  EXPECT_FALSE(shaper_->state(0).height_saturated);
  const double expected = 0.3 * (1.0 - shaper_->state(0).weights.z()) * 0.5;
  EXPECT_NEAR(controller_->base_share().z(), expected, 1e-9);
  EXPECT_NEAR(wb_->qdot()[kPelvis], expected, 1e-6);
  // Pelvis at its upper limit: z goes back to the arm.
  Pose(-1.5, 0.05, 0.1);
  Push(Eigen::Vector3d(0.0, 0.0, 0.5));
  EXPECT_TRUE(shaper_->state(0).height_saturated);
  EXPECT_EQ(Applied().W(2, 2), 1.0);
  EXPECT_EQ(controller_->base_share().z(), 0.0);
  // ... but pushing down it may still lower the pelvis.
  Pose(-1.5, 0.05, 0.1);
  Push(Eigen::Vector3d(0.0, 0.0, -0.5));
  EXPECT_FALSE(shaper_->state(0).height_saturated);
}

TEST_F(VtrShaperTest, CartesianControlPointsSplitTheirVelocity) {
  Pose(0.0, 0.05);
  Push(Eigen::Vector3d(0.4, 0.0, 0.0), "hand_cartesian");
  const VtrShapingState& s = shaper_->state(1);
  ASSERT_TRUE(s.shaped);
  // ν = (I − W) K f with the control point's own gain K = 0.5.
  EXPECT_NEAR(controller_->base_share().x(), (1.0 - s.weights.x()) * 0.5 * 0.4, 1e-9);
  EXPECT_NEAR(Applied().f_shaped_B.x(), s.weights.x() * 0.4, 1e-12);
}

TEST_F(VtrShaperTest, ShapingDoesNotAllocate) {
  Pose(0.0, 0.05);
  Push(Eigen::Vector3d(0.5, 0.1, 0.2));
  AppliedForce force;
  force.control_point = 0;
  force.f_B = Eigen::Vector3d(0.5, 0.1, 0.2);
  Eigen::Vector3d share = Eigen::Vector3d::Zero();
  Eigen::internal::set_is_malloc_allowed(false);
  shaper_->BeginCycle();
  shaper_->Shape(wb_->data(), wb_->q(), 0, &force, &share);
  VtrShapingState measured;
  ManipulabilityEllipsoid ellipsoid;
  shaper_->Measure(wb_->data(), 0, &measured, &ellipsoid);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_GT(share.norm(), 0.0);
  EXPECT_TRUE(measured.beta.isApprox(shaper_->state(0).beta));
}

TEST_F(VtrShaperTest, BadParametersAreRejectedNamingTheField) {
  VtrShaperParams v = shaper_->params();
  v.postural_base_gain.y() = -1.0;
  try {
    VtrForceShaper bad(model_, controller_->params(), v);
    FAIL() << "accepted a negative gain";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("base_gain.y"), std::string::npos) << e.what();
  }
  v = shaper_->params();
  v.thresholds.delta.z() = 0.0;
  EXPECT_THROW(VtrForceShaper(model_, controller_->params(), v), std::invalid_argument);
  v = shaper_->params();
  v.control_points = {7};
  EXPECT_THROW(VtrForceShaper(model_, controller_->params(), v), std::invalid_argument);
  v = shaper_->params();
  v.height_lower = 1.0;
  EXPECT_THROW(VtrForceShaper(model_, controller_->params(), v), std::invalid_argument);
}

TEST(VtrMax, BoundsTheVtrOfEveryConfiguration) {
  const KinematicModel model = testing::MobileArm();
  const std::vector<int> arm = {kShYaw, kShPitch, kElbow};
  const int hand = model.LinkIndex("hand"), base = model.LinkIndex("base");
  const Eigen::Vector3d beta_max = EstimateMaxVtr(model, hand, Eigen::Vector3d::Zero(), arm, base, 3000);
  // A 2 x 0.4 m arm: at most the 0.8 m lever times the joint speed, and well above 0.
  EXPECT_GT(beta_max.minCoeff(), 0.3);
  EXPECT_LT(beta_max.maxCoeff(), 0.8 * std::sqrt(3.0) + 1e-9);
  KinematicData data(model);
  Eigen::MatrixXd J(3, model.num_q()), Ja(3, 3);
  for (double pitch : {-1.0, 0.0, 0.7})
    for (double elbow : {0.3, 1.2, 2.0}) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_q());
      q[kShPitch] = pitch;
      q[kElbow] = elbow;
      ForwardKinematics(model, q, &data);
      PointLinearJacobian(model, data, hand, Eigen::Vector3d::Zero(), J);
      for (int k = 0; k < 3; ++k) Ja.col(k) = J.col(arm[k]);
      const Eigen::Vector3d beta = VelocityTransmissionRatios(Ja);
      EXPECT_TRUE((beta.array() <= beta_max.array() * 1.05).all()) << beta.transpose() << " vs " << beta_max.transpose();
    }
}

}  // namespace
}  // namespace marionette
