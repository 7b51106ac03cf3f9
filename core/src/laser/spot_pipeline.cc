#include "marionette/core/laser/spot_pipeline.h"

namespace marionette {

SpotPipeline::SpotPipeline(const SpotPipelineParams& params, const RobotBodyFilter* body_filter)
    : params_(params), body_filter_(body_filter), tracker_(params.tracker) {}

const SpotEstimate& SpotPipeline::Process(const SpotFrame& frame, const KinematicData* kinematics) {
  SpotObservation o;
  o.colour_stamp_s = frame.colour_stamp_s;
  o.depth_stamp_s = frame.depth_stamp_s;
  o.detected = frame.detection.detected;
  last_point_R_.reset();
  if (o.detected && frame.depth.depth_m != nullptr) {
    const auto p_C = SpotPointInCamera(frame.intrinsics, frame.depth, frame.detection.u, frame.detection.v, params_.depth);
    if (p_C) {
      o.has_point = true;
      o.p_R = frame.X_RC * *p_C;
      last_point_R_ = o.p_R;
      o.on_robot = body_filter_ != nullptr && kinematics != nullptr && body_filter_->OnRobot(*kinematics, o.p_R);
    }
  }
  // No usable point: is the spot we track hidden behind the robot's own body?
  const SpotEstimate& previous = tracker_.estimate();
  if ((!o.has_point || o.on_robot) && previous.valid && body_filter_ != nullptr && kinematics != nullptr)
    o.hidden_by_robot = body_filter_->HidesPoint(*kinematics, frame.X_RC.translation(), previous.p_R);
  return tracker_.Update(o);
}

}  // namespace marionette
