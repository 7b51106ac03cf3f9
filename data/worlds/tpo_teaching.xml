<!-- Marionette world: TPO "teaching end-effector poses" [T 4.3.3].  CENTAURO-like robot at the
     origin facing +x, a table in front, four red target crosses the RIGHT gripper tip (site
     right_tip) is guided through (teaching), then replayed autonomously.
     Movable elements (top-level bodies; code may set model.body_pos, world frame, metres):
       table            body frame at the centre of the table-top surface, default (0.85, 0, 0.75);
                        top 0.76 x 1.2 m (front edge at x = 0.47).  Keep it where it is (or x
                        0.85..0.95): with the front edge closer than x ~0.45 the top would hit the
                        pelvis chassis (x <= 0.29, z 0.64..0.81) / the arms in the home posture.
       teach_target_0..3  thin visual red crosses (no collision, 8 cm arms), body frame at the
                        cross centre, 5 cm above the table top: the points right_tip must pass.
                        Each has a site teach_target_k_site there, and a faint mark on the table
                        top right below it.
     Randomisation range for the crosses (verified on a 7x7 grid, 49/49 points: right_tip reaches
     each point with the gripper tool axis pointing straight down, IK with restarts, torso, pelvis
     (pelvis_z = 0) and base fixed, every joint >= 0.1 rad inside its limits, no self-collision,
     no contact with the table):
       x 0.60..0.76, y -0.36..0.00, z = table top + 0.05 (= 0.80).  Keep them >= 0.1 m apart.
     NOTE for controllers: 5 cm above the table the gripper must point DOWN (tool axis ~ -z).  A
     position-only IK/virtual-force pull from the home posture (gripper pointing forward) sweeps the
     DAGANA housing and wrist into the table top for every point beyond x ~0.55; with a tool-axis-down
     task (or a pre-pose 10-15 cm above the cross with the wrist bent down) the home-seeded IK reaches
     all four defaults collision-free.
     Defaults: (0.65,-0.26) (0.76,-0.20) (0.72,-0.02) (0.62,-0.10) - a loop in front of the right arm. -->
<mujoco model="tpo_teaching">
  <compiler autolimits="true" angle="radian"/>
  <!-- 1 kHz.  Semi-implicit Euler: with the PD torques computed outside, "implicit" gives no extra
       stability margin (external damping stays explicit), and it costs 2-4x per step here; the
       internal velocity servos / joint damping are far inside Euler's limit (kv*dt/M < 0.3).
       Switching to integrator="implicit" is a drop-in change.  Elliptic friction cones +
       impratio for grasps that do not creep. -->
  <option timestep="0.001" integrator="Euler" cone="elliptic" impratio="10" gravity="0 0 -9.81"/>
  <size njmax="3000" nconmax="800"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.4 0.4 0.4" specular="0.1 0.1 0.1"/>
    <map znear="0.005"/>
  </visual>
  <asset>
    <texture name="skybox" type="skybox" builtin="gradient" rgb1="0.55 0.65 0.8" rgb2="0.1 0.12 0.16" width="512" height="512"/>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.32 0.36 0.42" rgb2="0.22 0.25 0.3" width="512" height="512" mark="edge" markrgb="0.45 0.48 0.52"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="2 2" texuniform="true" reflectance="0.08"/>
    <material name="wood" rgba="0.62 0.45 0.3 1" specular="0.2" shininess="0.3"/>
    <material name="table_leg" rgba="0.3 0.3 0.32 1"/>
    <material name="cross_red" rgba="0.9 0.05 0.05 1" emission="0.3"/>
    <material name="cross_mark" rgba="0.75 0.1 0.1 0.45"/>
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <default>
    <default class="cross">
      <geom type="box" contype="0" conaffinity="0" group="1" mass="0" material="cross_red"/>
    </default>
  </default>
  <worldbody>
    <light name="sun" directional="true" pos="0.6 0 6" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="false" pos="-1.4 -3 3.5" dir="0.4 0.6 -0.6" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false" attenuation="1 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <!-- body frame at the centre of the table-top surface (z = 0.75) -->
    <body name="table" pos="0.85 0 0.75">
      <geom name="table_top" type="box" size="0.38 0.6 0.02" pos="0 0 -0.02" material="wood" friction="0.8 0.005 0.0001"/>
      <geom name="table_leg_0" type="box" size="0.025 0.025 0.355" pos="0.33 0.55 -0.395" material="table_leg"/>
      <geom name="table_leg_1" type="box" size="0.025 0.025 0.355" pos="0.33 -0.55 -0.395" material="table_leg"/>
      <geom name="table_leg_2" type="box" size="0.025 0.025 0.355" pos="-0.33 0.55 -0.395" material="table_leg"/>
      <geom name="table_leg_3" type="box" size="0.025 0.025 0.355" pos="-0.33 -0.55 -0.395" material="table_leg"/>
    </body>
    <!-- teaching targets: red crosses, body frame at the cross centre (5 cm above the table top) -->
    <body name="teach_target_0" pos="0.65 -0.26 0.80">
      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>  <!-- static marker body; two massless geoms need an explicit inertial -->
      <geom name="teach_target_0_a" class="cross" size="0.04 0.005 0.0015" quat="0.9238795 0 0 0.3826834"/>
      <geom name="teach_target_0_b" class="cross" size="0.04 0.005 0.0015" quat="0.9238795 0 0 -0.3826834"/>
      <geom name="teach_target_0_mark" type="cylinder" size="0.02 0.0005" pos="0 0 -0.0495" material="cross_mark" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="teach_target_0_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="teach_target_1" pos="0.76 -0.20 0.80">
      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>  <!-- static marker body; two massless geoms need an explicit inertial -->
      <geom name="teach_target_1_a" class="cross" size="0.04 0.005 0.0015" quat="0.9238795 0 0 0.3826834"/>
      <geom name="teach_target_1_b" class="cross" size="0.04 0.005 0.0015" quat="0.9238795 0 0 -0.3826834"/>
      <geom name="teach_target_1_mark" type="cylinder" size="0.02 0.0005" pos="0 0 -0.0495" material="cross_mark" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="teach_target_1_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="teach_target_2" pos="0.72 -0.02 0.80">
      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>  <!-- static marker body; two massless geoms need an explicit inertial -->
      <geom name="teach_target_2_a" class="cross" size="0.04 0.005 0.0015" quat="0.9238795 0 0 0.3826834"/>
      <geom name="teach_target_2_b" class="cross" size="0.04 0.005 0.0015" quat="0.9238795 0 0 -0.3826834"/>
      <geom name="teach_target_2_mark" type="cylinder" size="0.02 0.0005" pos="0 0 -0.0495" material="cross_mark" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="teach_target_2_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="teach_target_3" pos="0.62 -0.10 0.80">
      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-7 1e-7 1e-7"/>  <!-- static marker body; two massless geoms need an explicit inertial -->
      <geom name="teach_target_3_a" class="cross" size="0.04 0.005 0.0015" quat="0.9238795 0 0 0.3826834"/>
      <geom name="teach_target_3_b" class="cross" size="0.04 0.005 0.0015" quat="0.9238795 0 0 -0.3826834"/>
      <geom name="teach_target_3_mark" type="cylinder" size="0.02 0.0005" pos="0 0 -0.0495" material="cross_mark" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="teach_target_3_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <camera name="scene_camera" pos="1.9 -1.5 1.75" xyaxes="0.71984 0.69414 0 -0.29152 0.30231 0.90754" fovy="45"/>
  </worldbody>
</mujoco>
