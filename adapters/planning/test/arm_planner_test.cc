// ArmPlanner on the assistive arm: around a pillar (a real plan, every executed state free and
// within limits), straight when free, to a pose (reached to a millimetre), "no plan" for goals
// out of reach or in a restricted box, planners by name, start repair, and the remainder of a
// trajectory invalidated when the occupancy map changes in its way.
#include "marionette/planning/arm_planner.h"

#include <gtest/gtest.h>

#include "assistive_scene.h"

namespace marionette::planning {
namespace {

using testing::AssistiveScene;

ArmPlannerParams Params(const AssistiveScene& s, const std::string& planner = "RRTConnect") {
  ArmPlannerParams p;
  p.tool_link = s.tip_link;
  p.X_LT = s.X_LT;
  p.planner = planner;
  p.velocity_limit = Eigen::VectorXd::Constant(6, 2.0);
  p.acceleration_limit = Eigen::VectorXd::Constant(6, 6.0);
  p.seed = 3;
  return p;
}

Eigen::VectorXd WithArm(const AssistiveScene& s, std::initializer_list<double> arm) {
  Eigen::VectorXd q = s.Home();
  int k = 0;
  for (double v : arm) q[s.arm_q[k++]] = v;
  return q;
}

// Tool-down goal for the tip at p_W, yaw `yaw` about the vertical.
RigidTransform ToolDown(const Eigen::Vector3d& p_W, double yaw = 0.0) {
  RigidTransform X;
  X.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  X.translation = p_W;
  return X;
}

// Every 1 ms of the trajectory: free in the scene, within the joint limits and speeds.
void ExpectExecutable(const AssistiveScene& s, const CollisionScene& scene, const PlanResult& r, const ArmPlannerParams& p) {
  ASSERT_TRUE(r.solved()) << r.message;
  Eigen::VectorXd q = r.q_goal, qa(6), qd(6), previous(6);
  r.trajectory.Sample(r.trajectory.start_s(), previous, qd);
  int invalid = 0;
  double worst_speed = 0.0;
  for (double t = r.trajectory.start_s(); t <= r.trajectory.end_s() + 1e-3; t += 1e-3) {
    r.trajectory.Sample(t, qa, qd);
    for (int k = 0; k < 6; ++k) q[s.arm_q[k]] = qa[k];
    invalid += !scene.IsValid(q);
    worst_speed = std::max(worst_speed, qd.cwiseQuotient(p.velocity_limit).cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(invalid, 0);
  EXPECT_LE(worst_speed, p.velocity_scale + 1e-9);
  r.trajectory.Sample(r.trajectory.end_s(), qa, qd);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(qa[k], r.q_goal[s.arm_q[k]], 1e-9);
}

RestrictedBox Pillar() {
  // In front of the arm (towards the user), from the table up to 1.6 m.
  RestrictedBox b{"pillar", Eigen::Isometry3d::Identity(), Eigen::Vector3d(0.05, 0.05, 0.35)};
  b.X_WB.translation() = Eigen::Vector3d(-0.35, -0.08, 1.25);
  return b;
}

TEST(ArmPlanner, PlansAroundAPillar) {
  AssistiveScene s;
  CollisionSceneParams cp = s.Params();
  cp.boxes.push_back(Pillar());  // between the arm and a goal on its +x side (world)
  CollisionScene scene(s.model, s.capsules, cp);
  const ArmPlannerParams p = Params(s);
  ArmPlanner planner(&scene, s.arm_q, p);
  // From reaching over the table on the -x side to the +x side, beyond the pillar.
  const Eigen::VectorXd start = WithArm(s, {-1.5708, 0.6, 1.2, 0.0, 1.3, 0.0});
  const Eigen::VectorXd goal = WithArm(s, {1.5708, 0.6, 1.2, 0.0, 1.3, 0.0});
  ASSERT_TRUE(scene.IsValid(start)) << scene.Explain(start);
  ASSERT_TRUE(scene.IsValid(goal)) << scene.Explain(goal);
  const PlanResult r = planner.PlanToJoints(start, goal, 5.0);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_FALSE(r.direct);
  EXPECT_GE(r.path.size(), 3u);
  EXPECT_GT(r.collision_checks, 10);
  EXPECT_DOUBLE_EQ(r.trajectory.start_s(), 5.0);
  ExpectExecutable(s, scene, r, p);
}

TEST(ArmPlanner, StraightWhenFreeAndReachesAPose) {
  AssistiveScene s;
  CollisionScene scene(s.model, s.capsules, s.Params());
  const ArmPlannerParams p = Params(s);
  ArmPlanner planner(&scene, s.arm_q, p);
  const Eigen::Vector3d target(-0.1, 0.0, 0.95);
  const PlanResult r = planner.PlanToPose(s.Home(), ToolDown(target, 0.3));
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_TRUE(r.direct);
  EXPECT_EQ(r.path.size(), 2u);
  KinematicData data(s.model);
  ForwardKinematics(s.model, r.q_goal, &data);
  const RigidTransform X = FramePose(data, s.tip_link, s.X_LT);
  EXPECT_LT((X.translation - target).norm(), 1e-3);
  EXPECT_GT(X.rotation.col(2).dot(-Eigen::Vector3d::UnitZ()), 0.9999) << "tool down";
  ExpectExecutable(s, scene, r, p);
}

TEST(ArmPlanner, NoPlanForUnreachableOrRestrictedGoals) {
  AssistiveScene s;
  CollisionScene scene(s.model, s.capsules, s.Params());
  ArmPlanner planner(&scene, s.arm_q, Params(s));
  const PlanResult far = planner.PlanToPose(s.Home(), ToolDown({1.5, 0.2, 1.0}));
  EXPECT_EQ(far.status, PlanStatus::kUnreachable) << far.message;
  EXPECT_TRUE(far.trajectory.empty());
  EXPECT_FALSE(far.message.empty());
  // In front of the user's chest, within reach but inside the user's box.
  const PlanResult user = planner.PlanToPose(s.Home(), ToolDown({-0.1, -0.4, 0.95}));
  EXPECT_EQ(user.status, PlanStatus::kInvalidGoal) << user.message;
  EXPECT_TRUE(user.trajectory.empty());
  const PlanResult joints = planner.PlanToJoints(s.Home(), WithArm(s, {1.5708, 1.9, 0, 0, 0, 0}));
  EXPECT_EQ(joints.status, PlanStatus::kInvalidGoal);
  EXPECT_NE(joints.message.find("'table'"), std::string::npos) << joints.message;
}

TEST(ArmPlanner, PlannersByNameAndStartRepair) {
  AssistiveScene s;
  CollisionSceneParams cp = s.Params();
  cp.boxes.push_back(Pillar());
  CollisionScene scene(s.model, s.capsules, cp);
  const Eigen::VectorXd start = WithArm(s, {-1.5708, 0.6, 1.2, 0.0, 1.3, 0.0});
  const Eigen::VectorXd goal = WithArm(s, {1.5708, 0.6, 1.2, 0.0, 1.3, 0.0});
  for (const char* name : {"PRM", "BiTRRT", "KPIECE1"}) {
    ArmPlannerParams p = Params(s, name);
    p.time_limit_s = 2.0;
    ArmPlanner planner(&scene, s.arm_q, p);
    const PlanResult r = planner.PlanToJoints(start, goal);
    EXPECT_TRUE(r.solved()) << name << ": " << r.message;
  }
  try {
    ArmPlanner(&scene, s.arm_q, Params(s, "RRTFast"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("RRTConnect"), std::string::npos) << e.what();
  }
  // A start just inside the pillar's padding is repaired; one deep in the table is not.
  ArmPlanner planner(&scene, s.arm_q, Params(s));
  Eigen::VectorXd grazing = start;
  int steps = 0;
  while (scene.IsValid(grazing) && steps++ < 400) grazing[s.arm_q[0]] += 0.005;  // yaw towards the pillar
  ASSERT_FALSE(scene.IsValid(grazing));
  const PlanResult repaired = planner.PlanToJoints(grazing, goal);
  EXPECT_TRUE(repaired.solved()) << repaired.message;
  EXPECT_TRUE(repaired.start_repaired);
  const PlanResult stuck = planner.PlanToJoints(WithArm(s, {1.5708, 1.9, 0, 0, 0, 0}), goal);
  EXPECT_EQ(stuck.status, PlanStatus::kInvalidStart);
}

TEST(ArmPlanner, RemainderInvalidatedWhenSomethingMovesIn) {
  AssistiveScene s;
  OccupancyMap map;
  CollisionScene scene(s.model, s.capsules, s.Params(), &map);
  ArmPlanner planner(&scene, s.arm_q, Params(s));
  const PlanResult r = planner.PlanToPose(s.Home(), ToolDown({0.0, 0.1, 0.95}));
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_TRUE(planner.RemainderValid(r.trajectory, r.trajectory.start_s(), r.q_goal));
  // A hand moves in where the tip will be halfway.
  Eigen::VectorXd qa(6), qd(6), q = r.q_goal;
  const double middle = 0.5 * (r.trajectory.start_s() + r.trajectory.end_s());
  r.trajectory.Sample(middle, qa, qd);
  for (int k = 0; k < 6; ++k) q[s.arm_q[k]] = qa[k];
  KinematicData data(s.model);
  ForwardKinematics(s.model, q, &data);
  const Eigen::Vector3d p = FramePose(data, s.tip_link, s.X_LT).translation;
  for (double dx = -0.04; dx <= 0.04; dx += 0.02)
    for (double dy = -0.04; dy <= 0.04; dy += 0.02) map.MarkOccupied(p + Eigen::Vector3d(dx, dy, 0));
  double when = -1;
  EXPECT_FALSE(planner.RemainderValid(r.trajectory, r.trajectory.start_s(), r.q_goal, &when));
  EXPECT_GT(when, r.trajectory.start_s());
  EXPECT_LE(when, middle + 0.05);
  // Once past it, what is left is free again.
  EXPECT_TRUE(planner.RemainderValid(r.trajectory, r.trajectory.end_s(), r.q_goal));
}

}  // namespace
}  // namespace marionette::planning
