#pragma once
// ScriptedPoseSource: a scripted operator for tests and demos — wrist keyframes per side,
// sampled at a fixed rate, plus timed events.
//
// Between keyframes k and k+1 (times t_k < t_k+1) the wrist pose is
//   p(t) = p_k + s (p_k+1 − p_k),  R(t) = slerp(q_k, q_k+1, s),  s = (t − t_k) / (t_k+1 − t_k),
// in the tracker origin frame O (metres). A side with keyframes yields samples at
// t_0 + n / sample_rate_hz for every n with that time <= the last keyframe time, plus one at the
// last keyframe time when the grid misses it (so the script ends on its last pose); a side with
// one keyframe yields one sample. Events are forwarded at their own times. Poll(now) hands over
// every sample and event with t <= now, and returns false once everything has been handed over.
// All times are controller times (seconds).
//
// Throws (construction): std::invalid_argument naming the entry ("keyframes.right[2]: ...",
// "events[1]: ...") for non-increasing or non-finite keyframe times, non-finite positions, a
// zero quaternion, events out of time order or with a non-finite time, a control-point event
// without a name, or a sample rate that is not a finite positive number.
// Real-time: Poll does not throw, and allocates only to grow the caller's vectors and to copy
// long control-point names.

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "marionette/core/kinematics/rigid_transform.h"
#include "marionette/core/tpo/operator_input.h"
#include "marionette/core/tpo/pose_source.h"

namespace marionette {

struct PoseKeyframe {
  double t = 0.0;                                              // s
  Eigen::Vector3d p_OI = Eigen::Vector3d::Zero();              // wrist position in O, m
  Eigen::Quaterniond q_OI = Eigen::Quaterniond::Identity();    // wrist orientation (normalised)
};

struct ScriptedPoseSourceParams {
  std::array<std::vector<PoseKeyframe>, kNumInputs> keyframes;  // indexed by Index(side), increasing t
  std::vector<OperatorEvent> events;                            // non-decreasing t
  double sample_rate_hz = 100.0;
};

class ScriptedPoseSource final : public PoseSource {
 public:
  explicit ScriptedPoseSource(ScriptedPoseSourceParams params);

  bool Poll(double now, std::vector<WristPoseSample>* samples,
            std::vector<OperatorEvent>* events) override;
  long rejected_samples() const override { return 0; }  // the script is validated up front

  // The interpolated pose of `side` at time t (clamped to the first / last keyframe). The side
  // must have keyframes (always-on check).
  RigidTransform PoseAt(InputSide side, double t) const;
  // Number of samples `side` yields in all.
  std::size_t num_samples(InputSide side) const { return num_samples_[Index(side)]; }
  // Time of the last sample or event (0 for an empty script).
  double end_time() const { return end_time_; }
  const ScriptedPoseSourceParams& params() const { return params_; }

  // Starts the script again from its beginning.
  void Rewind();

 private:
  double SampleTime(int side, std::size_t n) const;

  ScriptedPoseSourceParams params_;
  std::array<std::size_t, kNumInputs> num_samples_{};
  std::array<std::size_t, kNumInputs> next_sample_{};
  std::size_t next_event_ = 0;
  double end_time_ = 0.0;
};

}  // namespace marionette
