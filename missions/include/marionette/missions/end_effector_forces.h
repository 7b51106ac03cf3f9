#pragma once
// EndEffectorForces: the external forces at some of a robot's points (end-effectors) from its
// joint torque sensors, as a real robot gets them: the generalised-momentum observer and the
// contact-force estimator (core/dynamics/momentum_observer.h) on a model of the robot — the
// controller's own, or a copy with deliberate link-mass errors. It reads the robot's measured
// joints and torques only, never the simulator's contacts. Used by the bimanual grasps and the
// haptic feedback of TPO runs.

#include <memory>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "marionette/core/dynamics/momentum_observer.h"
#include "marionette/core/kinematics/kinematic_model.h"
#include "marionette/missions/simulated_robot.h"

namespace marionette {

class EndEffectorForces {
 public:
  // `points`: where the forces act (link + point); each gets a 3D force.
  EndEffectorForces(SimulatedRobot* robot, std::vector<LinkFrame> points);

  // The estimators' model with every link's mass (and inertia) off by a factor drawn uniformly
  // in [1 − fraction, 1 + fraction] (seeded). Before the first Update.
  void SetModelMassError(double fraction, std::uint64_t seed);

  // Once per control cycle, after the robot's BeginCycle (this cycle's measurements).
  void Update();
  // Removes the standing offsets (sensor bias, model error at this posture); call with the
  // points free.
  void Tare() { observer_->Tare(); }

  const Eigen::Vector3d& force(int i) const { return wrenches_[static_cast<std::size_t>(i)].force; }  // world, N
  const KinematicModel& model() const { return *model_; }
  const Eigen::VectorXd& q() const { return q_; }  // this cycle's measured configuration

 private:
  void Build();

  SimulatedRobot* robot_;
  std::vector<LinkFrame> points_;
  std::unique_ptr<KinematicModel> model_;
  std::unique_ptr<MomentumObserver> observer_;
  std::unique_ptr<ContactForceEstimator> estimator_;
  std::vector<ContactWrench> wrenches_;
  Eigen::VectorXd q_, v_, tau_;
};

}  // namespace marionette
