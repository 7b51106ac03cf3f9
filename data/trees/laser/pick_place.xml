<?xml version="1.0"?>
<!-- Laser-guided interface: locomanipulation pick-and-place [T 7.5.3] with the complete tree of
     [T 7.4.2]: the top-level tree, Tracking, Gripper Grasp and Gripper Open.

     Top level: Gaze Tracking is started once and stays on (the head keeps the laser spot at the
     image's vertical centre). Then, forever, the operator's discrete request (root blackboard
     entry `user_request`: grasp | open | track | stop | none) selects a subtree through the
     `_while` preconditions; the reactive nodes halt the running subtree as soon as the request
     changes (e.g. "grasp" while tracking). Gripper Grasp and Gripper Open reset the request
     when they succeed (`_onSuccess`), so that they run once. "stop" (or "none") halts
     everything but the gaze: the robot holds.

     Tracking [fig. "pick-and-place BT"]: the robot keeps the spot on its right (our base frame:
     x forward, y left, so "right" is a negative angle; the thesis' 0.25 / 0.28 rad):
       - Base Yaw turns until the spot lies at yaw -0.25 rad;
       - inside the cone -0.28 +- 0.10 rad (IsGoalInFront) Base Planar drives the base to the
         spot + (-0.85, 0.38) m in its own axes, holding the heading (angular Keep);
       - once the spot is inside the right arm's reach (IsGoalInArmXYRange) the right
         end-effector follows it, 0.15 m above and 0.06 m short of it, the gripper pointing
         forward and 20 degrees down (quaternion w;x;y;z in the base frame), jaws opening
         sideways — if the spot is at a height the arm
         reaches from the current squat (IsGoalInArmZRange, measured from the pelvis),
         otherwise Squat Tracking raises/lowers the pelvis first.
     Gripper Grasp: Arm Forward (Reach: a relative move of the end-effector forward and down onto
     the object, orientation kept) -> Close Gripper -> Arm Backward (up and back).
     Gripper Open: opens the gripper.
     Edit in Groot2 (load the node models from `marionette bt nodes --out nodes.xml`). -->
<root BTCPP_format="4" main_tree_to_execute="PickPlace">
  <BehaviorTree ID="PickPlace">
    <Sequence>
      <Gaze name="GazeTracking" command_mode="Track" linear_mode="Set" angular_mode="None" goal_frame="laser_spot"/>
      <InfiniteLoop>
        <ReactiveSequence>
          <UserRequesting name="UserRequesting"/>
          <ReactiveFallback>
            <SubTree ID="GripperGrasp" name="GripperGrasp" _while="@user_request == 'grasp'" _onSuccess="@user_request := 'none'"/>
            <SubTree ID="GripperOpen" name="GripperOpen" _while="@user_request == 'open'" _onSuccess="@user_request := 'none'"/>
            <SubTree ID="Tracking" name="Tracking" _while="@user_request == 'track'"/>
          </ReactiveFallback>
        </ReactiveSequence>
      </InfiniteLoop>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="Tracking">
    <ReactiveFallback>
      <ReactiveSequence>
        <IsGoalInArmXYRange name="IsGoalInRightArmXYRange" goal_frame="laser_spot" x_range="0.55;0.88" y_range="-0.55;-0.15"/>
        <ReactiveFallback>
          <ReactiveSequence>
            <IsGoalInArmZRange name="IsGoalInRightArmZRange" goal_frame="laser_spot" z_range="-0.15;0.30" reference="squat"/>
            <RightArm name="RightArmTracking" command_mode="Track" linear_mode="Set" angular_mode="Set"
                      goal_frame="laser_spot" final_goal_distance="-0.06;-0.03;0.15"
                      final_ref_orientation="0.4053;0.5794;0.5794;0.4053" linear_error_norm="0.01" angular_error_norm="0.05"/>
          </ReactiveSequence>
          <Squat name="SquatTracking" command_mode="Track" linear_mode="Set" angular_mode="None"
                 goal_frame="laser_spot" final_goal_distance="0;0;0.05" linear_error_norm="0.01"/>
        </ReactiveFallback>
      </ReactiveSequence>
      <ReactiveSequence>
        <IsGoalInFront name="IsGoalInFront" goal_frame="laser_spot" offset="-0.28" yaw_error="0.10"/>
        <BasePlanar name="BasePlanarTracking" command_mode="Track" linear_mode="Set" angular_mode="Keep"
                    goal_frame="laser_spot" final_goal_distance="-0.85;0.38;0" linear_error_norm="0.03"/>
      </ReactiveSequence>
      <BaseYaw name="BaseYawTracking" command_mode="Track" linear_mode="None" angular_mode="Set"
               goal_frame="laser_spot" final_ref_orientation="0;0;-0.25" angular_error_norm="0.05"/>
    </ReactiveFallback>
  </BehaviorTree>

  <BehaviorTree ID="GripperGrasp">
    <Sequence>
      <RightArm name="ArmForward" command_mode="Reach" linear_mode="Set" angular_mode="Keep"
                goal_frame="right_tip" final_goal_distance="0.113;0;-0.162" linear_error_norm="0.008"/>
      <RightGripper name="CloseGripper" goal_frame="close"/>
      <RightArm name="ArmBackward" command_mode="Reach" linear_mode="Set" angular_mode="Keep"
                goal_frame="right_tip" final_goal_distance="-0.05;0;0.15" linear_error_norm="0.01"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="GripperOpen">
    <RightGripper name="OpenGripper" goal_frame="open"/>
  </BehaviorTree>
</root>
