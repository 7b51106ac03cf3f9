# TelePhysicalOperation set-up of the CENTAURO-like robot (thesis ch. 4).
# Forces: f = k_cam * s(r) in the robot base frame (operator standing behind the robot, facing
# the same way: wrist forward = push the robot forward).
suit:
  k_cam: 1.8                     # N/m [T 4.3]
  dead_zone_m: 0.02              # m, spherical zero-force zone around the reference
  filter_time_constant_s: 0.05   # s, first-order smoothing of the wrist displacement
  stale_timeout_s: 0.1           # s without a sample -> zero force
  operator_to_robot_rpy: [0, 0, 0]
stop_time_s: 0.2                 # stale input: its joints come to rest within this
base_link: base_link
initial_control_points: {left: left_ee, right: right_ee}

# Joint mass-spring-damper admittance [T eq. 4.5]: steady speed = tau / D, time constant M / D.
admittance:
  default: {mass: 0.05, stiffness: 0.0, damping: 0.5}
  joints:                        # wrist joints: lighter, so short levers still move them
    j_arm1_5: {mass: 0.02, damping: 0.4}
    j_arm1_6: {mass: 0.02, damping: 0.4}
    j_arm1_7: {mass: 0.02, damping: 0.4}
    j_arm2_5: {mass: 0.02, damping: 0.4}
    j_arm2_6: {mass: 0.02, damping: 0.4}
    j_arm2_7: {mass: 0.02, damping: 0.4}
  equilibrium: home              # q_eq (robot.yaml posture); used where stiffness > 0

control_points:
  # Postural (joint space, tau = J^T f): end-effectors, forearms (after the elbow), elbows.
  - {name: left_ee, kind: postural, site: left_ee, twin: right_ee,
     joints: [j_arm1_1, j_arm1_2, j_arm1_3, j_arm1_4, j_arm1_5, j_arm1_6, j_arm1_7]}
  - {name: right_ee, kind: postural, site: right_ee, twin: left_ee,
     joints: [j_arm2_1, j_arm2_2, j_arm2_3, j_arm2_4, j_arm2_5, j_arm2_6, j_arm2_7]}
  - {name: right_tip, kind: postural, site: right_tip,
     joints: [j_arm2_1, j_arm2_2, j_arm2_3, j_arm2_4, j_arm2_5, j_arm2_6, j_arm2_7]}
  - {name: left_forearm, kind: postural, link: arm1_5, point: [0, 0, -0.08], twin: right_forearm,
     joints: [j_arm1_1, j_arm1_2, j_arm1_3, j_arm1_4, j_arm1_5, j_arm1_6, j_arm1_7]}
  - {name: right_forearm, kind: postural, link: arm2_5, point: [0, 0, -0.08], twin: left_forearm,
     joints: [j_arm2_1, j_arm2_2, j_arm2_3, j_arm2_4, j_arm2_5, j_arm2_6, j_arm2_7]}
  - {name: left_elbow, kind: postural, link: arm1_3, point: [0.045, 0.05515, -0.074], twin: right_elbow,
     joints: [j_arm1_1, j_arm1_2, j_arm1_3, j_arm1_4, j_arm1_5, j_arm1_6, j_arm1_7]}
  - {name: right_elbow, kind: postural, link: arm2_3, point: [0.045, -0.05515, -0.074], twin: left_elbow,
     joints: [j_arm2_1, j_arm2_2, j_arm2_3, j_arm2_4, j_arm2_5, j_arm2_6, j_arm2_7]}
  # Cartesian (task space, xdot = K f, through the whole-body IK).
  - {name: locomotion, kind: cartesian, link: base_link, joints: [base_x, base_y, base_yaw],
     linear_gain: [0.8, 0.8, 0], task_rows: [1, 1, 0, 0, 0, 1]}
  - {name: locomotion_yaw, kind: cartesian, link: base_link, joints: [base_x, base_y, base_yaw],
     yaw_gain: 1.5, task_rows: [1, 1, 0, 0, 0, 1]}
  - {name: squat, kind: cartesian, link: pelvis, joints: [pelvis_z],
     linear_gain: [0, 0, 0.3], task_rows: [0, 0, 1, 0, 0, 0]}
  - {name: left_ee_cartesian, kind: cartesian, site: left_ee, twin: right_ee_cartesian,
     joints: [torso_yaw, j_arm1_1, j_arm1_2, j_arm1_3, j_arm1_4, j_arm1_5, j_arm1_6, j_arm1_7],
     linear_gain: [0.6, 0.6, 0.6], task_rows: [1, 1, 1, 1, 1, 1]}
  - {name: right_ee_cartesian, kind: cartesian, site: right_ee, twin: left_ee_cartesian,
     joints: [torso_yaw, j_arm2_1, j_arm2_2, j_arm2_3, j_arm2_4, j_arm2_5, j_arm2_6, j_arm2_7],
     linear_gain: [0.6, 0.6, 0.6], task_rows: [1, 1, 1, 1, 1, 1]}
  # The right gripper on its own arm (the torso stays: the left arm keeps its place while the
  # gripper works), as the haptics study drives it.
  - {name: right_gripper_cartesian, kind: cartesian, site: right_ee,
     joints: [j_arm2_1, j_arm2_2, j_arm2_3, j_arm2_4, j_arm2_5, j_arm2_6, j_arm2_7],
     linear_gain: [0.6, 0.6, 0.6], task_rows: [1, 1, 1, 1, 1, 1]}

# Manipulability-aware shared locomanipulation (thesis §6.2): a force on a listed end-effector
# moves the arm by W f and the base by K_nu (I - W) f, W from the arm's velocity transmission
# ratio (VTR) along base x, y, z: w = 1 above d + delta, 0 below d - delta, a smooth step between.
# Thresholds in m/s per rad/s of this arm (home posture: about 0.25, 0.27, 0.38; 0.13 along x
# with the arm stretched 0.4 m forward). The base's share goes to the locomotion control point
# (x, y) and the squat one (z, the pelvis height).
vtr:
  enabled: false                 # missions switch it on (vtr-three-buttons), or set true here
  control_points: [left_ee, right_ee, left_ee_cartesian, right_ee_cartesian]
  d: [0.20, 0.20, 0.22]
  delta: [0.03, 0.03, 0.03]
  normalised: false              # true: thresholds on beta / (the arm's largest beta), in [0, 1]
  base_gain: [0.8, 0.8, 0.3]     # K_nu for postural control points, m/(N s) (as locomotion, squat)
  planar_control_point: locomotion
  height_control_point: squat

# Wearable haptics (thesis Tables 5.1, 5.2; adapters/config/haptics_config.h): what each belt
# squeezes, at which force it is fully closed (squeeze 1 = the user's calibrated maximum, set on
# the board; virtual forces in the suit's units, k_cam x displacement: 0.4 = a hand 0.22 m from
# its reference), and what the ring buttons B1, B2 do.
haptics:
  belts:
    right: {forearm: {source: virtual_force, full_scale_n: 0.4}, finger: {source: gripper_force, full_scale_n: 30}}
    left: {forearm: {source: virtual_force, full_scale_n: 0.4}, finger: {source: external_force, full_scale_n: 40, deadband_n: 2}}
  buttons: {right: [force, gripper], left: [force, control_point]}
  moving_speed: 0.01   # m/s: a forearm squeezes only while the part its rope moves is moving
