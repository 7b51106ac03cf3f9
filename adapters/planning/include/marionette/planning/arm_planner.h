#pragma once
// ArmPlanner: collision-free joint paths for an arm with OMPL (the planning library MoveIt
// uses), checked by a CollisionScene, shortcut and timed within the joint limits.
//
// PlanToPose(): goal pose of the tool frame -> joint goal (PoseIk: the collision-free,
// non-singular solution nearest the start) -> PlanToJoints().
// PlanToJoints(): the start must be valid. If it is not (the gripper just grasped something on
// the table, inside the table's restricted box) the tool is first lifted straight up, 1 cm at a
// time up to `start_lift_m`, and failing that a valid configuration within `start_repair_rad`
// is searched (as MoveIt's FixStartStateCollision does); the escape is prepended to the path.
// The goal must be valid; then
//   1. `try_direct`: the straight joint-space line, if valid, is the path (no sampling);
//   2. otherwise the named OMPL planner (RRTConnect by default; any geometric planner of OMPL
//      1.5 by name, see PlannerNames()) within `time_limit_s`;
//   3. shortcutting: OMPL's PathSimplifier (reduceVertices + shortcutPath) within
//      `simplify_time_s`, or OMPL's full simplifySolution when that is negative (unbounded);
//   4. JointTrajectory over the planned joints at `velocity_scale` of the velocity and
//      acceleration limits.
// Edges are checked at most `check_resolution_rad` apart (largest joint change), inclusive of
// their ends. No plan is a result (kNoPlan, kInvalidGoal, kUnreachable ...), never an exception.
// RemainderValid() re-checks what is left of an executing trajectory after the scene changed.
// Deterministic for a seed. Single-threaded.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "marionette/core/planning/joint_trajectory.h"
#include "marionette/core/planning/pose_ik.h"
#include "marionette/planning/collision_scene.h"

namespace marionette::planning {

struct ArmPlannerParams {
  int tool_link = -1;              // the tool frame: goals of PlanToPose, the start lift
  RigidTransform X_LT;
  std::string planner = "RRTConnect";
  double time_limit_s = 1.0;
  double check_resolution_rad = 0.02;
  double simplify_time_s = 0.004;  // < 0: OMPL's unbounded simplifySolution
  bool try_direct = true;
  double start_lift_m = 0.08;
  double start_repair_rad = 0.1;
  double velocity_scale = 0.5;     // of the joint limits, for execution near a person
  Eigen::VectorXd velocity_limit;      // per planned joint, > 0
  Eigen::VectorXd acceleration_limit;  // per planned joint, > 0
  PoseIkParams ik;
  std::uint64_t seed = 1;
};

enum class PlanStatus {
  kSolved,
  kInvalidStart,  // the start is in collision and no valid configuration is near it
  kUnreachable,   // no joint configuration reaches the goal pose (outside the arm's reach)
  kInvalidGoal,   // the goal configuration (or every IK solution) is in collision / restricted
  kNoPlan,        // the planner found no path within its time
};
const char* ToString(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPlan;
  std::string message;                  // why not, naming the collision ("" when solved)
  std::vector<Eigen::VectorXd> path;    // planned joints only, start first
  JointTrajectory trajectory;           // over the planned joints
  Eigen::VectorXd q_goal;               // full num_q goal configuration
  double ik_ms = 0.0, plan_ms = 0.0, simplify_ms = 0.0, total_ms = 0.0;
  long collision_checks = 0;
  int raw_waypoints = 0;                // before shortcutting
  bool direct = false;                  // the straight line was valid
  bool start_repaired = false;
  bool solved() const { return status == PlanStatus::kSolved; }
};

class ArmPlanner {
 public:
  // `planned_q`: the model q indices the planner moves (the others keep the start's values);
  // `scene` must outlive the planner. Throws std::invalid_argument for an unknown planner name
  // (listing the known ones), an unknown tool link, bad limits or parameters.
  ArmPlanner(CollisionScene* scene, std::vector<int> planned_q, ArmPlannerParams params);
  ~ArmPlanner();

  PlanResult PlanToJoints(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal, double start_time_s = 0.0);
  // X_WG: the tool frame's goal pose in the world (the model's root frame).
  PlanResult PlanToPose(const Eigen::VectorXd& q_start, const RigidTransform& X_WG, double start_time_s = 0.0);
  // Whether the trajectory from time t on is still collision-free in the (refreshed) scene;
  // `q_rest` gives the joints the trajectory does not move. *first_invalid_s (optional) gets the
  // time of the first invalid state.
  bool RemainderValid(const JointTrajectory& trajectory, double t, const Eigen::VectorXd& q_rest,
                      double* first_invalid_s = nullptr) const;

  static std::vector<std::string> PlannerNames();
  const ArmPlannerParams& params() const { return params_; }
  const std::vector<int>& planned_q() const { return planned_q_; }
  CollisionScene& scene() { return *scene_; }

 private:
  struct Impl;
  CollisionScene* scene_;
  std::vector<int> planned_q_;
  ArmPlannerParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marionette::planning
