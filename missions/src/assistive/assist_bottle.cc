// Mission "assist-bottle" [T 8.3.2]: a user with one impaired arm opens a bottle, drinks and
// closes it again with the assistive arm. A dwell on the cap brings the gripper above it; the
// keyboard turns the gripper to the cap's faces, opens it, centres it over the cap, lowers and closes it, lifts the bottle and
// brings it closer (or a dwell on the table near the user, users 2 and 3). The user holds the
// bottle with the healthy hand and looks at "-yaw" to unscrew the cap (regrasping when the wrist
// reaches its limit), takes the bottle away to drink while the robot holds the cap, brings it
// back under the cap and looks at "+yaw" to screw it on; then lets go, and the robot puts the
// bottle down where the user chose and lets it go.
// The thread is the world's ScrewThread (3/4 turn); the healthy hand a HealthyHand (mocap).
// Success (from the simulator): the cap came off and the user drank, the cap is screwed on again
// (closed), the bottle stands on the table within 6 cm of the chosen place and is at rest, the
// arm never touched the user (hand included), the user finished every step; plus the safety
// checks every mission owes.
#include <cmath>
#include <random>

#include "../humans/healthy_hand.h"
#include "assistive_missions.h"
#include "assistive_mission.h"
#include "marionette/mujoco/body_pose.h"
#include "marionette/mujoco/free_body.h"
#include "pick_place_steps.h"
#include "screw_thread.h"

namespace marionette {
namespace {

constexpr double kCapOffset = 0.208;    // the cap's centre over the bottle's bottom, closed
constexpr double kCapHalfHeight = 0.014;
constexpr double kGripHeight = 0.07;    // the healthy hand holds the bottle this far up
constexpr double kNeckTop = 0.205;
// Where the user lines the cap up in the open jaws (tool frame: x towards the moving jaw, z out of
// the gripper): 2 cm off the fixed jaw, 1 cm up from the tips.
const Eigen::Vector3d kSmallObjectInJaws_T(0.02, 0.0, -0.01);
// The jaws' tips go this far below the cap's centre (4 mm over its bottom, clear of the shoulder),
// within this.
constexpr double kGraspBelowCentre = kCapHalfHeight - 0.004;
constexpr double kGraspTolerance = 0.005;

class AssistBottle final : public Mission {
 public:
  std::string name() const override { return "assist-bottle"; }
  std::string description() const override {
    return "Assistive arm: a head-worn laser (dwell goals, paper keyboard) holds a bottle by the cap while the user unscrews it, "
           "drinks, screws it back";
  }
  std::vector<MissionFlag> flags() const override { return {kUserFlag}; }

