# Controller-side description of the assistive 6-DoF arm (see README "Use your own robot").
# Kinematics, masses and position limits come from assistive_arm_body.xml; this file adds what a
# controller needs: the position-controlled joints (RobotIo order), their velocity limits
# (2 rad/s, as the arm's vmax_* numerics) and acceleration limits, and joint impedance gains.
# No mobile base: the arm is bolted to the table (root body arm_base, placed by the world).
#
# Gains: kd ≈ 2·sqrt(kp·I) for the joint inertia I at mid reach (critically damped), and
# kd·dt/I_min < 0.3 at the smallest inertia each joint sees (arm folded), so the explicit
# damping stays far inside semi-implicit Euler's limit at 1 kHz.
name: assistive_arm
root_body: arm_base

gripper: {joint: dagana_jaw, closed: 0.0, open: 1.0}   # joint values, rad

joints:
  - {name: shoulder_yaw,   velocity: 2.0, acceleration: 6.0,  kp: 800,  kd: 40}
  - {name: shoulder_pitch, velocity: 2.0, acceleration: 6.0,  kp: 1000, kd: 60}
  - {name: elbow,          velocity: 2.0, acceleration: 8.0,  kp: 600,  kd: 25}
  - {name: wrist_1,        velocity: 2.0, acceleration: 10.0, kp: 150,  kd: 5}
  - {name: wrist_2,        velocity: 2.0, acceleration: 10.0, kp: 150,  kd: 5}
  - {name: wrist_3,        velocity: 2.0, acceleration: 10.0, kp: 80,   kd: 3}

postures:
  # shoulder_yaw, shoulder_pitch, elbow, wrist_1, wrist_2, wrist_3.
  # Elbow up, gripper tip 0.40 m in front of arm_base (+x, towards the user) and 0.20 m above
  # the table top, tool axis pointing straight down (shoulder_pitch + elbow + wrist_2 = pi);
  # in view of the workspace camera, 0.25 m from the user's hands.
  home: [0.0, 0.200227, 1.867457, 0.0, 1.073909, 0.0]
  # q = 0: stretched straight up (reach 1.02 m from the shoulder to the gripper tip).
  stretched: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]

end_effectors:
  right: {site: right_tip}

ik:
  damping: 0.05
  singular_threshold: 0.08
  position_margin: 0.02
  velocity_fraction: 0.95   # plan within 95 % of the velocity limits
