<!-- Marionette world: TPO "arms workspace exploration" [T 4.3.2].  CENTAURO-like robot at the
     origin facing +x, no obstacles, three target markers per arm in front of the robot.
     Movable elements (top-level bodies; code may set model.body_pos, world frame, metres):
       left_target_0..2   small visual spheres (r 0.03, no collision), blue family: targets for
                          the LEFT end-effector site left_ee (ball centre).
       right_target_0..2  same, orange/red family: targets for the RIGHT site right_tip.
       Body frame = sphere centre (= the point the EE site must reach); each body has a site
       <name>_site there (group 3).
     Randomisation ranges (verified reachable with the torso fixed, pelvis_z = 0, base at the
     origin: position IK from the home posture, every joint >= 0.1 rad inside its limits, no
     self-collision; 6x6x6 grids over each box, 216/216 points for both sites):
       left  targets: x 0.50..0.75, y +0.10..+0.45, z 0.90..1.35
       right targets: x 0.50..0.75, y -0.45..-0.10, z 0.90..1.35
     The boxes are mirror images (y -> -y), so any left target mirrored gives a valid right
     target (the Mirroring-Motion experiment).  Defaults below: right_target_i = mirror of
     left_target_i.  Keep targets >= 0.08 m apart (sphere r 0.03 + EE tolerance). -->
<mujoco model="tpo_arms_workspace">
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
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0.5 0 6" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="false" pos="-1.5 -3 3.5" dir="0.4 0.6 -0.6" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false" attenuation="1 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <!-- left-arm targets (left_ee), blue family -->
    <body name="left_target_0" pos="0.60 0.30 1.20">
      <geom name="left_target_0" type="sphere" size="0.03" rgba="0.1 0.35 0.95 0.9" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="left_target_0_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="left_target_1" pos="0.70 0.18 1.05">
      <geom name="left_target_1" type="sphere" size="0.03" rgba="0.05 0.75 0.95 0.9" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="left_target_1_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="left_target_2" pos="0.55 0.40 0.95">
      <geom name="left_target_2" type="sphere" size="0.03" rgba="0.55 0.25 0.95 0.9" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="left_target_2_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <!-- right-arm targets (right_tip), orange/red family; defaults mirror the left ones -->
    <body name="right_target_0" pos="0.60 -0.30 1.20">
      <geom name="right_target_0" type="sphere" size="0.03" rgba="0.95 0.15 0.1 0.9" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="right_target_0_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="right_target_1" pos="0.70 -0.18 1.05">
      <geom name="right_target_1" type="sphere" size="0.03" rgba="1.0 0.55 0.05 0.9" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="right_target_1_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="right_target_2" pos="0.55 -0.40 0.95">
      <geom name="right_target_2" type="sphere" size="0.03" rgba="0.95 0.85 0.1 0.9" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="right_target_2_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <camera name="scene_camera" pos="2.5 -1.3 1.9" xyaxes="0.52635 0.85027 0 -0.29111 0.18021 0.93956" fovy="45"/>
  </worldbody>
</mujoco>
