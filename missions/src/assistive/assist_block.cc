// Mission "assist-block" [T 8.3.3]: a user with both arms impaired puts a wooden block into a
// container with the assistive arm, only by where the head-worn laser points: a dwell on the
// block brings the gripper above it (planned, collision-free), the paper keyboard aligns the
// gripper's yaw with the block, opens it, centres it, lowers it and closes it; then +z lifts,
// and the block goes to the container by a dwell on it (users 2 and 3) or by the keyboard (1, 4);
// -z lowers it in and "open" lets it go.
// Success (from the simulator): the block rests inside the container, the container was not
// pushed more than 5 cm, the arm never touched the user (min clearance > 0), the user finished
// every step; plus the safety checks every mission owes.
#include <cmath>
#include <random>

#include "assistive_missions.h"
#include "assistive_mission.h"
#include "pick_place_steps.h"
#include "marionette/mujoco/free_body.h"

namespace marionette {
namespace {

constexpr double kBlockHalf[3] = {0.025, 0.025, 0.04};
constexpr double kContainerInner = 0.087;   // inner half width
constexpr double kContainerFloor = 0.008;   // floor top above the table
constexpr double kContainerWallTop = 0.074;

class AssistBlock final : public Mission {
 public:
  std::string name() const override { return "assist-block"; }
  std::string description() const override {
    return "Assistive arm: a head-worn laser (dwell goals, paper keyboard) puts a wooden block into a container";
  }
  std::vector<MissionFlag> flags() const override { return {kUserFlag}; }

  nlohmann::json Run(const MissionOptions& options) override {
    AssistiveSession session(options, "assist_block.xml", "block");
    Simulation& sim = session.sim();
    // The scene from the seed: the block (turned up to 45 degrees) and the container on the
    // table, apart, in reach, clear of the arm's base and of the keyboard.
    std::mt19937_64 rng(options.seed * 2654435761ULL + 101);
    Eigen::Vector2d block_xy, container_xy;
    DrawTwoPlaces(&rng, 0.23, &block_xy, &container_xy);
    const double block_yaw = std::uniform_real_distribution<double>(-M_PI / 4, M_PI / 4)(rng);
    PlaceFreeBody(sim, "block_free", {block_xy.x(), block_xy.y(), kAssistiveTableTop + kBlockHalf[2] + 0.0005}, block_yaw);
    PlaceFreeBody(sim, "container_free", {container_xy.x(), container_xy.y(), kAssistiveTableTop + 0.0002}, 0.0);
    session.Start();
    const int block = sim.BodyId("block"), container = sim.BodyId("container");
    const Eigen::Vector3d container_start = BodyPosition(sim, container);

    PickPlaceTask task;
    task.object = "block";
    task.centre_W = [&] { return BodyPosition(sim, block); };
    task.half_height = kBlockHalf[2];
    task.yaw = [&] { return BodyYaw(sim, block); };
    task.destination = "the container";
    task.drop_W = [&] { return Eigen::Vector3d(BodyPosition(sim, container) + Eigen::Vector3d(0, 0, kContainerFloor)); };
    return session.Finish(*this, options, PickPlaceSteps(*session.rig, *session.user, task), [&](MissionChecks* checks, nlohmann::json*) {
      const Eigen::Vector3d b_C = BodyRotation(sim, container).transpose() * (BodyPosition(sim, block) - BodyPosition(sim, container));
      const double inside = std::max(std::abs(b_C.x()), std::abs(b_C.y()));
      const bool at_rest = FreeBodySpeed(sim.model(), sim.data(), sim.JointId("block_free")) < 0.05;
      checks->Add("block_in_container", inside <= kContainerInner - 0.02 && b_C.z() < kContainerWallTop && at_rest,
                  "block centre " + FormatMeasure(inside) + " m from the container's axis (<= " +
                      FormatMeasure(kContainerInner - 0.02) + "), " + FormatMeasure(b_C.z()) + " m over its base (< " +
                      FormatMeasure(kContainerWallTop) + ")" + (at_rest ? "" : ", still moving"));
      checks->AddAtMost("container_not_pushed", (BodyPosition(sim, container) - container_start).head<2>().norm(), 0.05, "m");
    });
  }
};

}  // namespace

std::unique_ptr<Mission> MakeAssistBlockMission() { return std::make_unique<AssistBlock>(); }

}  // namespace marionette
