<!-- Marionette world: laser-guided "locomanipulation pick-and-place" experiment [T 7.5.3].  A
     room with the CENTAURO-like robot (DAGANA gripper on the right arm) at the origin facing +x,
     a small table ahead with a block on it, a low stand with an open container to the table's
     left, and a person on the far side holding a laser pointer.  The person only
     shows in the images; it does not collide.
     Movable (top-level bodies; code may set model.body_pos, world frame; the mission draws
     them from the seed): table (top 0.4 x 0.4 m, top surface at 0.72 m when its body is at
     z = 0), stand (top 0.45 x 0.45 m, top surface at 0.45 m at z = 0), container (open tray,
     inner 0.30 x 0.30 m, rim 0.07 m above its base, placed on the stand), object (free block 0.04 x 0.04 x
     0.10 m, 0.15 kg, placed on the table), person. -->
<mujoco model="laser_pick_place">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.001" integrator="Euler" cone="elliptic" impratio="10" gravity="0 0 -9.81"/>
  <size njmax="3000" nconmax="800"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.4 0.4 0.4" specular="0.1 0.1 0.1"/>
    <map znear="0.005"/>
  </visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.42 0.4 0.37" rgb2="0.36 0.34 0.31" width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10" texuniform="true" reflectance="0.02"/>
    <texture name="wood_tex" type="2d" builtin="flat" rgb1="0.62 0.5 0.36" rgb2="0.55 0.43 0.3" mark="random" random="0.15" markrgb="0.5 0.38 0.26" width="256" height="256"/>
    <material name="table_top" texture="wood_tex" texrepeat="4 4" specular="0.2"/>
    <material name="table_leg" rgba="0.3 0.3 0.32 1"/>
    <material name="stand" rgba="0.45 0.47 0.5 1"/>
    <material name="container" rgba="0.45 0.5 0.58 1" specular="0.3"/>
    <material name="block" rgba="0.92 0.86 0.6 1"/>
    <material name="wall" rgba="0.75 0.74 0.7 1"/>
    <material name="clothes" rgba="0.2 0.3 0.5 1"/>
    <material name="skin" rgba="0.85 0.66 0.52 1"/>
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="2 0 6" dir="0.2 0.1 -1" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1" castshadow="true"/>
    <geom name="floor" type="plane" size="6 4 0.05" pos="2 0 0" material="floor_mat" condim="3"/>
    <geom name="wall_east" type="box" size="0.05 4 1.2" pos="5 0 1.2" material="wall"/>
    <geom name="wall_west" type="box" size="0.05 4 1.2" pos="-2 0 1.2" material="wall"/>
    <body name="table" pos="2.1 0 0">
      <geom name="table_top" type="box" size="0.2 0.2 0.02" pos="0 0 0.70" material="table_top" friction="0.8 0.01 0.001"/>
      <geom name="table_leg_0" type="box" size="0.02 0.02 0.34" pos="0.17 0.17 0.34" material="table_leg"/>
      <geom name="table_leg_1" type="box" size="0.02 0.02 0.34" pos="0.17 -0.17 0.34" material="table_leg"/>
      <geom name="table_leg_2" type="box" size="0.02 0.02 0.34" pos="-0.17 0.17 0.34" material="table_leg"/>
      <geom name="table_leg_3" type="box" size="0.02 0.02 0.34" pos="-0.17 -0.17 0.34" material="table_leg"/>
    </body>
    <body name="stand" pos="2.1 0.7 0">
      <geom name="stand" type="box" size="0.225 0.225 0.225" pos="0 0 0.225" material="stand" friction="0.8 0.01 0.001"/>
    </body>
    <body name="container" pos="2.1 0.7 0.45">
      <geom name="container_floor" type="box" size="0.16 0.16 0.005" pos="0 0 0.005" material="container"/>
      <geom name="container_wall_px" type="box" size="0.005 0.16 0.03" pos="0.155 0 0.04" material="container"/>
      <geom name="container_wall_nx" type="box" size="0.005 0.16 0.03" pos="-0.155 0 0.04" material="container"/>
      <geom name="container_wall_py" type="box" size="0.15 0.005 0.03" pos="0 0.155 0.04" material="container"/>
      <geom name="container_wall_ny" type="box" size="0.15 0.005 0.03" pos="0 -0.155 0.04" material="container"/>
    </body>
    <body name="object" pos="1.95 0 0.77">
      <freejoint name="object"/>
      <geom name="object" type="box" size="0.02 0.02 0.05" mass="0.15" material="block" condim="4" friction="1.0 0.01 0.001"/>
    </body>
    <body name="person" pos="3.1 -0.3 0">
      <geom name="person_legs" type="capsule" fromto="0 0 0.1 0 0 0.85" size="0.12" material="clothes" contype="0" conaffinity="0"/>
      <geom name="person_torso" type="capsule" fromto="0 0 0.95 0 0 1.4" size="0.16" material="clothes" contype="0" conaffinity="0"/>
      <geom name="person_head" type="sphere" pos="0 0 1.65" size="0.11" material="skin" contype="0" conaffinity="0"/>
      <geom name="person_arm" type="capsule" fromto="-0.05 0.12 1.42 -0.2 0.1 1.42" size="0.04" material="clothes" contype="0" conaffinity="0"/>
      <geom name="person_hand" type="sphere" pos="-0.22 0.1 1.42" size="0.035" material="skin" contype="0" conaffinity="0"/>
    </body>
    <camera name="scene_camera" pos="0.3 -2.3 2.3" xyaxes="0.89443 -0.44721 0 0.22577 0.45153 0.86322" fovy="50"/>
  </worldbody>
</mujoco>
