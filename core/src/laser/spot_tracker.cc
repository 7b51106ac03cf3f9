#include "marionette/core/laser/spot_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {

const char* ToString(SpotRejection r) {
  switch (r) {
    case SpotRejection::kNone: return "none";
    case SpotRejection::kNotDetected: return "not_detected";
    case SpotRejection::kNoDepth: return "no_depth";
    case SpotRejection::kStampSkew: return "stamp_skew";
    case SpotRejection::kOutsideCropBox: return "outside_crop_box";
    case SpotRejection::kOnRobot: return "on_robot";
    case SpotRejection::kNonFinite: return "non_finite";
  }
  return "?";
}

SpotTracker::SpotTracker(const SpotTrackerParams& params) : params_(params), filter_(params.filter) {
  if (!(params.max_stamp_skew_s >= 0) || !(params.lost_timeout_s > 0) || !(params.max_hidden_hold_s >= 0))
    throw std::invalid_argument(
        "spot tracker: max_stamp_skew_s must be >= 0, lost_timeout_s > 0 and max_hidden_hold_s >= 0");
  if (params.crop_box_R.isEmpty()) throw std::invalid_argument("spot tracker: the crop box is empty (min > max)");
}

void SpotTracker::Reset() {
  estimate_ = SpotEstimate{};
  last_stamp_s_ = -1.0;
}

const SpotEstimate& SpotTracker::Update(const SpotObservation& o) {
  const double t = o.colour_stamp_s;
  if (!std::isfinite(t)) {
    estimate_.fresh = false;
    estimate_.rejection = SpotRejection::kNonFinite;
    return estimate_;
  }
  if (last_stamp_s_ >= 0 && t < last_stamp_s_) Reset();
  const double dt = last_stamp_s_ >= 0 ? t - last_stamp_s_ : 0.0;
  last_stamp_s_ = t;

  SpotRejection why = SpotRejection::kNone;
  if (!o.detected) why = SpotRejection::kNotDetected;
  else if (!o.has_point) why = SpotRejection::kNoDepth;
  else if (!std::isfinite(o.depth_stamp_s) || std::abs(o.depth_stamp_s - t) > params_.max_stamp_skew_s)
    why = SpotRejection::kStampSkew;
  else if (!o.p_R.allFinite()) why = SpotRejection::kNonFinite;
  else if (!params_.crop_box_R.contains(o.p_R)) why = SpotRejection::kOutsideCropBox;
  else if (o.on_robot) why = SpotRejection::kOnRobot;

  estimate_.rejection = why;
  estimate_.fresh = why == SpotRejection::kNone;
  estimate_.hidden = false;
  if (estimate_.fresh) {
    if (!estimate_.valid) filter_.Reset(o.p_R);  // (re)acquired: start at the spot
    else filter_.Step(o.p_R, dt);
    estimate_.valid = true;
    estimate_.raw_p_R = o.p_R;
    estimate_.last_seen_s = t;
  } else if (estimate_.valid) {
    estimate_.hidden = o.hidden_by_robot;
    const double timeout = o.hidden_by_robot ? std::max(params_.lost_timeout_s, params_.max_hidden_hold_s)
                                             : params_.lost_timeout_s;
    if (t - estimate_.last_seen_s > timeout) {
      estimate_.hidden = false;
      estimate_.valid = false;
    } else {
      // Hold: the spot is where it was last measured; a filter that was still catching up with
      // a moving spot settles there instead of stopping short.
      filter_.Step(estimate_.raw_p_R, dt);
    }
  }
  estimate_.p_R = filter_.position();
  estimate_.v_R = estimate_.valid ? filter_.velocity() : Eigen::Vector3d::Zero();
  return estimate_;
}

}  // namespace marionette
