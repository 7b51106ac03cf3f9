#pragma once
// The operator of a bimanual transport: the TPO Suit's two wrists as the held object's velocity
// (right wrist, TPO Cartesian motion: ẋ = K f) and, optionally, the base's (left wrist, ν = K_ν f)
// [T 6.3.3]. Input from the simulated person (who watches the object and pulls it toward where
// it should go), an operator CSV recording, or a live UDP stream (as for the TPO missions).

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "marionette/config/bimanual_config.h"
#include "marionette/core/tpo/pose_source.h"
#include "marionette/core/tpo/virtual_force.h"
#include "marionette/missions/mission.h"
#include "marionette/missions/simulated_operator.h"

namespace marionette {

// The TPO Suit's force parameters as tpo.yaml gives them.
VirtualForceParams SuitParams(const std::filesystem::path& tpo_yaml);

class ObjectOperator {
 public:
  // `suit`: the TPO Suit's force parameters (tpo.yaml); `seed`: the simulated person's.
  ObjectOperator(const MissionOptions& options, const VirtualForceParams& suit, const BimanualConfig& config);
  ~ObjectOperator();

  bool simulated() const { return simulated_ != nullptr; }
  // The simulated person: what they see (the object, the robot's base: x, y, yaw) and where
  // they want the object and, for long carries, the base (world); no target: that wrist rests.
  void Observe(double now, const Eigen::Vector3d& object_W, const Eigen::Vector3d& base_pose);
  void SetTarget(const Eigen::Vector3d& target_W, const Eigen::Vector3d& mask = Eigen::Vector3d::Ones());
  void SetBaseTarget(const Eigen::Vector2d& base_W);
  void ClearTarget();
  double PerceivedError() const;  // m, the simulated person's (+inf when not simulated)
  // Reads the input up to `now`. False once a recording has ended.
  bool Poll(double now);
  // The commands, world frame.
  Eigen::Vector3d ObjectVelocity(const Eigen::Matrix3d& R_WB) const;
  Eigen::Vector2d BaseVelocity(const Eigen::Matrix3d& R_WB) const;
  long rejected_samples() const { return source_->rejected_samples(); }

 private:
  VirtualForceParams suit_;
  BimanualConfig config_;
  std::unique_ptr<PoseSource> source_;
  SimulatedOperator* simulated_ = nullptr;
  std::array<VirtualForceState, kNumInputs> force_;
  std::vector<WristPoseSample> samples_;
  std::vector<OperatorEvent> events_;
  double now_ = 0.0;
};

}  // namespace marionette
