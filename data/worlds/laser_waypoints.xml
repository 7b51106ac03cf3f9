<!-- Marionette world: laser-guided "end-effector waypoints" experiment [T 7.5.1].  The
     CENTAURO-like robot at the origin facing +x, a whiteboard in front of its left arm (face at
     x = 0.80), and a person standing to the robot's left holding a laser pointer (hand at
     0.45, 1.20, 1.35; the pointer's emitter, where the beam leaves, at 0.50, 1.185, 1.34): the
     beam meets the board at a grazing angle so that it passes beside the end-effector, which
     stands 0.1 m in front of the spot.  The person only
     shows in the images; it does not collide.
     Waypoints (code draws them): on the board face x = 0.80, y 0.10..0.30, z 1.00..1.25 — with
     the -0.1 m x offset the left end-effector targets lie in its verified reachable box
     (x 0.70, see tpo_arms_workspace.xml) and inside the head camera's view.
     Movable (top-level bodies; code may set model.body_pos): whiteboard, person. -->
<mujoco model="laser_waypoints">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.001" integrator="Euler" cone="elliptic" impratio="10" gravity="0 0 -9.81"/>
  <size njmax="3000" nconmax="800"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
    <!-- exposed as an auto-exposure camera would: the whiteboard well below full scale -->
    <headlight ambient="0.27 0.27 0.27" diffuse="0.4 0.4 0.4" specular="0.1 0.1 0.1"/>
    <map znear="0.005"/>
  </visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.32 0.36 0.42" rgb2="0.22 0.25 0.3" width="512" height="512" mark="edge" markrgb="0.45 0.48 0.52"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="2 2" texuniform="true" reflectance="0.05"/>
    <material name="whiteboard" rgba="0.93 0.93 0.92 1" specular="0.3" reflectance="0.05"/>
    <material name="board_frame" rgba="0.55 0.57 0.6 1" specular="0.4"/>
    <material name="clothes" rgba="0.2 0.3 0.5 1"/>
    <material name="skin" rgba="0.85 0.66 0.52 1"/>
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0.5 0 6" dir="0.3 0.2 -1" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1" castshadow="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <body name="whiteboard" pos="0.81 0.25 1.05">
      <geom name="whiteboard_geom" type="box" size="0.01 0.45 0.35" material="whiteboard"/>
      <geom name="board_frame_top" type="box" size="0.015 0.46 0.01" pos="0 0 0.36" material="board_frame"/>
      <geom name="board_frame_bottom" type="box" size="0.015 0.46 0.01" pos="0 0 -0.36" material="board_frame"/>
      <geom name="board_leg_left" type="box" size="0.015 0.015 0.35" pos="0.01 0.44 -0.7" material="board_frame"/>
      <geom name="board_leg_right" type="box" size="0.015 0.015 0.35" pos="0.01 -0.44 -0.7" material="board_frame"/>
    </body>
    <body name="person" pos="0.25 1.35 0">
      <geom name="person_legs" type="capsule" fromto="0 0 0.1 0 0 0.85" size="0.12" material="clothes" contype="0" conaffinity="0"/>
      <geom name="person_torso" type="capsule" fromto="0 0 0.95 0 0 1.4" size="0.16" material="clothes" contype="0" conaffinity="0"/>
      <geom name="person_head" type="sphere" pos="0 0 1.65" size="0.11" material="skin" contype="0" conaffinity="0"/>
      <geom name="person_arm" type="capsule" fromto="0.02 -0.14 1.42 0.2 -0.15 1.35" size="0.04" material="clothes" contype="0" conaffinity="0"/>
      <geom name="person_hand" type="sphere" pos="0.2 -0.15 1.35" size="0.035" material="skin" contype="0" conaffinity="0"/>
      <geom name="pointer" type="cylinder" fromto="0.2 -0.15 1.35 0.235 -0.16 1.343" size="0.008" rgba="0.1 0.1 0.1 1" contype="0" conaffinity="0"/>
    </body>
    <camera name="scene_camera" pos="-0.8 -1.8 2.0" xyaxes="0.85027 -0.52635 0 0.19754 0.31910 0.92691" fovy="45"/>
  </worldbody>
</mujoco>
