<!-- Marionette world: the block into a container, then the container to the final place
     [T 6.4.4].  bimanual_lab.xml's block on block_table; an open container on a side table
     (place_area) on the robot's left, the final place a second side table on its right.
       container  FREE body (joint container_free), frame at the centre of its floor's bottom
                  face; outer 0.40 (x) x 0.52 (y) x 0.22 (z) m, walls and floor 1 cm, inner
                  0.38 x 0.50 m (the block fits at any yaw the scene draws); 0.672 kg (with the
                  1.958 kg block: 2.630 kg, the thesis's).  Deep enough that the hands hold it
                  (0.19 m up) well above the loaded container's centre of mass (0.12 m up): held
                  lower, it creeps round the grip axis.  ArUco marker DICT_4X4_50 id 8 on its -x
                  wall at half its height (plate container_marker, 0.125 m square, the 0.10 m
                  marker in a white margin).  Placed on place_area's top, yaw +-0.1 rad.
       place_area the container's side table: frame at the centre of its top (z 0.70: the walls
                  end below the elbows of arms carrying the block over them); top 0.26 x 0.36 m,
                  narrower than the container, so the forearms (below the grip) pass beside it.
                  Default (1.20, 1.05, 0.70).  Range: x = block_table.x - 0.15 +- 0.05, y
                  0.95..1.25.
       final_table the final place, on the robot's right: frame at the centre of its top (z 0.90);
                  top 0.26 x 0.36 m like place_area's.  Default (1.20, -1.05, 0.90).  Range: x =
                  block_table.x - 0.15 +- 0.05, y -1.25..-0.95.
     Cameras: the robot's head_camera; scene_camera from the side. -->
