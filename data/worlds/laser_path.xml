<!-- Marionette world: laser-guided "locomotion tracking" experiment [T 7.5.2].  A room (floor
     10 x 6 m, walls) with the CENTAURO-like robot at the origin facing +x, obstacles in the
     middle of the room, a target marker on the floor, and a person at the side of the room
     holding a laser pointer (hand at -0.5, 1.8, 1.4).  The robot's head looks down at the floor
     ahead (head pitch set by the mission).
     Movable (top-level bodies; code may set model.body_pos, world frame): obstacle_0,
     obstacle_1 (boxes 0.5 x 0.5 x 0.8 m standing on the floor), target (a flat disc marker,
     no collision), person. -->
<mujoco model="laser_path">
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
    <material name="wall" rgba="0.75 0.74 0.7 1"/>
    <material name="crate" rgba="0.55 0.42 0.28 1"/>
    <material name="marker" rgba="0.1 0.45 0.9 1"/>
    <material name="clothes" rgba="0.2 0.3 0.5 1"/>
    <material name="skin" rgba="0.85 0.66 0.52 1"/>
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="2 0 6" dir="0.2 0.1 -1" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1" castshadow="true"/>
    <geom name="floor" type="plane" size="6 4 0.05" pos="3 0 0" material="floor_mat" condim="3"/>
    <geom name="wall_north" type="box" size="6 0.05 1.2" pos="3 4 1.2" material="wall"/>
    <geom name="wall_south" type="box" size="6 0.05 1.2" pos="3 -4 1.2" material="wall"/>
    <geom name="wall_east" type="box" size="0.05 4 1.2" pos="9 0 1.2" material="wall"/>
    <geom name="wall_west" type="box" size="0.05 4 1.2" pos="-3 0 1.2" material="wall"/>
    <body name="obstacle_0" pos="2.5 0 0.4">
      <geom name="obstacle_0" type="box" size="0.25 0.25 0.4" material="crate"/>
    </body>
    <body name="obstacle_1" pos="4.5 1.5 0.4">
      <geom name="obstacle_1" type="box" size="0.25 0.25 0.4" material="crate"/>
    </body>
    <body name="target" pos="5 0 0.001">
      <geom name="target" type="cylinder" size="0.15 0.001" material="marker" contype="0" conaffinity="0"/>
    </body>
    <body name="person" pos="-0.6 1.9 0">
      <geom name="person_legs" type="capsule" fromto="0 0 0.1 0 0 0.85" size="0.12" material="clothes" contype="0" conaffinity="0"/>
      <geom name="person_torso" type="capsule" fromto="0 0 0.95 0 0 1.4" size="0.16" material="clothes" contype="0" conaffinity="0"/>
      <geom name="person_head" type="sphere" pos="0 0 1.65" size="0.11" material="skin" contype="0" conaffinity="0"/>
      <geom name="person_arm" type="capsule" fromto="0.05 -0.12 1.42 0.1 -0.1 1.4" size="0.04" material="clothes" contype="0" conaffinity="0"/>
    </body>
    <camera name="scene_camera" pos="-1.5 -3.5 4.0" xyaxes="0.63127 -0.77556 0 0.45377 0.36934 0.81098" fovy="55"/>
  </worldbody>
</mujoco>
