#pragma once
// ScrewThread: the world's model of a screw cap on a bottle (simulator physics, like the knife's
// forces in assist-bread; the robot never reads it). MuJoCo has no threads, so two "connect"
// equalities from the bottle to the cap, at two points of the bottle's axis (a hinge about the
// axis: the cap stays coaxial and turns freely), are re-placed every step:
//   - engaged: the cap sits `pitch_m` higher per turn it has been unscrewed (counter-clockwise
//     seen from above, the usual right-hand thread); turned past closed, a stiff spring torque
//     (`stop_nm_per_rad`) holds it back; its turning relative to the bottle is damped by a third
//     equality, "<connects>_friction" (a weld re-aimed at the cap's pose every step, so that only
//     its damping acts: the world's solref sets it), so the bottle does not spin freely under a
//     held cap and the jaws must grip the cap to turn it;
//   - unscrewed past `turns`: the connects let go, the cap is off (in the jaws);
//   - a cap brought back onto the neck (coaxial, at the thread's start) engages it again.
// Call Step() once per simulation step.
#include <string>

#include <Eigen/Geometry>

#include "marionette/mujoco/simulation.h"

namespace marionette {

struct ScrewThreadParams {
  double closed_offset_m = 0.206;  // the cap's centre over the bottle's frame, closed
  double pitch_m = 0.003;          // rise per turn
  double turns = 0.75;             // from closed to off
  double stop_nm_per_rad = 3.0;    // past closed
  // Engaging again: the cap within this of the bottle's axis, tilted less than this, its
  // height within the window around the thread's start.
  double engage_lateral_m = 0.004;
  double engage_tilt_rad = 0.15;
  double engage_window_m = 0.004;
};

class ScrewThread {
 public:
  // `connects`: connect equalities "<connects>_a", "<connects>_b" and a weld "<connects>_friction",
  // all from `bottle` (body1) to `cap` (body2).
  ScrewThread(Simulation* sim, const std::string& bottle, const std::string& cap, const std::string& connects,
              ScrewThreadParams params = {});

  void Step();

  bool engaged() const { return engaged_; }
  // How far the cap is unscrewed (rad, 0 closed .. turns * 2 pi) while engaged.
  double unscrewed_rad() const { return angle_; }
  double off_rad() const;  // turns * 2 pi
  bool ever_off() const { return ever_off_; }
  int times_engaged() const { return engagements_; }
  // The cap's pose in the bottle's frame (what the user sees when they bring the bottle back).
  Eigen::Isometry3d CapInBottle() const;
  double thread_start_offset_m() const;  // the cap's centre over the bottle's frame when it comes off

 private:
  double TwistAboutAxis() const;  // the cap's rotation about the bottle's axis (rad, wrapped)
  void Aim();
  void Activate(bool on);
  void Torque(double tau);  // about the bottle's axis: on the cap, the opposite on the bottle

  Simulation* sim_;
  ScrewThreadParams params_;
  int bottle_ = -1, cap_ = -1;
  int connect_[2] = {-1, -1};
  int friction_ = -1;
  bool engaged_ = true, ever_off_ = false, armed_ = true;
  int engagements_ = 0;
  double last_twist_ = 0.0;
  double raw_ = 0.0;          // unwrapped unscrewing (may pass the limits for a step)
  double angle_ = 0.0;        // clamped to [0, off]
  double engaged_at_s_ = -1e9;
  Eigen::Isometry3d seat_from_ = Eigen::Isometry3d::Identity();  // the cap in the bottle when it engaged
};

}  // namespace marionette