  nlohmann::json Run(const MissionOptions& options) override {
    AssistiveSession session(options, "assist_bottle.xml", "bottle");
    Simulation& sim = session.sim();
    AssistiveRig& rig = *session.rig;
    AssistiveUser& user = *session.user;
    // The scene from the seed: the bottle somewhere in reach, the place the user will want it
    // back, the spot near their healthy right hand where they take it.
    std::mt19937_64 rng(options.seed * 2654435761ULL + 404);
    Eigen::Vector2d bottle_xy, place_xy;
    DrawTwoPlaces(&rng, 0.15, &bottle_xy, &place_xy);
    const Eigen::Vector2d handover(std::uniform_real_distribution<double>(-0.05, 0.02)(rng),
                                   std::uniform_real_distribution<double>(-0.25, -0.22)(rng));
    const double yaw = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    const Eigen::Vector3d base(bottle_xy.x(), bottle_xy.y(), kAssistiveTableTop + 0.0002);
    PlaceFreeBody(sim, "bottle_free", base, yaw);
    PlaceFreeBody(sim, "cap_free", base + Eigen::Vector3d(0, 0, kCapOffset), yaw);
    // The healthy hand moves; the figure's resting right hand is not drawn meanwhile.
    const int resting = sim.GeomId("user_hand_r");
    sim.model()->geom_rgba[4 * resting + 3] = 0.0f;
    HealthyHand hand(&sim, "user_hand", "hand_grip");
    ScrewThreadParams thread_params;
    thread_params.closed_offset_m = kCapOffset;
    ScrewThread thread(&sim, "bottle", "bottle_cap", "cap_thread", thread_params);
    rig.SetCycleHook([&] {
      thread.Step();
      hand.Step(rig.time());
    });
    session.Start({"bottle_cap"});
    const int bottle = sim.BodyId("bottle"), cap = sim.BodyId("bottle_cap");
    const Eigen::Isometry3d hand_rest = hand.pose();

    const auto cap_W = [&] { return BodyPosition(sim, cap); };
    const auto bottom_W = [&] { return BodyPosition(sim, bottle); };
    const auto in_jaws = [&] { return (cap_W() - rig.TipPosition()).norm() < 0.05; };
    // The hand's motions run while the user's laser rests (their attention is on the bottle).
    const auto hand_to = [&](const Eigen::Isometry3d& X, double seconds) {
      hand.MoveTo(X, seconds, rig.time());
      rig.RunUntil(seconds + 0.2, {});
    };
    const auto cap_yaw = [&] { return BodyYaw(sim, cap); };
    int regrasps = 0;
    bool drank = false;
    double max_unscrewed = 0.0;
    // Holds `button` until done(); when the cap stops turning (the wrist at its limit, the jaws
    // slipping) the user regrasps: open, turn back with `back`, close, go on.
    const auto turn_cap = [&](const std::string& button, const std::string& back, const std::function<bool()>& done,
                              double sign) {
      for (int attempt = 0; attempt < 6; ++attempt) {
        double best = sign * thread.unscrewed_rad(), best_at = rig.time() + 2.5;
        bool stalled = false;
        user.Hold(button, [&] {
          const double p = sign * thread.unscrewed_rad();
          max_unscrewed = std::max(max_unscrewed, thread.unscrewed_rad());
          if (p > best + 0.05) best = p, best_at = rig.time();
          stalled = rig.time() - best_at > 2.0;
          return done() || stalled;
        }, 60.0);
        user.Rest(user.thinking_s());
        if (done()) return true;
        ++regrasps;
        if (!user.Gripper(true)) return false;
        // Back as far as the wrist goes (it stops at its limit), for the most turn per grasp.
        const double yaw0 = rig.TipYaw();
        double turned = 0.0, turned_at = rig.time();
        user.Hold(back, [&] {
          const double now = std::abs(std::remainder(rig.TipYaw() - yaw0, 2 * M_PI));
          if (now > turned + 0.02) turned = now, turned_at = rig.time();
          return now > 2.8 || rig.time() - turned_at > (turned > 0.05 ? 1.5 : 6.0);
        }, 14.0);
        user.Rest(user.thinking_s());
        user.AlignYaw(cap_yaw(), M_PI / 2);
        user.CentreOver(cap_W().head<2>(), [&] { return rig.ToolPoint(kSmallObjectInJaws_T); });
        user.MoveTipTo(cap_W().z() - kGraspBelowCentre, kGraspTolerance);
        if (!user.Gripper(false)) return false;
      }
      return done();
    };

    // The grasp as any pick: a small object goes near the fixed jaw and the tips, where the
    // closing jaw meets its side (further out, the beak's tip comes down on top of it).
    PickPlaceTask grasp;
    grasp.object = "cap";
    grasp.centre_W = cap_W;
    grasp.half_height = kCapHalfHeight;
    grasp.yaw = cap_yaw;
    grasp.grasp_below_centre = kGraspBelowCentre;
    grasp.lower_tolerance_m = kGraspTolerance;
    grasp.line_up_T = kSmallObjectInJaws_T;
    std::vector<UserPhase> steps = GraspSteps(rig, user, grasp);
    steps.push_back({"lift the bottle", [&] {
                       user.MaybeLookAway();
                       return user.MoveTipTo(rig.TipPosition().z() + 0.04, 0.01, in_jaws) && in_jaws();
                     }});
    const auto on_table = [](const Eigen::Vector2d& xy) {
      return [xy] { return Eigen::Vector3d(xy.x(), xy.y(), kAssistiveTableTop); };
    };
    steps.push_back(CarryStep(user, "bring it closer", on_table(handover), bottom_W, in_jaws));
    steps.push_back({"hold the bottle (healthy hand)", [&] {
                       Eigen::Isometry3d grip = Eigen::Isometry3d::Identity();
                       grip.translation() = BodyPose(sim.data(), bottle) * Eigen::Vector3d(0, 0, kGripHeight);
                       Eigen::Isometry3d near = grip;
                       near.translation().y() -= 0.10;
                       user.Rest(0.5);
                       hand_to(near, 1.5);
                       hand_to(grip, 1.0);
                       hand.Grasp();
                       rig.RunUntil(0.5, {});
                       // They hold it upright under the cap (it hangs a little askew from the jaws).
                       Eigen::Isometry3d upright = Eigen::Isometry3d::Identity();
                       upright.linear() = Eigen::AngleAxisd(BodyYaw(sim, bottle), Eigen::Vector3d::UnitZ()).toRotationMatrix();
                       upright.translation() = cap_W() - Eigen::Vector3d(0, 0, kCapOffset);
                       hand_to(hand.HandFor(upright), 1.0);
                       return hand.holding();
                     }});
    steps.push_back({"unscrew the cap (-yaw)", [&] {
                       return turn_cap("-yaw", "+yaw", [&] { return !thread.engaged(); }, 1.0);
                     }});
    steps.push_back({"drink", [&] {
                       // Down out of the cap, to the mouth (tilted), back.
                       Eigen::Isometry3d X = BodyPose(sim.data(), bottle);
                       X.translation() -= 0.04 * X.linear().col(2);
                       hand_to(hand.HandFor(X), 1.0);
                       Eigen::Isometry3d sip = Eigen::Isometry3d::Identity();
                       sip.linear() = Eigen::AngleAxisd(50.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
                       const Eigen::Vector3d mouth(0.05, -0.66, 1.28);
                       sip.translation() = mouth - sip.linear() * Eigen::Vector3d(0, 0, kNeckTop);
                       user.Rest(0.0);
                       hand_to(hand.HandFor(sip), 2.0);
                       rig.RunUntil(3.0, {});
                       drank = !thread.engaged();
                       return drank;
                     }});
    steps.push_back({"bring the bottle back under the cap", [&] {
                       for (int attempt = 0; attempt < 4 && !thread.engaged(); ++attempt) {
                         // Upright in front of the cap, below it, then up onto it (what they see: the cap).
                         const Eigen::Isometry3d X_WC = BodyPose(sim.data(), cap);
                         Eigen::Isometry3d below = X_WC;
                         below.translation() -= (thread.thread_start_offset_m() + 0.025) * X_WC.linear().col(2);
                         if (attempt == 0) {
                           Eigen::Isometry3d front = below;
                           front.translation() += Eigen::Vector3d(0, -0.10, -0.10);
                           hand_to(hand.HandFor(front), 2.0);
                         }
                         hand_to(hand.HandFor(below), 1.5);
                         Eigen::Isometry3d on = X_WC;
                         on.translation() -= (thread.thread_start_offset_m() - 0.006) * X_WC.linear().col(2);
                         hand.MoveTo(hand.HandFor(on), 2.0, rig.time());
                         rig.RunUntil(2.2, [&] { return thread.engaged(); });
                         hand.MoveTo(hand.pose(), 0.01, rig.time());  // stop pushing
                         rig.RunUntil(0.3, {});
                       }
                       return thread.engaged();
                     }});
    steps.push_back({"screw the cap on (+yaw)", [&] {
                       return turn_cap("+yaw", "-yaw", [&] { return thread.engaged() && thread.unscrewed_rad() < 0.02; }, -1.0);
                     }});
    steps.push_back({"let go of the bottle", [&] {
                       hand.Release();
                       Eigen::Isometry3d away = hand.pose();
                       away.translation().y() -= 0.10;
                       hand_to(away, 1.0);
                       hand_to(hand_rest, 1.5);
                       return !hand.holding() && in_jaws();
                     }});
    steps.push_back(CarryStep(user, "put it where they want it", on_table(place_xy), bottom_W, in_jaws));
    steps.push_back({"lower it onto the table", [&] {
                       if (!in_jaws()) return false;
                       const double above = bottom_W().z() - (kAssistiveTableTop + 0.006);
                       return user.MoveTipTo(rig.TipPosition().z() - above, 0.006, in_jaws);
                     }});
    steps.push_back({"release", [&] { return user.Gripper(true); }});
    steps.push_back({"withdraw", [&] {
                       const bool ok = user.MoveTipTo(rig.TipPosition().z() + 0.08, 0.02);
                       user.Rest(2.0);
                       return ok;
                     }});

    return session.Finish(*this, options, steps, [&](MissionChecks* checks, nlohmann::json* extra) {
      checks->Add("cap_opened", thread.ever_off() && drank,
                  thread.ever_off() ? (drank ? "off, the user drank" : "off, but the user did not drink") : "never came off");
      checks->Add("cap_closed", thread.engaged() && thread.unscrewed_rad() <= 0.1,
                  thread.engaged() ? "on, " + FormatMeasure(thread.unscrewed_rad()) + " rad from closed (<= 0.1)" : "not on the bottle");
      const Eigen::Isometry3d X = BodyPose(sim.data(), bottle);
      const double tilt = std::acos(std::clamp(X.linear()(2, 2), -1.0, 1.0));
      const double height = X.translation().z() - kAssistiveTableTop, off = (X.translation().head<2>() - place_xy).norm();
      const bool at_rest = FreeBodySpeed(sim.model(), sim.data(), sim.JointId("bottle_free")) < 0.05;
      checks->Add("bottle_placed", tilt <= 10.0 * M_PI / 180.0 && std::abs(height) <= 0.01 && off <= 0.06 && at_rest,
                  "tilt " + FormatMeasure(tilt * 180.0 / M_PI) + " deg (<= 10), bottom " + FormatMeasure(height) +
                      " m over the table (|.| <= 0.01), " + FormatMeasure(off) + " m from the chosen place (<= 0.06)" +
                      (at_rest ? "" : ", still moving"));
      (*extra)["regrasps"] = regrasps;
      (*extra)["cap_turns_max"] = max_unscrewed / (2 * M_PI);
      (*extra)["cap_engagements"] = thread.times_engaged();
    });
  }
};

}  // namespace

std::unique_ptr<Mission> MakeAssistBottleMission() { return std::make_unique<AssistBottle>(); }

}  // namespace marionette
