#pragma once
// The bimanual grasp as the thesis runs it (§6.3), as named phases on a BimanualRig: find the
// object by its marker, open the arms in front of it, bring the hands beside it and to its faces
// (arms and base shared by the VTR weights), zero the force estimate, squeeze to the initial
// force, lift, weigh (m̄ from the hands' estimated forces), squeeze with f̄ = k m̄ g / (2 μ_s);
// carry with the cooperative admittance (object velocity from the caller, pre-scaled by the
// worst arm's VTR weights, the rest to the base); put down; let go.
//
// Every phase is logged by the rig; after a failed one the later ones do nothing and return
// false. Nothing here reads the simulator's state.

#include <functional>
#include <limits>
#include <optional>

#include "bimanual_rig.h"

namespace marionette {

class BimanualGraspPhases {
 public:
  // `half_size`: the object's known half dimensions (marker on its -x face, grasp along y);
  // `grasp_above`: how far above its centre the hands take it (forearms above the support);
  // `marker_id`: its marker (-1: bimanual.yaml's).
  BimanualGraspPhases(BimanualRig* rig, const Eigen::Vector3d& half_size, double initial_force_n,
                      double grasp_above = 0.09, int marker_id = -1);

  bool FindAndReach();         // find the marker, open the arms, beside, at the faces
  bool Grasp();                // tare, squeeze to the initial force, lift, settle
  bool Weigh();                // m̄ over the configured number of samples
  bool SqueezeAsRequired();    // ramp to f̄ and hold until it settles (within 3 % or 0.3 N)
  // Carries the object: each cycle `velocity` gives the operator's object velocity (world);
  // the arms take W ẋ (W: the per-axis smaller weight of the two arms), the base (I − W) ẋ.
  // `base_velocity` (optional) adds the operator's direct base command (world, planar). Ends
  // when `done` says so.
  bool Carry(const std::string& name, double timeout_s, const std::function<Eigen::Vector3d()>& velocity,
             const std::function<bool()>& done, const std::function<Eigen::Vector2d()>& base_velocity = {});
  // Holds the object still (squeeze kept) for `seconds`.
  bool HoldStill(const std::string& name, double seconds);
  // Lowers until the support carries it; `guide` (optional) adds the operator's horizontal
  // correction of the object's velocity (world; its z is ignored). With `lowest_hand_z`, the
  // lowering also ends once a hand is that low (an object let go into a deep container, the
  // hands above its walls), and the object is not pressed flat.
  bool PutDown(const std::function<Eigen::Vector3d()>& guide = {},
               double lowest_hand_z = -std::numeric_limits<double>::infinity());
  bool Release();              // open the hands, hold still

  // While the squeeze is being judged (settled at f̄ or carrying): for the caller's metrics.
  bool holding_at_target() const { return holding_at_target_; }
  bool weighing() const { return weighing_; }
  double force_target() const { return f_target_; }
  double mass_estimate() const { return estimator_.mass_kg(); }
  double mass_estimate_std() const { return estimator_.std_kg(); }
  int mass_samples() const { return estimator_.samples(); }
  double required_force() const { return f_required_; }
  double initial_force() const { return initial_force_; }
  const std::optional<ObjectEstimate>& object() const { return object_; }
  // Normal (squeeze) forces the hands feel, estimated: left, right.
  Eigen::Vector2d NormalForces() const;

 private:
  void Squeeze(BimanualCommand* c, const Eigen::Vector3d& xdot, bool stiff);
  bool Approach(const std::string& name, double ahead, double gap, double speed, double tolerance);

  BimanualRig* rig_;
  Eigen::Vector3d half_size_;
  double grasp_above_;
  int marker_id_;
  double initial_force_, f_target_, f_required_ = 0.0;
  CooperativeTransport law_;
  MassEstimator estimator_;
  std::optional<ObjectEstimate> object_;
  bool holding_at_target_ = false, weighing_ = false;
};

}  // namespace marionette
