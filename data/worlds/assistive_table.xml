<!-- Marionette world: assistive 6-DoF arm mounted on a table, a workspace RGB-D
     camera looking down at the table, and a seated (static) user next to the table.
     Table: x in [-0.6, 0.6], y in [-0.4, 0.4], top at z = 0.75; the user sits at -y. -->
<mujoco model="assistive_table">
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
    <!-- exposure as a camera would set it: white paper below saturation, so a laser spot shows on it -->
    <headlight ambient="0.22 0.22 0.22" diffuse="0.28 0.28 0.28" specular="0.05 0.05 0.05"/>
    <map znear="0.005"/>
  </visual>
  <asset>
    <texture name="skybox" type="skybox" builtin="gradient" rgb1="0.55 0.65 0.8" rgb2="0.1 0.12 0.16" width="512" height="512"/>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.32 0.36 0.42" rgb2="0.22 0.25 0.3" width="512" height="512" mark="edge" markrgb="0.45 0.48 0.52"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="2 2" texuniform="true" reflectance="0.08"/>
    <material name="wood" rgba="0.62 0.45 0.3 1" specular="0.2" shininess="0.3"/>
    <material name="table_leg" rgba="0.3 0.3 0.32 1"/>
  </asset>
  <include file="../robots/assistive_arm/assistive_arm.xml"/>
  <asset>
    <material name="chair" rgba="0.25 0.3 0.45 1"/>
    <material name="skin" rgba="0.87 0.7 0.58 1"/>
    <material name="shirt" rgba="0.3 0.55 0.7 1"/>
    <material name="trousers" rgba="0.2 0.22 0.3 1"/>
    <material name="pole" rgba="0.6 0.6 0.62 1"/>
    <!-- The paper keyboard (thesis 8.2), written by `marionette keyboard --out paper_keyboard.png --dpi 60`. -->
    <texture name="keyboard_tex" type="2d" file="../textures/paper_keyboard.png"/>
    <material name="keyboard_mat" texture="keyboard_tex" rgba="0.8 0.8 0.8 1" specular="0.05" shininess="0.1"/>
  </asset>
  <worldbody>
    <light name="sun" directional="true" pos="0 -0.3 6" dir="0.3 0.2 -1" diffuse="0.42 0.42 0.42" specular="0.1 0.1 0.1" castshadow="true"/>
    <light name="fill" directional="false" pos="-2 -3.3 3.5" dir="0.4 0.6 -0.6" diffuse="0.18 0.18 0.18" specular="0 0 0" castshadow="false" attenuation="1 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <!-- body frame at the centre of the table-top surface (z = 0.75) -->
    <body name="table" pos="0 0 0.75">
      <geom name="table_top" type="box" size="0.6 0.4 0.02" pos="0 0 -0.02" material="wood" friction="0.8 0.005 0.0001"/>
      <geom name="table_leg_0" type="box" size="0.025 0.025 0.355" pos="0.55 0.35 -0.395" material="table_leg"/>
      <geom name="table_leg_1" type="box" size="0.025 0.025 0.355" pos="0.55 -0.35 -0.395" material="table_leg"/>
      <geom name="table_leg_2" type="box" size="0.025 0.025 0.355" pos="-0.55 0.35 -0.395" material="table_leg"/>
      <geom name="table_leg_3" type="box" size="0.025 0.025 0.355" pos="-0.55 -0.35 -0.395" material="table_leg"/>
    </body>
    <!-- the paper keyboard lying on the table, its frame the sheet's (assistive.yaml keyboard.center, yaw) -->
    <geom name="paper_keyboard" type="box" size="0.2625 0.099 0.0005" pos="0.33 -0.10 0.7505" material="keyboard_mat" contype="0" conaffinity="0"/>
    <!-- the arm: arm_base on the table top near the far edge; its +x faces the user side (-y) -->
    <body name="arm_mount" pos="-0.35 0.22 0.75" quat="0.7071067812 0 0 -0.7071067812">
      <include file="../robots/assistive_arm/assistive_arm_body.xml"/>
    </body>
    <!-- workspace RGB-D camera 1 m above the table top, looking straight down; image up = +y (away from the user) -->
    <camera name="workspace_camera" pos="0 -0.05 1.75" xyaxes="1 0 0 0 1 0" fovy="42.5"/>
    <site name="workspace_camera_site" pos="0 -0.05 1.75" xyaxes="1 0 0 0 1 0" size="0.01" group="3"/>
    <geom name="camera_pole" type="capsule" size="0.02" fromto="0.75 0.0 0 0.75 0 1.85" material="pole"/>
    <geom name="camera_boom" type="capsule" size="0.015" fromto="0.75 0 1.85 0.0 -0.05 1.85" material="pole" contype="0" conaffinity="0"/>
    <geom name="camera_housing" type="box" size="0.045 0.0125 0.0125" pos="0 -0.05 1.77" quat="0.7071067812 0.7071067812 0 0" rgba="0.7 0.7 0.72 1" contype="0" conaffinity="0"/>
    <!-- chair and seated user (static), at the -y side of the table, facing +y -->
    <body name="chair" pos="0.05 -0.72 0">
      <geom name="chair_seat" type="box" size="0.22 0.22 0.025" pos="0 0 0.45" material="chair"/>
      <geom name="chair_back" type="box" size="0.22 0.025 0.25" pos="0 -0.22 0.72" material="chair"/>
      <geom name="chair_leg_0" type="cylinder" size="0.018 0.21" pos="0.19 0.19 0.21" material="pole"/>
      <geom name="chair_leg_1" type="cylinder" size="0.018 0.21" pos="-0.19 0.19 0.21" material="pole"/>
      <geom name="chair_leg_2" type="cylinder" size="0.018 0.21" pos="0.19 -0.19 0.21" material="pole"/>
      <geom name="chair_leg_3" type="cylinder" size="0.018 0.21" pos="-0.19 -0.19 0.21" material="pole"/>
    </body>
    <body name="user" pos="0.05 -0.72 0.475">
      <geom name="user_pelvis" type="capsule" size="0.13" fromto="-0.08 -0.08 0.1 0.08 -0.08 0.1" material="trousers"/>
      <geom name="user_thigh_l" type="capsule" size="0.075" fromto="-0.1 -0.05 0.08 -0.1 0.32 0.08" material="trousers"/>
      <geom name="user_thigh_r" type="capsule" size="0.075" fromto="0.1 -0.05 0.08 0.1 0.32 0.08" material="trousers"/>
      <geom name="user_shin_l" type="capsule" size="0.055" fromto="-0.1 0.34 0.05 -0.1 0.36 -0.4" material="trousers"/>
      <geom name="user_shin_r" type="capsule" size="0.055" fromto="0.1 0.34 0.05 0.1 0.36 -0.4" material="trousers"/>
      <geom name="user_foot_l" type="box" size="0.045 0.11 0.03" pos="-0.1 0.42 -0.44" material="trousers"/>
      <geom name="user_foot_r" type="box" size="0.045 0.11 0.03" pos="0.1 0.42 -0.44" material="trousers"/>
      <geom name="user_torso" type="box" size="0.17 0.1 0.24" pos="0 -0.1 0.42" material="shirt"/>
      <geom name="user_neck" type="capsule" size="0.045" fromto="0 -0.09 0.66 0 -0.08 0.74" material="skin"/>
      <geom name="user_head" type="sphere" size="0.1" pos="0 -0.06 0.84" material="skin"/>
      <geom name="user_upper_arm_l" type="capsule" size="0.045" fromto="-0.21 -0.1 0.62 -0.23 0.0 0.36" material="shirt"/>
      <geom name="user_upper_arm_r" type="capsule" size="0.045" fromto="0.21 -0.1 0.62 0.23 0.0 0.36" material="shirt"/>
      <geom name="user_forearm_l" type="capsule" size="0.038" fromto="-0.23 0.0 0.36 -0.16 0.3 0.33" material="skin"/>
      <geom name="user_forearm_r" type="capsule" size="0.038" fromto="0.23 0.0 0.36 0.16 0.3 0.33" material="skin"/>
      <geom name="user_hand_l" type="sphere" size="0.045" pos="-0.15 0.35 0.33" material="skin"/>
      <geom name="user_hand_r" type="sphere" size="0.045" pos="0.15 0.35 0.33" material="skin"/>
    </body>
    <camera name="scene_camera" pos="1.9 -1.9 1.85" xyaxes="0.666795 0.745241 0 -0.283797 0.253924 0.924652" fovy="45"/>
  </worldbody>
</mujoco>
