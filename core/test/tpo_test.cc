#include <gtest/gtest.h>

#include "marionette/core/tpo/tpo_controller.h"
#include "test_robots.h"

namespace marionette {
namespace {

RigidTransform At(double x, double y, double z) {
  RigidTransform X;
  X.translation = Eigen::Vector3d(x, y, z);
  return X;
}

TEST(VirtualForce, IsZeroInsideDeadZoneAndGrowsContinuouslyOutside) {
  EXPECT_TRUE(ApplyDeadZone(Eigen::Vector3d(0.01, 0.01, 0), 0.02).isZero());
  EXPECT_TRUE(ApplyDeadZone(Eigen::Vector3d(0.05, 0, 0), 0.02).isApprox(Eigen::Vector3d(0.03, 0, 0)));
  EXPECT_NEAR(ApplyDeadZone(Eigen::Vector3d(0.0201, 0, 0), 0.02).norm(), 1e-4, 1e-12);
}

TEST(VirtualForce, IsKcamTimesDisplacementFromTheReference) {
  VirtualForceParams p;
  p.k_cam = 1.8;
  p.dead_zone_m = 0.0;
  p.filter_time_constant_s = 0.0;
  VirtualForceState s;
  RigidTransform ref = At(1.0, 2.0, 0.5);
  ref.rotation = RotationFromRpy(0, 0, M_PI / 2);  // reference turned 90 degrees
  ASSERT_TRUE(UpdateVirtualForce(p, 0.0, ref, &s));  // first sample sets the reference
  EXPECT_TRUE(s.f_B.isZero());
  // Moving 0.1 m along world +y is +x in the turned reference frame: f = 1.8 * 0.1 along x.
  ASSERT_TRUE(UpdateVirtualForce(p, 0.01, At(1.0, 2.1, 0.5), &s));
  EXPECT_TRUE(s.f_B.isApprox(Eigen::Vector3d(0.18, 0, 0), 1e-12)) << s.f_B.transpose();
  // Reset: the current pose becomes zero.
  RequestReferenceReset(&s);
  UpdateVirtualForce(p, 0.02, At(1.0, 2.1, 0.5), &s);
  EXPECT_TRUE(s.f_B.isZero());
}

TEST(VirtualForce, FilterSmoothsAStep) {
  VirtualForceParams p;
  p.dead_zone_m = 0.0;
  p.filter_time_constant_s = 0.05;
  VirtualForceState s;
  UpdateVirtualForce(p, 0.0, At(0, 0, 0), &s);
  UpdateVirtualForce(p, 0.01, At(0.1, 0, 0), &s);
  // One 10 ms sample through a 50 ms first-order filter: 1 - exp(-0.2) of the step.
  EXPECT_NEAR(s.f_B.x(), 1.8 * 0.1 * (1 - std::exp(-0.2)), 1e-12);
}

TEST(VirtualForce, NonFiniteSamplesAreRejectedAndStaleInputGivesZero) {
  VirtualForceParams p;
  p.dead_zone_m = 0.0;
  p.filter_time_constant_s = 0.0;
  VirtualForceState s;
  UpdateVirtualForce(p, 0.0, At(0, 0, 0), &s);
  UpdateVirtualForce(p, 0.01, At(0.1, 0, 0), &s);
  EXPECT_FALSE(UpdateVirtualForce(p, 0.02, At(std::nan(""), 0, 0), &s));
  EXPECT_TRUE(s.f_B.allFinite());
  EXPECT_FALSE(CheckStale(p, 0.05, &s));
  EXPECT_TRUE(CheckStale(p, 0.2, &s));
  EXPECT_TRUE(s.f_B.isZero());
}

TEST(JointAdmittance, MatchesHandComputedSteps) {
  // M = 2, K = 10, D = 4, q_eq = 0.5, q = 0.3, τ = 1, Δt = 0.1, q̇_ref(t−1) = 0.2:
  // q̈ = (10 * 0.2 − 4 * 0.2 + 1) / 2 = 1.1 ; q̇ = 0.2 + 0.11 = 0.31 ; q_ref = 1 + 0.031.
  JointAdmittanceParams p;
  p.mass = Eigen::VectorXd::Constant(1, 2.0);
  p.stiffness = Eigen::VectorXd::Constant(1, 10.0);
  p.damping = Eigen::VectorXd::Constant(1, 4.0);
  p.q_eq = Eigen::VectorXd::Constant(1, 0.5);
  JointAdmittanceState s;
  s.q_ref = Eigen::VectorXd::Constant(1, 1.0);
  s.qdot_ref = Eigen::VectorXd::Constant(1, 0.2);
  StepJointAdmittance(p, 0.1, Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Constant(1, 1.0), {1}, &s);
  EXPECT_NEAR(s.qdot_ref[0], 0.31, 1e-12);
  EXPECT_NEAR(s.q_ref[0], 1.031, 1e-12);
  // K = 0: no elastic return.
  p.stiffness[0] = 0.0;
  s.qdot_ref[0] = 0.0;
  StepJointAdmittance(p, 0.1, Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Zero(1), {1}, &s);
  EXPECT_EQ(s.qdot_ref[0], 0.0);
}

TEST(JointAdmittance, RejectsNonPositiveMassNamingTheJoint) {
  JointAdmittanceParams p;
  p.mass = Eigen::Vector2d(1.0, 0.0);
  p.stiffness = p.damping = p.q_eq = Eigen::Vector2d::Zero();
  try {
    ValidateJointAdmittanceParams(p, {"shoulder", "elbow"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'elbow': admittance mass 0"), std::string::npos) << e.what();
  }
}

// Fixture on the branching test robot: arm "a" (a_j1, a_j2, a_j3 → a_tool) and arm "b"
// (b_j1, b_j2), mirrored twins a_tool <-> b2.
class TpoControllerTest : public ::testing::Test {
 protected:
  TpoControllerTest() : model_(testing::BranchingRobot()) {
    const int n = model_.num_q();
    TpoParams p;
    p.suit.dead_zone_m = 0.0;
    p.suit.filter_time_constant_s = 0.0;
    p.admittance.mass = Eigen::VectorXd::Ones(n);
    p.admittance.stiffness = Eigen::VectorXd::Zero(n);
    p.admittance.damping = Eigen::VectorXd::Constant(n, 5.0);
    p.admittance.q_eq = Eigen::VectorXd::Zero(n);
    ControlPointParams tool{"tool", ControlPointKind::kPostural, model_.LinkIndex("a_tool")};
    tool.joints = {2, 3, 4};  // a_j1, a_j2, a_j3
    tool.twin = "b_tip";
    ControlPointParams elbow{"elbow", ControlPointKind::kPostural, model_.LinkIndex("a2")};
    elbow.joints = {2, 3, 4};
    ControlPointParams b_tip{"b_tip", ControlPointKind::kPostural, model_.LinkIndex("b2")};
    b_tip.joints = {5, 6};
    b_tip.twin = "tool";
    ControlPointParams cart{"cart", ControlPointKind::kCartesian, model_.LinkIndex("cart")};
    cart.joints = {0};
    cart.linear_gain = Eigen::Vector3d(0.5, 0, 0);
    cart.task_rows << 1, 0, 0, 0, 0, 0;
    p.control_points = {tool, elbow, b_tip, cart};
    p.initial_control_point = {"elbow", "tool"};
    p.base_link = model_.LinkIndex("base");
    controller_ = std::make_unique<TpoController>(model_, p);
    WholeBodyParams wb;
    wb.velocity_limit = Eigen::VectorXd::Constant(n, 10.0);
    wb.acceleration_limit = Eigen::VectorXd::Constant(n, 1e4);
    wb.driven.assign(n, 1);
    wb.io_joint_q = {0, 1, 2, 3, 4, 5, 6};
    wb_ = std::make_unique<WholeBodyController>(model_, wb);
    state_.q = Eigen::VectorXd::Constant(n, 0.05);  // inside every joint's limits
    state_.qdot = Eigen::VectorXd::Zero(n);
    wb_->Reset(state_);
  }
  void Activate(InputSide side) { controller_->HandleEvent({0.0, side, OperatorEventType::kActivate}, wb_->data()); }
  void Pull(InputSide side, const Eigen::Vector3d& r, double t) {
    controller_->HandleSample({t - 0.01, side, RigidTransform{}});
    controller_->HandleSample({t, side, At(r.x(), r.y(), r.z())});
  }
  void Cycle(double t) {
    wb_->Update(state_);
    controller_->Step(t, wb_->q(), wb_.get());
    RobotCommand command;
    command.q_ref.resize(model_.num_q());
    command.qdot_ref.resize(model_.num_q());
    wb_->Solve(&command);
    controller_->AfterSolve(*wb_);
  }
  Eigen::MatrixXd LinearJacobian(const std::string& link) {
    Eigen::MatrixXd J(3, model_.num_q());
    PointLinearJacobian(model_, wb_->data(), model_.LinkIndex(link), Eigen::Vector3d::Zero(), J);
    return J;
  }
  KinematicModel model_;
  std::unique_ptr<TpoController> controller_;
  std::unique_ptr<WholeBodyController> wb_;
  RobotState state_;
};

TEST_F(TpoControllerTest, PosturalTorqueIsJacobianTransposeTimesForceOnTheChainOnly) {
  Activate(InputSide::kRight);  // right input on "tool"
  Pull(InputSide::kRight, Eigen::Vector3d(0.1, 0.0, 0.05), 1.0);
  Cycle(1.0);
  const Eigen::Vector3d f(0.18, 0.0, 0.09);
  const Eigen::VectorXd expected = LinearJacobian("a_tool").transpose() * f;
  const Eigen::VectorXd& tau = controller_->input_torque(InputSide::kRight);
  for (int qi : {2, 3, 4}) EXPECT_NEAR(tau[qi], expected[qi], 1e-12) << qi;
  for (int qi : {0, 1, 5, 6}) EXPECT_EQ(tau[qi], 0.0) << qi;  // not on the control point's chain
  // Admittance moved the chain's joints in the torque's direction (M = 1, D = 5, K = 0).
  for (int qi : {2, 3, 4}) EXPECT_NEAR(wb_->qdot()[qi], expected[qi] * wb_->params().dt, 1e-9);
  EXPECT_EQ(wb_->qdot()[0], 0.0);  // everything else held
}

TEST_F(TpoControllerTest, BlockingLinkLeavesRootJointsToTheAncestorForce) {
  Activate(InputSide::kLeft);   // elbow (a2): chain a_j1, a_j2
  Activate(InputSide::kRight);  // tool (a_tool): chain a_j1, a_j2, a_j3
  controller_->HandleEvent({0.0, InputSide::kLeft, OperatorEventType::kBlocking, "", true}, wb_->data());
  Pull(InputSide::kLeft, Eigen::Vector3d(0.0, 0.1, 0.0), 1.0);
  Pull(InputSide::kRight, Eigen::Vector3d(0.1, 0.0, 0.0), 1.0);
  Cycle(1.0);
  const Eigen::VectorXd& tau_tool = controller_->input_torque(InputSide::kRight);
  const Eigen::VectorXd& tau_elbow = controller_->input_torque(InputSide::kLeft);
  // The elbow's chain (a_j1, a_j2) belongs to the elbow force only.
  EXPECT_EQ(tau_tool[2], 0.0);
  EXPECT_EQ(tau_tool[3], 0.0);
  const Eigen::VectorXd expected_tool = LinearJacobian("a_tool").transpose() * Eigen::Vector3d(0.18, 0, 0);
  EXPECT_NEAR(tau_tool[4], expected_tool[4], 1e-12);
  const Eigen::VectorXd expected_elbow = LinearJacobian("a2").transpose() * Eigen::Vector3d(0, 0.18, 0);
  EXPECT_NEAR(tau_elbow[2], expected_elbow[2], 1e-12);
  EXPECT_NEAR(tau_elbow[3], expected_elbow[3], 1e-12);
  // Without Blocking Link both forces sum on the shared joints.
  controller_->HandleEvent({0.0, InputSide::kLeft, OperatorEventType::kBlocking, "", false}, wb_->data());
  Cycle(1.001);
  EXPECT_NEAR(controller_->input_torque(InputSide::kRight)[2], expected_tool[2], 1e-6);
}

TEST_F(TpoControllerTest, MirroringAppliesTheReflectedForceOnTheTwin) {
  Activate(InputSide::kRight);  // tool, twin b_tip
  controller_->HandleEvent({0.0, InputSide::kRight, OperatorEventType::kMirror, "", true}, wb_->data());
  Pull(InputSide::kRight, Eigen::Vector3d(0.05, 0.1, -0.02), 1.0);
  Cycle(1.0);
  ASSERT_EQ(controller_->applied_forces().size(), 2u);
  const AppliedForce& mirrored = controller_->applied_forces()[1];
  EXPECT_TRUE(mirrored.mirrored);
  EXPECT_EQ(controller_->params().control_points[mirrored.control_point].name, "b_tip");
  EXPECT_TRUE(mirrored.f_B.isApprox(Eigen::Vector3d(0.09, -0.18, -0.036), 1e-12)) << mirrored.f_B.transpose();
  const Eigen::VectorXd expected = LinearJacobian("b2").transpose() * mirrored.f_B;
  EXPECT_NEAR(controller_->input_torque(InputSide::kRight)[5], expected[5], 1e-12);
  EXPECT_NEAR(controller_->input_torque(InputSide::kRight)[6], expected[6], 1e-12);
}

TEST_F(TpoControllerTest, CartesianControlPointCommandsVelocityThroughTheIk) {
  Activate(InputSide::kLeft);
  ASSERT_TRUE(controller_->HandleEvent({0.0, InputSide::kLeft, OperatorEventType::kSetControlPoint, "cart"}, wb_->data()));
  EXPECT_EQ(controller_->control_point_switches(), 1);
  Pull(InputSide::kLeft, Eigen::Vector3d(0.2, 0.3, 0.0), 1.0);
  Cycle(1.0);
  // ẋ = K f = 0.5 * 1.8 * 0.2 along x; the slide joint moves the cart exactly so.
  EXPECT_NEAR(wb_->qdot()[0], 0.5 * 0.36, 1e-9);
  for (int qi = 1; qi < model_.num_q(); ++qi) EXPECT_EQ(wb_->qdot()[qi], 0.0);
}

TEST_F(TpoControllerTest, StaleInputStopsItsJointsWithinStopTime) {
  Activate(InputSide::kRight);
  Pull(InputSide::kRight, Eigen::Vector3d(0.3, 0.0, 0.0), 1.0);
  double t = 1.0;
  for (int k = 0; k < 300; ++k, t += 0.001) {
    controller_->HandleSample({t, InputSide::kRight, At(0.3, 0, 0)});
    Cycle(t);
  }
  EXPECT_GT(wb_->qdot().cwiseAbs().maxCoeff(), 1e-3);
  // Samples stop: after the 0.1 s timeout the force is zero, and within 0.2 s more, rest.
  for (int k = 0; k < 310; ++k, t += 0.001) Cycle(t);
  EXPECT_TRUE(controller_->inputs()[1].stale);
  EXPECT_EQ(controller_->stale_events(), 1);
  EXPECT_EQ(wb_->qdot().cwiseAbs().maxCoeff(), 0.0);
}

TEST_F(TpoControllerTest, UnknownControlPointIsRejectedAndCounted) {
  EXPECT_FALSE(controller_->HandleEvent({0.0, InputSide::kLeft, OperatorEventType::kSetControlPoint, "nope"}, wb_->data()));
  EXPECT_EQ(controller_->rejected_events(), 1);
}

TEST(PoseTrajectory, PassesThroughEveryWaypointWithZeroVelocity) {
  std::vector<RigidTransform> poses = {At(0, 0, 0), At(0.3, 0, 0), At(0.3, 0.2, 0.1)};
  poses[2].rotation = RotationFromRpy(0, 0, 0.5);
  const PoseTrajectory trajectory(poses, 0.1, 0.5);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const PoseTrajectorySample s = trajectory.Evaluate(trajectory.times()[i]);
    EXPECT_LT((s.X_WP.translation - poses[i].translation).norm(), 1e-12);
    EXPECT_LT(s.v_WP.norm(), 1e-12);
  }
  EXPECT_TRUE(trajectory.Evaluate(trajectory.duration()).X_WP.rotation.isApprox(poses[2].rotation, 1e-12));
  // Speed stays within the limit (quintic peak = 1.875 × mean).
  double max_speed = 0;
  for (double t = 0; t < trajectory.duration(); t += 0.01) max_speed = std::max(max_speed, trajectory.Evaluate(t).v_WP.norm());
  EXPECT_LE(max_speed, 0.1 + 1e-9);
}

}  // namespace
}  // namespace marionette
