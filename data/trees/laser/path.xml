<?xml version="1.0"?>
<!-- Laser-guided interface: locomotion tracking experiment [T 7.5.2, fig. "locomotion BT"] — the
     Tracking subtree without its manipulation branch. The robot first turns towards the spot
     (BaseYawTracking); once the spot lies inside the front cone (IsGoalInFront, |bearing| <=
     yaw_error) it drives towards it, keeping the spot 1 m ahead (final_goal_distance -1;0;0)
     so that it stays in the head camera's view, and facing it (angular Set: our base is
     omnidirectional, without it the robot would slide sideways instead of turning); when the spot leaves the cone the reactive
     fallback halts the planar motion and turns again. BaseYaw stops turning within
     angular_error_norm, a narrower cone than IsGoalInFront's: the two alternate, not chatter.
     No Gaze: the head looks at the floor ahead. -->
<root BTCPP_format="4" main_tree_to_execute="LocomotionTracking">
  <BehaviorTree ID="LocomotionTracking">
    <InfiniteLoop>
      <ReactiveFallback>
        <ReactiveSequence>
          <IsGoalInFront goal_frame="laser_spot" offset="0" yaw_error="0.3"/>
          <BasePlanar name="BasePlanarTracking" command_mode="Track" linear_mode="Set" angular_mode="Set"
                      goal_frame="laser_spot" final_goal_distance="-1;0;0" final_ref_orientation="0;0;0"
                      linear_error_norm="0.03" angular_error_norm="0.05"/>
        </ReactiveSequence>
        <BaseYaw name="BaseYawTracking" command_mode="Track" linear_mode="None" angular_mode="Set"
                 goal_frame="laser_spot" final_ref_orientation="0;0;0" angular_error_norm="0.08"/>
      </ReactiveFallback>
    </InfiniteLoop>
  </BehaviorTree>
</root>
