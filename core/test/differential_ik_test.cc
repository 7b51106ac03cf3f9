#include <gtest/gtest.h>

#include <random>

#include "marionette/core/control/differential_ik.h"
#include "marionette/core/control/joint_velocity_bounds.h"
#include "marionette/core/control/whole_body_controller.h"
#include "test_robots.h"

namespace marionette {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

class DifferentialIkTest : public ::testing::Test {
 protected:
  DifferentialIkTest() : model_(testing::BranchingRobot()), data_(model_) {
    q_ = Eigen::VectorXd::Constant(model_.num_q(), 0.3);
    ForwardKinematics(model_, q_, &data_);
  }
  Eigen::MatrixXd Jacobian(int link, const Eigen::Vector3d& p = Eigen::Vector3d::Zero()) {
    Eigen::MatrixXd J(6, model_.num_q());
    PointJacobian(model_, data_, link, p, J);
    return J;
  }
  KinematicModel model_;
  KinematicData data_;
  Eigen::VectorXd q_;
};

TEST_F(DifferentialIkTest, AchievesAFeasiblePositionTaskExactly) {
  DifferentialIk ik(model_, {}, 4);
  CartesianTask task;
  task.link = model_.LinkIndex("a_tool");
  task.velocity << 0.05, -0.02, 0.03, 0, 0, 0;
  task.weights << 1, 1, 1, 0, 0, 0;
  ik.AddTask(task);
  Eigen::VectorXd qdot(model_.num_q());
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(model_.num_q(), -kInf);
  const Eigen::VectorXd hi = Eigen::VectorXd::Constant(model_.num_q(), kInf);
  const IkResult result = ik.Solve(data_, lo, hi, qdot);
  EXPECT_EQ(result.status, IkStatus::kOk);
  EXPECT_LT((Jacobian(task.link).topRows<3>() * qdot - task.velocity.head<3>()).norm(), 1e-9);
}

TEST_F(DifferentialIkTest, LowerPriorityTaskNeverDisturbsHigherOne) {
  DifferentialIk ik(model_, {}, 4);
  CartesianTask primary;
  primary.priority = 0;
  primary.link = model_.LinkIndex("a_tool");
  primary.velocity << 0.1, 0, 0, 0, 0, 0;
  primary.weights << 1, 1, 1, 0, 0, 0;
  CartesianTask secondary;  // conflicts: asks the same tool to move the other way
  secondary.priority = 1;
  secondary.link = primary.link;
  secondary.velocity << -0.1, 0.2, 0, 0.5, 0.5, 0.5;
  ik.AddTask(secondary);
  ik.AddTask(primary);
  ik.SetPosture(Eigen::VectorXd::Constant(model_.num_q(), 1.0), Eigen::VectorXd::Ones(model_.num_q()));
  Eigen::VectorXd qdot(model_.num_q());
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(model_.num_q(), -kInf);
  const Eigen::VectorXd hi = Eigen::VectorXd::Constant(model_.num_q(), kInf);
  ik.Solve(data_, lo, hi, qdot);
  EXPECT_LT((Jacobian(primary.link).topRows<3>() * qdot - primary.velocity.head<3>()).norm(), 1e-9);
}

TEST_F(DifferentialIkTest, SaturatesJointsAndKeepsPrimaryTaskWhenRedundancyAllows) {
  // Arm "a" alone has 5 DoF for a 3-D task; tight bounds on one joint must be honoured
  // exactly and the task still achieved with the others.
  DifferentialIk ik(model_, {}, 4);
  CartesianTask task;
  task.link = model_.LinkIndex("a_tool");
  task.velocity << 0.05, 0.05, 0.0, 0, 0, 0;
  task.weights << 1, 1, 1, 0, 0, 0;
  ik.AddTask(task);
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(model_.num_q(), -1.0);
  Eigen::VectorXd hi = Eigen::VectorXd::Constant(model_.num_q(), 1.0);
  Eigen::VectorXd qdot(model_.num_q());
  ik.Solve(data_, lo, hi, qdot);
  const Eigen::VectorXd free_solution = qdot;
  int busiest = 0;
  free_solution.cwiseAbs().maxCoeff(&busiest);
  lo[busiest] = -0.1 * std::abs(free_solution[busiest]);
  hi[busiest] = 0.1 * std::abs(free_solution[busiest]);
  const IkResult result = ik.Solve(data_, lo, hi, qdot);
  EXPECT_EQ(result.status, IkStatus::kSaturated);
  EXPECT_GE(result.saturated_joints, 1);
  EXPECT_LE(qdot[busiest], hi[busiest] + 1e-15);
  EXPECT_GE(qdot[busiest], lo[busiest] - 1e-15);
  EXPECT_LT((Jacobian(task.link).topRows<3>() * qdot - task.velocity.head<3>()).norm(), 1e-8);
}

TEST_F(DifferentialIkTest, NeverExceedsBoundsForRandomTasks) {
  DifferentialIk ik(model_, {}, 4);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd qdot(model_.num_q());
  for (int trial = 0; trial < 200; ++trial) {
    ik.ClearTasks();
    for (const char* link : {"a_tool", "b2"}) {
      CartesianTask task;
      task.link = model_.LinkIndex(link);
      task.priority = trial % 2;
      for (int r = 0; r < 6; ++r) task.velocity[r] = 2.0 * u(rng);
      ik.AddTask(task);
    }
    Eigen::VectorXd lo(model_.num_q()), hi(model_.num_q());
    for (int i = 0; i < model_.num_q(); ++i) {
      lo[i] = -0.5 * std::abs(u(rng));
      hi[i] = 0.5 * std::abs(u(rng));
    }
    ik.Solve(data_, lo, hi, qdot);
    ASSERT_TRUE(qdot.allFinite());
    for (int i = 0; i < model_.num_q(); ++i) {
      ASSERT_LE(qdot[i], hi[i]);
      ASSERT_GE(qdot[i], lo[i]);
    }
  }
}

TEST_F(DifferentialIkTest, StaysBoundedAtASingularity) {
  // Planar 2-link arm stretched straight: the radial direction is singular.
  KinematicModelBuilder b;
  for (const char* name : {"root", "l1", "l2", "tip"}) b.AddLink(name);
  Joint j;
  j.type = JointType::kRevolute;
  j.axis_J = Eigen::Vector3d::UnitZ();
  j.limits = {-3, 3, 2, 10};
  j.name = "j1";
  b.AddJoint(j, "root", "l1");
  j.name = "j2";
  j.X_PJ.translation = Eigen::Vector3d(1, 0, 0);
  b.AddJoint(j, "l1", "l2");
  Joint fixed;
  fixed.name = "tip_joint";
  fixed.X_PJ.translation = Eigen::Vector3d(1, 0, 0);
  b.AddJoint(fixed, "l2", "tip");
  const KinematicModel arm = std::move(b).Build();
  KinematicData data(arm);
  const Eigen::Vector2d q(0.0, 1e-6);
  ForwardKinematics(arm, q, &data);
  DifferentialIk ik(arm, {}, 1);
  CartesianTask task;
  task.link = arm.LinkIndex("tip");
  task.velocity << 0.5, 0.0, 0, 0, 0, 0;  // pull outwards along the stretched arm
  task.weights << 1, 1, 0, 0, 0, 0;
  ik.AddTask(task);
  Eigen::VectorXd qdot(2);
  const IkResult result =
      ik.Solve(data, Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d::Constant(kInf), qdot);
  EXPECT_TRUE(qdot.allFinite());
  EXPECT_LT(qdot.norm(), 1.0);
  EXPECT_LT(result.min_singular_value, 1e-3);
}

TEST_F(DifferentialIkTest, InequalityTaskBindsOnlyWhenViolated) {
  const int tool = model_.LinkIndex("a_tool");
  CartesianTask limit;  // the tool may not move along +x faster than 0.01 m/s
  limit.priority = 0;
  limit.link = tool;
  limit.upper_bound_only = true;
  limit.velocity << 0.01, 0, 0, 0, 0, 0;
  limit.weights << 1, 0, 0, 0, 0, 0;
  CartesianTask motion;
  motion.priority = 1;
  motion.link = tool;
  motion.weights << 1, 1, 1, 0, 0, 0;
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(model_.num_q(), -kInf);
  const Eigen::VectorXd hi = Eigen::VectorXd::Constant(model_.num_q(), kInf);
  Eigen::VectorXd qdot(model_.num_q());
  DifferentialIk ik(model_, {}, 4);
  for (const double vx : {0.1, -0.1}) {
    ik.ClearTasks();
    motion.velocity << vx, 0.05, 0, 0, 0, 0;
    ik.AddTask(limit);
    ik.AddTask(motion);
    ik.Solve(data_, lo, hi, qdot);
    const Eigen::Vector3d v = Jacobian(tool).topRows<3>() * qdot;
    if (vx > 0) {
      EXPECT_NEAR(v.x(), 0.01, 1e-9);  // held at the bound
      EXPECT_NEAR(v.y(), 0.05, 1e-9);  // the rest of the task still done
    } else {
      EXPECT_LT((v - motion.velocity.head<3>()).norm(), 1e-9);  // inactive: task exact
    }
  }
}

TEST_F(DifferentialIkTest, RowTaskIsMetAndOutranksLowerPriorities) {
  DifferentialIk ik(model_, {}, 4);
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(model_.num_q());
  row[2] = 1.0;
  row[3] = -1.0;  // a_j1 − a_j2 = 0.3
  ASSERT_TRUE(ik.AddRowTask(0, row, 0.3, false));
  CartesianTask task;
  task.priority = 1;
  task.link = model_.LinkIndex("a_tool");
  task.velocity << 0.2, 0.1, 0, 0, 0, 0;
  task.weights << 1, 1, 1, 0, 0, 0;
  ik.AddTask(task);
  Eigen::VectorXd qdot(model_.num_q());
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(model_.num_q(), -kInf);
  const Eigen::VectorXd hi = Eigen::VectorXd::Constant(model_.num_q(), kInf);
  ik.Solve(data_, lo, hi, qdot);
  EXPECT_NEAR(qdot[2] - qdot[3], 0.3, 1e-9);
  EXPECT_FALSE(ik.AddRowTask(0, Eigen::RowVectorXd::Zero(3), 0.0, false));  // wrong size
}

TEST(WholeBodyController, DistanceConstraintStopsTheApproachAtTheSafeDistance) {
  // The cart (prismatic x) is pushed towards a wall 0.3 m ahead; the constraint keeps 0.05 m.
  const KinematicModel model = testing::BranchingRobot();
  const int n = model.num_q();
  WholeBodyParams params;
  params.velocity_limit = Eigen::VectorXd::Constant(n, 1.0);
  params.acceleration_limit = Eigen::VectorXd::Constant(n, 100.0);
  params.driven.assign(n, 0);
  params.driven[0] = 1;
  params.io_joint_q = {0, 1, 2, 3, 4, 5, 6};
  params.max_approach_deceleration = 50.0;
  WholeBodyController wb(model, params);
  RobotState state;
  state.q = Eigen::VectorXd::Zero(n);
  wb.Reset(state);
  RobotCommand command;
  command.q_ref.resize(n);
  command.qdot_ref.resize(n);
  const int cart = model.LinkIndex("cart");
  const double wall_x = 0.3;
  for (int k = 0; k < 3000; ++k) {
    wb.Update(state);
    const Eigen::Vector3d p = wb.data().X_RL[cart].translation;
    const double distance = wall_x - p.x();
    if (distance < 0.15)
      wb.AddDistanceConstraint(cart, p, -1, Eigen::Vector3d(wall_x, p.y(), p.z()), Eigen::Vector3d::UnitX(), distance,
                               0.05, 5.0);
    CartesianTask push;
    push.priority = 1;
    push.link = cart;
    push.velocity << 0.5, 0, 0, 0, 0, 0;
    push.weights << 1, 0, 0, 0, 0, 0;
    wb.ik().AddTask(push);
    wb.Solve(&command);
    state.q = command.q_ref;  // perfect tracking
    ASSERT_GE(wall_x - wb.data().X_RL[cart].translation.x(), 0.05 - 1e-3) << "step " << k;
  }
  EXPECT_NEAR(wall_x - state.q[0], 0.05, 2e-3);  // pressed up to the safe distance, not further
}

// The base servo of a mobile robot: odometry integrates the commanded world twist plus a creep
// (a push on the robot the velocity servo does not reject).
struct CreepingBase {
  Eigen::Vector3d creep;
  void Step(const RobotCommand& command, double dt, RobotState* state) const {
    const double yaw = state->base_pose.z(), c = std::cos(yaw), s = std::sin(yaw);
    const Eigen::Vector3d& t = command.base_twist;
    state->base_pose += dt * (Eigen::Vector3d(c * t.x() - s * t.y(), s * t.x() + c * t.y(), t.z()) + creep);
    state->q = command.q_ref;
  }
};

class BaseHoldTest : public ::testing::Test {
 protected:
  BaseHoldTest() : model_(testing::PlanarBaseRobot()) {
    const int n = model_.num_q();
    params_.velocity_limit = Eigen::VectorXd::Constant(n, 1.0);
    params_.acceleration_limit = Eigen::VectorXd::Constant(n, 50.0);
    params_.driven.assign(n, 1);
    params_.io_joint_q = {3, 4};
    params_.base_q = {0, 1, 2};
    state_.q = Eigen::Vector2d(0.3, -0.4);
    state_.base_pose = Eigen::Vector3d(1.0, -2.0, 3.1);  // near +pi: the yaw error must wrap
    command_.q_ref.resize(2);
    command_.qdot_ref.resize(2);
  }
  // Runs `steps` cycles; the pelvis is driven at `v_x` (world x) when nonzero, else held by
  // zero prescribed base velocities.
  void Run(WholeBodyController* wb, const CreepingBase& base, int steps, double v_x) {
    for (int k = 0; k < steps; ++k) {
      wb->Update(state_);
      for (int qi : {0, 1, 2}) wb->PrescribeJointVelocity(qi, qi == 0 ? v_x : 0.0);
      wb->Solve(&command_);
      base.Step(command_, params_.dt, &state_);
    }
  }
  KinematicModel model_;
  WholeBodyParams params_;
  RobotState state_;
  RobotCommand command_;
};

TEST_F(BaseHoldTest, StillBaseRejectsCreep) {
  const CreepingBase base{Eigen::Vector3d(0.01, -0.01, 0.02)};
  const Eigen::Vector3d start = state_.base_pose;
  params_.base_hold_gain = 0.0;  // without the hold the base creeps 5 s x creep
  {
    WholeBodyController wb(model_, params_);
    wb.Reset(state_);
    Run(&wb, base, 5000, 0.0);
    EXPECT_NEAR(state_.base_pose.x() - start.x(), 0.05, 1e-6);
  }
  state_.base_pose = start;
  params_.base_hold_gain = 2.0;
  WholeBodyController wb(model_, params_);
  wb.Reset(state_);
  Run(&wb, base, 5000, 0.0);
  // Steady state: the correction cancels the creep at error = creep / gain.
  const Eigen::Vector3d error = state_.base_pose - start;
  EXPECT_NEAR(error.x(), 0.005, 5e-4);
  EXPECT_NEAR(error.y(), -0.005, 5e-4);
  EXPECT_NEAR(error.z(), 0.01, 1e-3);
}

TEST_F(BaseHoldTest, DrivenAxisFollowsTheIkAndStillAxesAreHeld) {
  const CreepingBase base{Eigen::Vector3d(0.0, 0.01, 0.0)};
  WholeBodyController wb(model_, params_);
  wb.Reset(state_);
  const Eigen::Vector3d start = state_.base_pose;
  Run(&wb, base, 2000, 0.2);  // 2 s at 0.2 m/s along x
  EXPECT_NEAR(state_.base_pose.x() - start.x(), 0.4, 2e-3);
  EXPECT_LT(std::abs(state_.base_pose.y() - start.y()), 0.006);
}

TEST_F(BaseHoldTest, ABlockedMovingBaseIsNotPushedAndHoldMeasuredReleasesIt) {
  // The base is blocked (an obstacle): the odometry stays while the IK asks to move.
  WholeBodyController wb(model_, params_);
  wb.Reset(state_);
  for (int k = 0; k < 1000; ++k) {
    wb.Update(state_);
    for (int qi : {0, 1, 2}) wb.PrescribeJointVelocity(qi, qi == 0 ? 0.3 : 0.0);
    wb.Solve(&command_);  // odometry not updated: blocked
  }
  // A moving axis is not held: the blocked base is asked for exactly the IK's velocity, no
  // wind-up push on top of it.
  const double c = std::cos(state_.base_pose.z()), s = std::sin(state_.base_pose.z());
  const double vx_world = c * command_.base_twist.x() - s * command_.base_twist.y();
  EXPECT_NEAR(vx_world, 0.3, 1e-6);
  // A stop that holds where the base is: only the IK's (acceleration-limited) braking velocity
  // is left, no correction towards the reference.
  wb.Update(state_);
  for (int qi : {0, 1, 2}) wb.PrescribeJointVelocity(qi, 0.0);
  wb.HoldMeasured(0);
  wb.Solve(&command_);
  EXPECT_NEAR(c * command_.base_twist.x() - s * command_.base_twist.y(), wb.qdot()[0], 1e-9);
  EXPECT_LT(wb.qdot()[0], 0.3);
}

// A stop (stale TPO input): a joint moving at its velocity limit with a low acceleration limit
// still comes to rest within the time asked, ramping down linearly, and is then held where it is
// measured; the tasks asking it to go on are overridden.
TEST_F(BaseHoldTest, BrakeStopsWithinTheTimeAskedEvenAboveTheAccelerationLimit) {
  params_.acceleration_limit = Eigen::VectorXd::Constant(model_.num_q(), 2.0);  // 1 rad/s -> rest in 0.5 s
  WholeBodyController wb(model_, params_);
  wb.Reset(state_);
  for (int k = 0; k < 1000; ++k) {  // up to speed
    wb.Update(state_);
    wb.PrescribeJointVelocity(3, 1.0);
    wb.Solve(&command_);
    state_.q = command_.q_ref;
  }
  ASSERT_NEAR(wb.qdot()[3], 1.0, 1e-9);
  const double time_to_rest = 0.12;
  double previous = wb.qdot()[3];
  int cycles_to_rest = -1;
  for (int k = 0; k < 300; ++k) {
    wb.Update(state_);
    wb.PrescribeJointVelocity(3, 1.0);  // a task still asks for motion
    wb.Brake(3, time_to_rest - k * params_.dt);
    wb.Solve(&command_);
    state_.q = command_.q_ref;
    EXPECT_LE(wb.qdot()[3], previous + 1e-12);  // never speeds up
    EXPECT_GE(wb.qdot()[3], 0.0);                // never reverses
    previous = wb.qdot()[3];
    if (cycles_to_rest < 0 && wb.qdot()[3] == 0.0) cycles_to_rest = k + 1;
  }
  EXPECT_GT(cycles_to_rest, 0);
  EXPECT_LE(cycles_to_rest * params_.dt, time_to_rest + 1e-9);
  EXPECT_GE(cycles_to_rest * params_.dt, time_to_rest - 0.01);  // a ramp, not a jump
  // At rest as commanded, the reference follows the joint while it still moves (carried on by
  // its tracking lag: no spring pulling it back) ...
  state_.qdot = Eigen::Vector2d(0.3, 0.0);
  state_.q[0] += 0.001;
  wb.Update(state_);
  wb.Brake(3, 0.0);
  wb.Solve(&command_);
  EXPECT_DOUBLE_EQ(command_.q_ref[0], state_.q[0]);
  // ... and holds it, stiffly, once it is slower than stop_settle_speed.
  const double settled = state_.q[0];
  state_.qdot.setZero();
  state_.q[0] += 0.001;
  wb.Update(state_);
  wb.Brake(3, 0.0);
  wb.Solve(&command_);
  EXPECT_DOUBLE_EQ(command_.q_ref[0], settled);
}

TEST_F(DifferentialIkTest, NonFiniteTaskGivesZeroVelocity) {
  DifferentialIk ik(model_, {}, 2);
  CartesianTask task;
  task.link = model_.LinkIndex("b2");
  task.velocity[0] = std::numeric_limits<double>::quiet_NaN();
  ik.AddTask(task);
  Eigen::VectorXd qdot(model_.num_q());
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(model_.num_q(), -1.0);
  const Eigen::VectorXd hi = Eigen::VectorXd::Constant(model_.num_q(), 1.0);
  EXPECT_EQ(ik.Solve(data_, lo, hi, qdot).status, IkStatus::kNonFinite);
  EXPECT_TRUE(qdot.isZero());
}

TEST_F(DifferentialIkTest, SolveDoesNotAllocate) {
  DifferentialIk ik(model_, {}, 3);
  CartesianTask task;
  task.link = model_.LinkIndex("a_tool");
  task.velocity << 0.3, 0.1, -0.2, 0.1, 0.0, 0.2;
  Eigen::VectorXd qdot(model_.num_q());
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(model_.num_q(), -0.05);
  const Eigen::VectorXd hi = Eigen::VectorXd::Constant(model_.num_q(), 0.05);
  const Eigen::VectorXd posture = Eigen::VectorXd::Constant(model_.num_q(), 0.01);
  Eigen::internal::set_is_malloc_allowed(false);
  ik.ClearTasks();
  ik.AddTask(task);
  ik.SetPosture(posture, Eigen::VectorXd::Ones(model_.num_q()).eval());
  ik.Solve(data_, lo, hi, qdot);
  ForwardKinematics(model_, q_, &data_);
  Eigen::internal::set_is_malloc_allowed(true);
}

TEST(JointVelocityBounds, StopBeforeThePositionLimit) {
  JointBoundsParams params;
  params.dt = 0.01;
  params.position_margin = 0.0;
  Eigen::VectorXd lower(1), upper(1);
  const Eigen::VectorXd q_min = Eigen::VectorXd::Constant(1, -1.0);
  const Eigen::VectorXd q_max = Eigen::VectorXd::Constant(1, 1.0);
  const Eigen::VectorXd v_max = Eigen::VectorXd::Constant(1, 2.0);
  const Eigen::VectorXd a_max = Eigen::VectorXd::Constant(1, 10.0);
  // 1 cm from the limit: at most sqrt(2 * 10 * 0.01) = 0.447 rad/s and 1 rad/s (0.01/dt).
  ComputeJointVelocityBounds(params, q_min, q_max, v_max, a_max, Eigen::VectorXd::Constant(1, 0.99),
                             Eigen::VectorXd::Constant(1, 0.4), lower, upper);
  EXPECT_NEAR(upper[0], std::sqrt(0.2), 1e-12);
  EXPECT_NEAR(lower[0], 0.4 - 0.1, 1e-12);  // acceleration-limited
  // Outside the limit: may only come back.
  ComputeJointVelocityBounds(params, q_min, q_max, v_max, a_max, Eigen::VectorXd::Constant(1, 1.2),
                             Eigen::VectorXd::Zero(1), lower, upper);
  EXPECT_LE(upper[0], 0.0);
  EXPECT_LT(lower[0], 0.0);
}

TEST(JointVelocityBounds, SimulatedMotionNeverCrossesLimits) {
  JointBoundsParams params;
  params.dt = 0.001;
  const Eigen::VectorXd q_min = Eigen::VectorXd::Constant(1, -0.5);
  const Eigen::VectorXd q_max = Eigen::VectorXd::Constant(1, 0.5);
  const Eigen::VectorXd v_max = Eigen::VectorXd::Constant(1, 3.0);
  const Eigen::VectorXd a_max = Eigen::VectorXd::Constant(1, 20.0);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(1), qdot = Eigen::VectorXd::Zero(1), lo(1), hi(1);
  for (int k = 0; k < 5000; ++k) {
    ComputeJointVelocityBounds(params, q_min, q_max, v_max, a_max, q, qdot, lo, hi);
    ASSERT_LE(lo[0], hi[0]);
    qdot[0] = (k / 1000) % 2 == 0 ? hi[0] : lo[0];  // slam into each limit in turn
    q += qdot * params.dt;
    ASSERT_LE(q[0], 0.5);
    ASSERT_GE(q[0], -0.5);
  }
}

}  // namespace
}  // namespace marionette
