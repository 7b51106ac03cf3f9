<!-- Marionette world: CENTAURO-like robot at the origin facing +x, a table 1.8 m ahead
     with four target discs on its robot-facing edge.  Code may move table and targets
     (model.body_pos of "table" / "target_i"; frames sit on the table-top surface). -->
<mujoco model="reach_demo">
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
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0.9 0 6" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="false" pos="-1.1 -3 3.5" dir="0.4 0.6 -0.6" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false" attenuation="1 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <!-- body frame at the centre of the table-top surface (z = 0.75) -->
    <body name="table" pos="1.8 0 0.75">
      <geom name="table_top" type="box" size="0.4 0.6 0.02" pos="0 0 -0.02" material="wood" friction="0.8 0.005 0.0001"/>
      <geom name="table_leg_0" type="box" size="0.025 0.025 0.355" pos="0.35 0.55 -0.395" material="table_leg"/>
      <geom name="table_leg_1" type="box" size="0.025 0.025 0.355" pos="0.35 -0.55 -0.395" material="table_leg"/>
      <geom name="table_leg_2" type="box" size="0.025 0.025 0.355" pos="-0.35 0.55 -0.395" material="table_leg"/>
      <geom name="table_leg_3" type="box" size="0.025 0.025 0.355" pos="-0.35 -0.55 -0.395" material="table_leg"/>
    </body>
    <!-- targets: thin visual discs, body frame at the disc centre on the table surface -->
    <body name="target_0" pos="1.55 0.3 0.75">
      <geom name="target_0" type="cylinder" size="0.015 0.001" pos="0 0 0.001" rgba="0.9 0.1 0.1 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="target_0_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="target_1" pos="1.55 0.1 0.75">
      <geom name="target_1" type="cylinder" size="0.015 0.001" pos="0 0 0.001" rgba="0.1 0.75 0.15 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="target_1_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="target_2" pos="1.55 -0.1 0.75">
      <geom name="target_2" type="cylinder" size="0.015 0.001" pos="0 0 0.001" rgba="0.1 0.3 0.95 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="target_2_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="target_3" pos="1.55 -0.3 0.75">
      <geom name="target_3" type="cylinder" size="0.015 0.001" pos="0 0 0.001" rgba="0.95 0.8 0.05 1" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="target_3_site" pos="0 0 0" size="0.004" rgba="1 1 1 0.6" group="3"/>
    </body>
    <camera name="scene_camera" pos="0.9 -3.3 2.1" xyaxes="1 0 0 0 0.39055 0.920582" fovy="45"/>
  </worldbody>
</mujoco>
