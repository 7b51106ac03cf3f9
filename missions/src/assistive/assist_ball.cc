// Mission "assist-ball" [T 8.3.3]: the precise pick-and-place — a 6 cm foam ball into a paper cup
// of 9 cm inner diameter, only by where the head-worn laser points: a dwell on the ball brings
// the gripper above it, the keyboard opens, centres, lowers and closes the gripper, lifts; the ball
// goes over the cup by a dwell on the cup (users 2 and 3) or by the keyboard (1, 4); the user
// lowers it until it is just over the rim and lets it go.
// Success (from the simulator): the ball rests inside the cup, the cup stands and was not pushed
// more than 5 cm, the arm never touched the user, the user finished every step; plus the safety
// checks every mission owes.
#include <cmath>
#include <random>

#include "assistive_missions.h"
#include "assistive_mission.h"
#include "marionette/mujoco/free_body.h"
#include "pick_place_steps.h"

namespace marionette {
namespace {

constexpr double kBallRadius = 0.03;
constexpr double kCupInnerRadius = 0.045;
constexpr double kCupRim = 0.094;  // above the cup's base

class AssistBall final : public Mission {
 public:
  std::string name() const override { return "assist-ball"; }
  std::string description() const override {
    return "Assistive arm: a head-worn laser (dwell goals, paper keyboard) puts a soft ball into a paper cup";
  }
  std::vector<MissionFlag> flags() const override { return {kUserFlag}; }

  nlohmann::json Run(const MissionOptions& options) override {
    AssistiveSession session(options, "assist_ball.xml", "ball");
    Simulation& sim = session.sim();
    std::mt19937_64 rng(options.seed * 2654435761ULL + 202);
    Eigen::Vector2d ball_xy, cup_xy;
    DrawTwoPlaces(&rng, 0.20, &ball_xy, &cup_xy);
    PlaceFreeBody(sim, "ball_free", {ball_xy.x(), ball_xy.y(), kAssistiveTableTop + kBallRadius + 0.0005}, 0.0);
    PlaceFreeBody(sim, "cup_free", {cup_xy.x(), cup_xy.y(), kAssistiveTableTop + 0.0002}, 0.0);
    session.Start();
    const int ball = sim.BodyId("ball"), cup = sim.BodyId("cup");
    const Eigen::Vector3d cup_start = BodyPosition(sim, cup);

    PickPlaceTask task;
    task.object = "ball";
    task.centre_W = [&] { return BodyPosition(sim, ball); };
    task.half_height = kBallRadius;
    task.destination = "the cup";
    task.drop_W = [&] { return Eigen::Vector3d(BodyPosition(sim, cup) + Eigen::Vector3d(0, 0, kCupRim)); };
    task.release_clearance = 0.012;
    // The tips 2.5 cm under the ball's centre (5 mm over the table, within 4 mm): the ball sits deep
    // in the jaws, nearer the hinge than the top jaw's pad pivot, so the pad's tip turns in on it.
    task.grasp_below_centre = 0.025;
    task.lower_tolerance_m = 0.004;
    return session.Finish(*this, options, PickPlaceSteps(*session.rig, *session.user, task), [&](MissionChecks* checks, nlohmann::json*) {
      const Eigen::Vector3d b_C = BodyRotation(sim, cup).transpose() * (BodyPosition(sim, ball) - BodyPosition(sim, cup));
      const double off_axis = b_C.head<2>().norm();
      const double speed = FreeBodySpeed(sim.model(), sim.data(), sim.JointId("ball_free"));
      const bool at_rest = speed < 0.05;
      checks->Add("ball_in_cup", off_axis <= kCupInnerRadius - kBallRadius + 0.005 && b_C.z() < kCupRim && at_rest,
                  "ball " + FormatMeasure(off_axis) + " m off the cup's axis (<= " +
                      FormatMeasure(kCupInnerRadius - kBallRadius + 0.005) + "), centre " + FormatMeasure(b_C.z()) +
                      " m over its base (< rim " + FormatMeasure(kCupRim) + ")" + (at_rest ? "" : ", still moving (" + FormatMeasure(speed) + " m/s or rad/s)"));
      checks->AddAtLeast("cup_upright", BodyRotation(sim, cup)(2, 2), std::cos(10.0 * M_PI / 180.0), "(cos of the tilt)");
      checks->AddAtMost("cup_not_pushed", (BodyPosition(sim, cup) - cup_start).head<2>().norm(), 0.05, "m");
    });
  }
};

}  // namespace

std::unique_ptr<Mission> MakeAssistBallMission() { return std::make_unique<AssistBall>(); }

}  // namespace marionette
