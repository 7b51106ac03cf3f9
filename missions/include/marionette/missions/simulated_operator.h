#pragma once
// SimulatedOperator: a closed-loop model of a person wearing the TPO Suit, used as the
// operator in TPO missions. It watches the robot (with a human reaction delay), and moves its
// wrists to pull or push the virtual ropes towards its current goals: a target position of the
// control point's attachment point (along chosen axes), or a base yaw. Its wrist motion has a
// limited reach and speed and a physiological tremor; the trackers are sampled at 100 Hz.
// Events (activation, control-point switches, feature toggles, teaching) are issued one at a
// time with a human spacing between them. It is a PoseSource: the control node cannot tell it
// from a real suit or a CSV recording, and everything it sent is kept for writing an
// operator CSV.

#include <deque>
#include <random>
#include <string>
#include <vector>

#include "marionette/core/tpo/pose_source.h"

namespace marionette {

struct OperatorModelParams {
  double reaction_delay_s = 0.25;     // s, what the operator sees is this old
  double max_reach_m = 0.30;          // m, wrist displacement from the reference
  double max_wrist_speed = 0.6;       // m/s
  double tremor_amplitude_m = 0.0015; // m
  double tremor_frequency_hz = 8.0;   // Hz
  double sample_period_s = 0.01;      // s (100 Hz trackers)
  double event_spacing_s = 0.4;       // s between two operator actions
};

struct WristGoal {
  enum class Kind { kRest, kPoint, kYaw };
  Kind kind = Kind::kRest;
  Eigen::Vector3d target_W = Eigen::Vector3d::Zero();  // kPoint: where the attachment point should go
  Eigen::Vector3d mask = Eigen::Vector3d::Ones();      // kPoint: world axes the operator corrects
  double target_yaw = 0.0;                             // kYaw: base yaw, rad
  double gain = 1.5;                                   // m of wrist per m (or rad) of error
  double min_pull_m = 0.0;                             // keep at least this pull while far (dead zone)
};

// What the operator can see of the robot for one input at one instant.
struct OperatorView {
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();   // the rope's attachment point
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  // robot base orientation
  double base_yaw = 0.0;
};

class SimulatedOperator final : public PoseSource {
 public:
  SimulatedOperator(const OperatorModelParams& params, std::uint64_t seed);

  // Mission side, every control cycle: what the operator sees now (kept for the delay).
  void Observe(double now, InputSide side, const OperatorView& view);
  void SetGoal(InputSide side, const WristGoal& goal) { goals_[Index(side)] = goal; }
  const WristGoal& goal(InputSide side) const { return goals_[Index(side)]; }
  // Queues an action; actions go out in order, event_spacing_s apart.
  void QueueEvent(OperatorEvent event) { queued_.push_back(std::move(event)); }
  bool EventsPending() const { return !queued_.empty(); }
  // Goal error as the operator perceives it (delayed view), m or rad; +inf before any view.
  double PerceivedError(InputSide side) const;

  bool Poll(double now, std::vector<WristPoseSample>* samples, std::vector<OperatorEvent>* events) override;
  long rejected_samples() const override { return 0; }

  const std::vector<WristPoseSample>& sent_samples() const { return sent_samples_; }
  const std::vector<OperatorEvent>& sent_events() const { return sent_events_; }
  // Wrist displacement from its reference (operator frame), for plots.
  const Eigen::Vector3d& displacement(InputSide side) const { return wrist_[Index(side)].r; }

 private:
  struct Wrist {
    Eigen::Vector3d rest_O = Eigen::Vector3d::Zero();  // where the wrist was at the last reference
    Eigen::Vector3d r = Eigen::Vector3d::Zero();       // current displacement from rest
    double tremor_phase = 0.0;
    // Views older than this are of the previous control point (switched since): not acted on.
    double switched_at = -1.0;
  };
  const OperatorView* DelayedView(int side, double now) const;
  Eigen::Vector3d DesiredDisplacement(int side, const OperatorView& view) const;

  OperatorModelParams params_;
  std::mt19937_64 rng_;
  std::array<WristGoal, kNumInputs> goals_;
  std::array<Wrist, kNumInputs> wrist_;
  std::array<std::deque<std::pair<double, OperatorView>>, kNumInputs> views_;
  std::deque<OperatorEvent> queued_;
  double next_sample_t_ = 0.0;
  double next_event_t_ = 0.0;
  double now_ = 0.0;
  std::vector<WristPoseSample> sent_samples_;
  std::vector<OperatorEvent> sent_events_;
};

}  // namespace marionette
