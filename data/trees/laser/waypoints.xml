<?xml version="1.0"?>
<!-- Laser-guided interface: end-effector waypoints experiment [T 7.5.1, fig. "waypoints BT"].
     The head keeps the laser spot at the image's vertical centre (Gaze, started once and kept
     on); the left end-effector follows the spot, 0.1 m short of it along the base's x axis
     (so it does not touch the board), orientation free, but only while the spot is inside the
     left arm's workspace box — otherwise the robot stays still (no locomotion in this tree).
     Edit in Groot2 (load the node models from `marionette bt nodes --out nodes.xml`). -->
<root BTCPP_format="4" main_tree_to_execute="EeWaypoints">
  <BehaviorTree ID="EeWaypoints">
    <Sequence>
      <Gaze name="GazeTracking" command_mode="Track" linear_mode="Set" angular_mode="None" goal_frame="laser_spot"/>
      <InfiniteLoop>
        <ReactiveSequence>
          <IsGoalInArmXYRange name="IsGoalInLeftArmXYRange" goal_frame="laser_spot" x_range="0.55;0.95" y_range="0.0;0.5"/>
          <IsGoalInArmZRange name="IsGoalInLeftArmZRange" goal_frame="laser_spot" z_range="0.85;1.40"/>
          <LeftArm name="LeftArmTracking" command_mode="Track" linear_mode="Set" angular_mode="None"
                   goal_frame="laser_spot" final_goal_distance="-0.1;0;0" linear_error_norm="0.01"/>
        </ReactiveSequence>
      </InfiniteLoop>
    </Sequence>
  </BehaviorTree>
</root>
