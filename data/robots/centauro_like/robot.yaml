# Controller-side description of the CENTAURO-like robot (see README "Use your own robot").
# Kinematics, masses and position limits come from centauro_like.xml; this file adds what a
# controller needs: which joints are position-controlled (RobotIo order), their velocity and
# acceleration limits (velocities from the CENTAURO URDF), and joint impedance gains. The gains
# are those of the simulated joint servos: the damping keeps the heavy joints (shoulders, torso,
# carrying the outstretched arms) near critical damping — underdamped, they overshot a commanded
# velocity by 16 % after a sharp change and rang on after a stop.
name: centauro_like
root_body: base_link

base:
  joints: [base_x, base_y, base_yaw]   # planar base, commanded as a twist
  max_velocity: [0.6, 0.6, 0.8]        # m/s, m/s, rad/s
  max_acceleration: [1.0, 1.0, 1.5]    # m/s², m/s², rad/s²

gripper: {joint: dagana_jaw, closed: 0.0, open: 1.0}   # joint values, rad

# Joint torque sensors between gearbox and link (N·m): white-noise RMS, bound of each joint's
# constant bias, quantisation. The simulated RobotIo reports this as the measured τ.
torque_sensors: {noise_std: 0.05, bias_max: 0.2, resolution: 0.005}

joints:
  - {name: pelvis_z,  velocity: 0.15, acceleration: 0.8, kp: 60000, kd: 6000}   # squat
  - {name: torso_yaw, velocity: 1.0,  acceleration: 4.0, kp: 2000,  kd: 200}
  - {name: j_arm1_1,  velocity: 1.5,  acceleration: 6.0, kp: 1200,  kd: 120}
  - {name: j_arm1_2,  velocity: 1.5,  acceleration: 6.0, kp: 1200,  kd: 120}
  - {name: j_arm1_3,  velocity: 1.8,  acceleration: 8.0, kp: 800,   kd: 60}
  - {name: j_arm1_4,  velocity: 1.8,  acceleration: 8.0, kp: 800,   kd: 60}
  - {name: j_arm1_5,  velocity: 2.5,  acceleration: 10,  kp: 300,   kd: 30}
  - {name: j_arm1_6,  velocity: 2.5,  acceleration: 10,  kp: 300,   kd: 30}
  - {name: j_arm1_7,  velocity: 3.0,  acceleration: 12,  kp: 150,   kd: 12}
  - {name: j_arm2_1,  velocity: 1.5,  acceleration: 6.0, kp: 1200,  kd: 120}
  - {name: j_arm2_2,  velocity: 1.5,  acceleration: 6.0, kp: 1200,  kd: 120}
  - {name: j_arm2_3,  velocity: 1.8,  acceleration: 8.0, kp: 800,   kd: 60}
  - {name: j_arm2_4,  velocity: 1.8,  acceleration: 8.0, kp: 800,   kd: 60}
  - {name: j_arm2_5,  velocity: 2.5,  acceleration: 10,  kp: 300,   kd: 30}
  - {name: j_arm2_6,  velocity: 2.5,  acceleration: 10,  kp: 300,   kd: 30}
  - {name: j_arm2_7,  velocity: 3.0,  acceleration: 12,  kp: 150,   kd: 12}
  - {name: head_pitch, velocity: 1.5, acceleration: 6.0, kp: 120,   kd: 6, ik: false}

postures:
  # pelvis_z, torso_yaw, left arm 1..7, right arm 1..7, head_pitch (CENTAURO SRDF "home")
  home: [0.0, 0.0,
         0.520149, 0.320865, 0.274669, -2.23604, 0.0500815, -0.781461, -0.0567608,
         0.520149, -0.320865, -0.274669, -2.23604, -0.0500815, -0.781461, 0.0567608,
         0.0]

end_effectors:
  left: {site: left_ee}
  right: {site: right_tip}

# Collision avoidance (top IK priority): robot links closer than `activation` (MJCF geom margin
# must be at least this) never approach closer than `safe_distance`; with static_obstacles also
# links vs. bodies welded to the world (tables, walls; not the gripper jaws, which may touch).
self_collision: {safe_distance: 0.02, activation: 0.15, gain: 5.0, static_obstacles: false}

ik:
  damping: 0.05
  singular_threshold: 0.08
  position_margin: 0.02
  velocity_fraction: 0.85   # plan within 85 % of the velocity limits: the servos catching up a
                            # tracking lag at full speed (hostile input) overshoot by up to ~0.15 rad/s
