// vtr-three-buttons [T 6.4.1, "Reaching specific locations with the end-effector"]: one
// operator input — the right wrist's rope on the robot's LEFT end-effector — presses three
// buttons at different places and heights. With manipulability-aware shared locomanipulation
// (VTR, thesis §6.2) the arm moves by W f and the base by K_nu (I − W) f wherever the arm's
// velocity transmission ratio falls under its threshold: the wheels carry the hand to the far
// buttons and the pelvis rises for the high one, all from the same rope. With --no-vtr the
// operator does it the thesis's way: they switch the rope between the locomotion control point
// (drive the base to each button), the squat control point (raise the pelvis for the high one)
// and the end-effector (reach and press).
// Success (simulator): every button pressed (its cap 7 mm down), no arm ever touched a stand,
// the wheels kept clear of the stands; with VTR, no control-point switch.

#include <cmath>
#include <limits>
#include <random>

#include "autonomy_missions.h"
#include "marionette/missions/tpo_rig.h"

namespace marionette {
namespace {

constexpr int kButtons = 3;
constexpr double kBallRadius = 0.071;    // m, left end-effector point to the ball hand's surface
constexpr double kHover = 0.06;          // m of ball clearance over a cap before pressing
constexpr double kPressDepth = 0.02;     // m the operator aims below the cap top
constexpr double kPressedTravel = 0.007; // m of cap travel that counts as pressed (the world's)
const Eigen::Vector2d kWheelHalfSpan(0.43, 0.40);  // m, wheel footprint half sizes about the base (x, y)
constexpr double kStandHalf = 0.08;      // m, half side of a stand's square

// Gap between the wheel footprint (rectangle, half sizes kWheelHalfSpan, yawed with the base) and a
// stand (axis-aligned square): the largest separation along the four edge normals (separating
// axis test) — positive exactly when they do not overlap.
double FootprintGap(const Eigen::Vector3d& base_pose, const Eigen::Vector2d& stand_xy) {
  const Eigen::Vector2d c = stand_xy - base_pose.head<2>();
  const Eigen::Vector2d bx(std::cos(base_pose.z()), std::sin(base_pose.z())), by(-bx.y(), bx.x());
  double gap = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& u : {bx, by, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)}) {
    const double footprint = kWheelHalfSpan.x() * std::abs(bx.dot(u)) + kWheelHalfSpan.y() * std::abs(by.dot(u));
    const double square = kStandHalf * (std::abs(u.x()) + std::abs(u.y()));
    gap = std::max(gap, std::abs(c.dot(u)) - footprint - square);
  }
  return gap;
}
// --no-vtr: where the operator parks the base, from the button (the left hand 0.55 m ahead and
// 0.6 m to the side: a comfortable arm posture, and the wheels keep right of every stand), and
// the pelvis height for the high button.
const Eigen::Vector2d kParkOffset(0.55, 0.60);
const Eigen::Vector3d kTuckedHand(0.50, 0.35, 1.05);  // m, base frame: the hand near the body
constexpr double kHighButton = 1.2;      // m: a cap top above this gets the pelvis raised
constexpr double kPelvisUp = 0.095;      // m (pelvis_z upper limit 0.1)

struct StandRange {
  double x_lo, x_hi, y_lo, y_hi, z_lo, z_hi;
};
// The ranges the world documents (data/worlds/vtr_three_buttons.xml).
constexpr StandRange kStandRanges[kButtons] = {
    {1.00, 1.20, 0.72, 0.80, 0.78, 0.88}, {1.80, 2.00, 0.72, 0.80, 0.95, 1.05}, {2.60, 2.80, 0.72, 0.80, 1.22, 1.28}};

