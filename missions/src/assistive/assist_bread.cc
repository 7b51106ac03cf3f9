// Mission "assist-bread" [T 8.3.1]: a user with one impaired arm cuts bread, the assistive arm
// holding the loaf where the user chose. A dwell on the loaf's far end brings the gripper above
// it; the keyboard turns the gripper across the loaf, opens it, centres it, lowers it and closes
// it; then the user saws slices off the other end with the healthy arm (a knife's push and pull
// along the loaf, pressing down, applied in the simulator) for 10 s.
// Success (from the simulator): while the user cuts, the held end moves less than 1.5 cm and the
// loaf turns less than 5 degrees, the loaf stays on the board, the arm never touched the user,
// the user finished every step; plus the safety checks every mission owes.
#include <cmath>
#include <random>

#include "assistive_missions.h"
#include "assistive_mission.h"
#include "pick_place_steps.h"

namespace marionette {
namespace {

constexpr double kBreadHalf[3] = {0.16, 0.03, 0.0275};
constexpr double kBoardTop = 0.015;
constexpr double kGraspFromEnd = 0.05;  // the user has it held this far from the far end
constexpr double kCutFromEnd = 0.06;    // slices come off this far from the near end
constexpr double kCutting_s = 10.0;
constexpr double kSawForce = 8.0, kSawHz = 1.5, kPressForce = 6.0;

class AssistBread final : public Mission {
 public:
  std::string name() const override { return "assist-bread"; }
  std::string description() const override {
    return "Assistive arm: a head-worn laser (dwell goals, paper keyboard) has the robot hold bread while the user cuts it";
  }
  std::vector<MissionFlag> flags() const override { return {kUserFlag}; }

  nlohmann::json Run(const MissionOptions& options) override {
    AssistiveSession session(options, "assist_bread.xml", "bread");
    Simulation& sim = session.sim();
    AssistiveRig& rig = *session.rig;
    AssistiveUser& user = *session.user;
    // The board in front of the user, clear of the keyboard; the loaf on it, along the table's x.
    std::mt19937_64 rng(options.seed * 2654435761ULL + 303);
    std::uniform_real_distribution<double> ux(-0.20, -0.14), uy(-0.27, -0.18), board_yaw(-0.12, 0.12), loaf(-0.15, 0.15),
        shift(-0.02, 0.02);
    const Eigen::Vector2d board(ux(rng), uy(rng));
    const double yaw_board = board_yaw(rng), yaw_bread = yaw_board + loaf(rng);
    PlaceFreeBody(sim, "board_free", {board.x(), board.y(), kAssistiveTableTop + 0.0002}, yaw_board);
    PlaceFreeBody(sim, "bread_free",
                  {board.x() + shift(rng), board.y() + shift(rng), kAssistiveTableTop + kBoardTop + kBreadHalf[2] + 0.0005}, yaw_bread);
    session.Start();
    const int bread = sim.BodyId("bread"), board_body = sim.BodyId("cutting_board");

    // Points on the loaf (what the user sees): the end away from their healthy right hand (-x).
    auto on_loaf = [&](double along) {
      return Eigen::Vector3d(BodyPosition(sim, bread) + BodyRotation(sim, bread) * Eigen::Vector3d(along, 0, 0));
    };
    PickPlaceTask task;
    task.object = "bread";
    task.centre_W = [&] { return on_loaf(-kBreadHalf[0] + kGraspFromEnd); };
    task.half_height = kBreadHalf[2];
    // The jaws close across the loaf: the gripper's opening direction across its long axis.
    task.yaw = [&] { return BodyYaw(sim, bread) + M_PI / 2; };
    task.yaw_period = M_PI;
    task.grasp_below_centre = 0.012;
    std::vector<UserPhase> steps = GraspSteps(rig, user, task);
    // Cutting: the knife's push and pull along the loaf and its press, on the near end.
    double held_motion = 0.0, turn = 0.0;
    bool on_board = true, cut = false;
    steps.push_back({"cut the bread (healthy arm)", [&] {
                       user.Rest(1.0);
                       const Eigen::Vector3d held0 = task.centre_W();
                       const double yaw0 = BodyYaw(sim, bread);
                       const double start = rig.time();
                       mjData* d = sim.data();
                       rig.SetCycleHook([&] {
                         const double t = rig.time() - start;
                         const Eigen::Vector3d axis = BodyRotation(sim, bread).col(0);
                         const Eigen::Vector3d force =
                             kSawForce * std::sin(2 * M_PI * kSawHz * t) * axis - kPressForce * Eigen::Vector3d::UnitZ();
                         const Eigen::Vector3d r = on_loaf(kBreadHalf[0] - kCutFromEnd) - BodyPosition(sim, bread);
                         Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * bread) = force;
                         Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * bread + 3) = r.cross(force);
                         held_motion = std::max(held_motion, (task.centre_W() - held0).norm());
                         turn = std::max(turn, std::abs(std::remainder(BodyYaw(sim, bread) - yaw0, 2 * M_PI)));
                       });
                       rig.RunUntil(kCutting_s, {});
                       rig.SetCycleHook({});
                       Eigen::Map<Eigen::Matrix<double, 6, 1>>(d->xfrc_applied + 6 * bread).setZero();
                       const Eigen::Vector3d b_B =
                           BodyRotation(sim, board_body).transpose() * (BodyPosition(sim, bread) - BodyPosition(sim, board_body));
                       on_board = std::abs(b_B.x()) < 0.2 && std::abs(b_B.y()) < 0.11 && b_B.z() > 0;
                       user.Rest(1.0);
                       cut = true;
                       return true;
                     }});
    return session.Finish(*this, options, steps, [&](MissionChecks* checks, nlohmann::json* extra) {
      checks->Add("bread_held_while_cutting", cut && held_motion <= 0.015 && turn <= 5.0 * M_PI / 180.0,
                  cut ? "held end moved " + FormatMeasure(held_motion) + " m (<= 0.015), turned " +
                            FormatMeasure(turn * 180.0 / M_PI) + " deg (<= 5)"
                      : "the user never cut");
      checks->Add("bread_on_board", on_board && cut, on_board ? "on the board" : "off the board");
      (*extra)["held_end_motion_m"] = held_motion;
    });
  }
};

}  // namespace

std::unique_ptr<Mission> MakeAssistBreadMission() { return std::make_unique<AssistBread>(); }

}  // namespace marionette