<mujoco model="bimanual_container">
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
    <material name="passage" rgba="0.85 0.75 0.2 1" specular="0.3" shininess="0.3"/>
    <material name="passage_bar" rgba="0.9 0.2 0.15 1" specular="0.3" shininess="0.3"/>
    <material name="cardboard" rgba="0.72 0.56 0.36 1" specular="0.1" shininess="0.1"/>
    <material name="place_marker" rgba="0.1 0.8 0.3 0.8" emission="0.2"/>
      <texture name="aruco_tex" type="2d" file="../textures/aruco_4x4_50_id7.png"/>
    <material name="aruco" texture="aruco_tex" specular="0.1" shininess="0.1"/>
    <texture name="aruco8_tex" type="2d" file="../textures/aruco_4x4_50_id8.png"/>
    <material name="aruco8" texture="aruco8_tex" specular="0.1" shininess="0.1"/>
    <material name="container_mat" rgba="0.25 0.45 0.7 1" specular="0.2" shininess="0.2"/>
  </asset>
    <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="1 0 6" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="false" pos="-1.4 -3 3.5" dir="0.4 0.6 -0.6" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false" attenuation="1 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <body name="block_table" pos="1.35 0 0.80">
      <geom name="block_table_top" type="box" size="0.3 0.4 0.02" pos="0 0 -0.02" material="wood" friction="0.8 0.005 0.0001"/>
      <geom name="block_table_leg_0" type="box" size="0.025 0.025 0.38" pos="0.25 0.35 -0.42" material="table_leg"/>
      <geom name="block_table_leg_1" type="box" size="0.025 0.025 0.38" pos="0.25 -0.35 -0.42" material="table_leg"/>
      <geom name="block_table_leg_2" type="box" size="0.025 0.025 0.38" pos="-0.25 0.35 -0.42" material="table_leg"/>
      <geom name="block_table_leg_3" type="box" size="0.025 0.025 0.38" pos="-0.25 -0.35 -0.42" material="table_leg"/>
    </body>
    <!-- the block: free body, frame at its centre; grasped on its +-y faces -->
    <body name="block" pos="1.20 0 0.926">
      <freejoint name="block_free"/>
      <geom name="block_geom" type="box" size="0.125 0.2 0.125" mass="1.958" material="cardboard" friction="0.8 0.02 0.0001" condim="4"/>
      <geom name="block_marker" type="box" size="0.0625 0.0625 0.0005" pos="-0.1255 0 0" euler="0 1.5707963 0" material="aruco" contype="0" conaffinity="0" group="1" mass="0"/>
      <site name="block_site" pos="0 0 0" size="0.01" rgba="1 1 1 0.6" group="3"/>
    </body>
    <body name="place_area" pos="1.20 1.05 0.70">
      <geom name="place_table_top" type="box" size="0.13 0.18 0.02" pos="0 0 -0.02" material="wood" friction="0.8 0.005 0.0001"/>
      <geom name="place_table_leg_0" type="box" size="0.025 0.025 0.33" pos="0.10 0.15 -0.37" material="table_leg"/>
      <geom name="place_table_leg_1" type="box" size="0.025 0.025 0.33" pos="0.10 -0.15 -0.37" material="table_leg"/>
      <geom name="place_table_leg_2" type="box" size="0.025 0.025 0.33" pos="-0.10 0.15 -0.37" material="table_leg"/>
      <geom name="place_table_leg_3" type="box" size="0.025 0.025 0.33" pos="-0.10 -0.15 -0.37" material="table_leg"/>
    </body>
    <body name="container" pos="1.20 1.05 0.701">
      <freejoint name="container_free"/>
      <geom name="container_floor" type="box" size="0.20 0.26 0.005" pos="0 0 0.005" mass="0.2" material="container_mat" friction="0.8 0.02 0.0001" condim="4"/>
      <geom name="container_wall_xn" type="box" size="0.005 0.26 0.105" pos="-0.195 0 0.115" mass="0.09" material="container_mat" friction="0.8 0.02 0.0001" condim="4"/>
      <geom name="container_wall_xp" type="box" size="0.005 0.26 0.105" pos="0.195 0 0.115" mass="0.09" material="container_mat" friction="0.8 0.02 0.0001" condim="4"/>
      <geom name="container_wall_yn" type="box" size="0.19 0.005 0.105" pos="0 -0.255 0.115" mass="0.146" material="container_mat" friction="0.8 0.02 0.0001" condim="4"/>
      <geom name="container_wall_yp" type="box" size="0.19 0.005 0.105" pos="0 0.255 0.115" mass="0.146" material="container_mat" friction="0.8 0.02 0.0001" condim="4"/>
      <geom name="container_marker" type="box" size="0.0625 0.0625 0.0005" pos="-0.2005 0 0.11" euler="0 1.5707963 0" material="aruco8" contype="0" conaffinity="0" group="1" mass="0"/>
    </body>
    <body name="final_table" pos="1.20 -1.05 0.90">
      <geom name="final_table_top" type="box" size="0.13 0.18 0.02" pos="0 0 -0.02" material="wood" friction="0.8 0.005 0.0001"/>
      <geom name="final_area_marker" type="box" size="0.12 0.17 0.0005" pos="0 0 0.0005" material="place_marker" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="final_table_leg_0" type="box" size="0.025 0.025 0.43" pos="0.10 0.15 -0.47" material="table_leg"/>
      <geom name="final_table_leg_1" type="box" size="0.025 0.025 0.43" pos="0.10 -0.15 -0.47" material="table_leg"/>
      <geom name="final_table_leg_2" type="box" size="0.025 0.025 0.43" pos="-0.10 0.15 -0.47" material="table_leg"/>
      <geom name="final_table_leg_3" type="box" size="0.025 0.025 0.43" pos="-0.10 -0.15 -0.47" material="table_leg"/>
    </body>
    <camera name="scene_camera" pos="-0.6 -1.9 2.3" xyaxes="0.82159 -0.57008 0 0.24227 0.34915 0.90521" fovy="60"/>
  </worldbody>
</mujoco>