class VtrThreeButtons final : public Mission {
 public:
  std::string name() const override { return "vtr-three-buttons"; }
  std::string description() const override {
    return "Manipulability-aware shared locomanipulation: one TPO rope on the left end-effector presses three "
           "buttons at different places and heights, the base and pelvis taking over where the arm's VTR is low "
           "(--no-vtr: the operator switches control points instead); success = every button pressed, no stand "
           "touched (simulator).";
  }
  std::vector<MissionFlag> flags() const override {
    return {{"--no-vtr", false, "the thesis's baseline: switch between end-effector, locomotion and squat control points"}};
  }

  nlohmann::json Run(const MissionOptions& options) override {
    const bool vtr = !FlagSet(options, "--no-vtr");
    TpoRig rig(options, options.data_dir / "worlds/vtr_three_buttons.xml",
               {"button_1_travel", "button_2_travel", "button_3_travel", "pelvis_z", "base_travel_m",
                "stand_clearance_m"});
    SimulatedRobot& robot = rig.robot();
    Simulation& sim = robot.sim();
    mjModel* m = sim.model();
    std::mt19937_64 rng(options.seed);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    std::array<int, kButtons> stand{}, press_qpos{}, cap_geom{};
    for (int k = 0; k < kButtons; ++k) {
      const std::string n = std::to_string(k + 1);
      stand[k] = sim.BodyId("stand_" + n);
      const StandRange& r = kStandRanges[k];
      m->body_pos[3 * stand[k] + 0] = uniform(r.x_lo, r.x_hi);
      m->body_pos[3 * stand[k] + 1] = uniform(r.y_lo, r.y_hi);
      m->body_pos[3 * stand[k] + 2] = uniform(r.z_lo, r.z_hi);
      press_qpos[k] = m->jnt_qposadr[sim.JointId("button_press_" + n)];
      cap_geom[k] = sim.GeomId("button_cap_geom_" + n);
    }
    mj_resetData(m, sim.data());
    sim.Forward();
    robot.SetJointPositions(robot.config().Posture("home"));
    // The arms keep off the stands (collision avoidance); the buttons may be touched.
    robot.SetStaticObstacleAvoidance(true, {"button_1", "button_2", "button_3"});
    rig.SetInitialControlPoint(InputSide::kRight, "left_ee");
    rig.SetVtrEnabled(vtr);
    rig.SetVtrFocus("left_ee");
    rig.Start();

    const mjData* d = sim.data();
    std::array<Eigen::Vector3d, kButtons> cap_top;
    for (int k = 0; k < kButtons; ++k)
      cap_top[k] = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * cap_geom[k]) +
                   Eigen::Vector3d(0, 0, m->geom_size[3 * cap_geom[k] + 1]);
    // Measured every cycle from the simulator.
    std::array<double, kButtons> pressed_at{-1.0, -1.0, -1.0};
    double base_travel = 0.0, min_clearance = std::numeric_limits<double>::infinity(), max_pelvis_rise = 0.0;
    long stand_contact_cycles = 0;
    Eigen::Vector2d last_base = robot.state().base_pose.head<2>();
    std::vector<double> extra(6, 0.0);
    const double t0 = sim.time();
    const double pelvis_start = rig.PointOf("squat").z();
    auto pressed = [&](int k) { return pressed_at[k] >= 0.0; };
    rig.SetCycleHook([&] {
      for (int k = 0; k < kButtons; ++k) {
        if (!pressed(k) && -d->qpos[press_qpos[k]] >= kPressedTravel) {
          pressed_at[k] = sim.time() - t0;
          // The cap lights up green: what the operator sees.
          float* rgba = m->geom_rgba + 4 * cap_geom[k];
          rgba[0] = 0.1f, rgba[1] = 0.85f, rgba[2] = 0.2f;
          m->geom_matid[cap_geom[k]] = -1;
        }
      }
      int touching = 0;
      for (int k = 0; k < kButtons; ++k) touching += robot.TouchingContactsWith(stand[k]);
      if (touching) {
        ++stand_contact_cycles;
        rig.recorder().CountForbiddenContact();
      }
      // The legs and wheels have no collision geometry: their footprint is checked here.
      const Eigen::Vector3d base = robot.state().base_pose;
      for (int k = 0; k < kButtons; ++k)
        min_clearance = std::min(
            min_clearance, FootprintGap(base, Eigen::Vector2d(m->body_pos[3 * stand[k]], m->body_pos[3 * stand[k] + 1])));
      base_travel += (base.head<2>() - last_base).norm();
      const double pelvis_rise = rig.PointOf("squat").z() - pelvis_start;
      max_pelvis_rise = std::max(max_pelvis_rise, pelvis_rise);
      last_base = base.head<2>();
      extra = {-d->qpos[press_qpos[0]], -d->qpos[press_qpos[1]], -d->qpos[press_qpos[2]],
               pelvis_rise, base_travel, min_clearance};
    });

    bool completed = true;
    if (rig.scripted()) {
      auto run = [&](OperatorPhase phase) {
        if (completed) completed &= rig.RunPhase(phase, &extra);
      };
      auto on = [](const std::string& control_point) {
        return OperatorEvent{0, InputSide::kRight, OperatorEventType::kSetControlPoint, control_point};
      };
      auto point = [](const Eigen::Vector3d& target, const Eigen::Vector3d& mask) {
        WristGoal g{WristGoal::Kind::kPoint, target};
        g.mask = mask;
        g.min_pull_m = 0.03;
        return g;
      };
      auto hand_to = [&](const std::string& name, const Eigen::Vector3d& target, double tolerance, double stall,
                         std::vector<OperatorEvent> start = {}) {
        OperatorPhase p;
        p.name = name;
        p.start_events = std::move(start);
        p.goals[1] = point(target, Eigen::Vector3d::Ones());
        p.tolerance = tolerance;
        p.stall_tolerance = stall;
        p.timeout_s = 60.0;
        run(p);
      };
      const double pelvis0 = rig.PointOf("squat").z();
      bool first = true;
      for (int k = 0; k < kButtons; ++k) {
        const std::string n = std::to_string(k + 1);
        const Eigen::Vector3d hover = cap_top[k] + Eigen::Vector3d(0, 0, kBallRadius + kHover);
        std::vector<OperatorEvent> start;
        if (!vtr) {
          // The thesis's way: the hand in first (the base will carry it past the stands), ...
          if (!first) {
            const Eigen::Vector3d base = robot.state().base_pose;
            const Eigen::Vector3d tucked =
                Eigen::Vector3d(base.x(), base.y(), 0) +
                Eigen::AngleAxisd(base.z(), Eigen::Vector3d::UnitZ()) * kTuckedHand;
            hand_to("bring the hand in", tucked, 0.04, 0.08);
          }
          // ... the rope on the base, drive it near the button, ...
          OperatorPhase drive;
          drive.name = "drive to button " + n;
          drive.start_events = {on("locomotion")};
          if (first) drive.start_events.push_back(OperatorEvent{0, InputSide::kRight, OperatorEventType::kActivate});
          const Eigen::Vector2d park = cap_top[k].head<2>() - kParkOffset;
          drive.goals[1] = point(Eigen::Vector3d(park.x(), park.y(), 0), Eigen::Vector3d(1, 1, 0));
          drive.tolerance = 0.03;
          drive.timeout_s = 60.0;
          run(drive);
          if (cap_top[k].z() > kHighButton) {  // ... the pelvis up for the high one, ...
            OperatorPhase squat;
            squat.name = "raise the pelvis for button " + n;
            squat.start_events = {on("squat")};
            squat.goals[1] = point(Eigen::Vector3d(0, 0, pelvis0 + kPelvisUp), Eigen::Vector3d(0, 0, 1));
            squat.tolerance = 0.01;
            squat.stall_tolerance = 0.02;
            run(squat);
          }
          start = {on("left_ee")};  // ... then the rope back on the hand.
        } else if (first) {
          start = {OperatorEvent{0, InputSide::kRight, OperatorEventType::kActivate}};
        }
        first = false;
        hand_to("reach over button " + n, hover, 0.03, 0.06, start);
        OperatorPhase press;
        press.name = "press button " + n;
        press.goals[1] = point(cap_top[k] + Eigen::Vector3d(0, 0, kBallRadius - kPressDepth), Eigen::Vector3d::Ones());
        press.required = {false, false};
        press.hold_s = 0.05;
        press.timeout_s = 20.0;
        press.done = [&, k] { return pressed(k); };
        run(press);
        hand_to("lift off button " + n, hover, 0.04, 0.06);
      }
      OperatorPhase rest;
      rest.name = "let go";
      rest.end_events = {OperatorEvent{0, InputSide::kRight, OperatorEventType::kDeactivate}};
      rest.timeout_s = 2.0;
      run(rest);
      rig.Idle(1.0);
    } else {
      rig.RunRecording(600.0, 2.0);
      rig.Idle(1.0);
    }

    // Judged from the simulator.
    int buttons_pressed = 0;
    double completion = 0.0;
    for (int k = 0; k < kButtons; ++k)
      if (pressed(k)) {
        ++buttons_pressed;
        completion = std::max(completion, pressed_at[k]);
      }
    const bool all_pressed = buttons_pressed == kButtons;
    MissionChecks checks;
    rig.AddOperatorCheck(completed, &checks);
    checks.Add("all_buttons_pressed", all_pressed, std::to_string(buttons_pressed) + " of 3 caps pressed >= 7 mm");
    checks.AddAtMost("stands_never_touched", static_cast<double>(stand_contact_cycles), 0.0, "cycles");
    checks.Add("wheels_clear_of_stands", min_clearance > 0.0,
               "closest wheel footprint to a stand " + FormatMeasure(min_clearance) + " m, expected > 0");
    const int switches = rig.tpo().control_point_switches();
    if (vtr && rig.scripted())
      checks.AddAtMost("no_control_point_switches", static_cast<double>(switches), 0.0, "switches");
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["vtr_enabled"] = vtr;
    summary["completion_time_s"] = all_pressed ? nlohmann::json(completion) : nlohmann::json(nullptr);
    summary["buttons_pressed"] = buttons_pressed;
    summary["button_pressed_at_s"] = nlohmann::json::array();
    for (int k = 0; k < kButtons; ++k)
      summary["button_pressed_at_s"].push_back(pressed(k) ? nlohmann::json(pressed_at[k]) : nlohmann::json(nullptr));
    summary["base_travel_m"] = base_travel;
    summary["min_stand_clearance_m"] = min_clearance;
    summary["max_pelvis_rise_m"] = max_pelvis_rise;
    summary["stand_contact_cycles"] = stand_contact_cycles;
    nlohmann::json caps = nlohmann::json::array();
    for (const Eigen::Vector3d& c : cap_top) caps.push_back({c.x(), c.y(), c.z()});
    summary["button_cap_tops"] = caps;
    rig.AddTpoSummary(&summary);  // control_point_switches, min_vtr, vtr
    rig.SaveOperatorRecording();
    auto plots = rig.StandardPlots();
    const auto vtr_plots = rig.VtrPlots();
    plots.insert(plots.end(), vtr_plots.begin(), vtr_plots.end());
    PlotSpec buttons = TimePlot("Button cap travel (pressed at 7 mm) and pelvis rise", "[m]");
    buttons.series = {{"button_1_travel", "button 1"}, {"button_2_travel", "button 2"}, {"button_3_travel", "button 3"},
                      {"pelvis_z", "pelvis rise", true}};
    plots.emplace_back("buttons.png", buttons);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeVtrThreeButtonsMission() { return std::make_unique<VtrThreeButtons>(); }

}  // namespace marionette
