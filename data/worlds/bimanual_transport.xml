<!-- Marionette world: bimanual grasp and transport of an object of unknown mass [T 6.3, 6.4.3]:
     bimanual_lab.xml plus a place table to the robot's left with the target rectangle.  CENTAURO-like
     robot at the origin facing +x; a table ahead with a wooden block on it; the block carries an
     ArUco marker (DICT_4X4_50 id 7, black square 0.10 m; data/robots/centauro_like/bimanual.yaml)
     on its robot-facing (-x) face, which the head camera sees from the start.
     Movable elements (top-level bodies; code may set model.body_pos, world frame, metres):
       block_table  frame at the centre of the table-top surface.  Default (1.35, 0, 0.80); top
                    0.6 (x) x 0.8 (y) m, front edge at x = block_table.x - 0.30.  Range: x 1.3..1.6,
                    y -0.1..0.1; keep z 0.80.
       block        FREE body (joint block_free), frame at its centre; geom block_geom 0.25 (x) x
                    0.40 (y) x 0.25 (z) m, friction 0.8 (wood on rubber), condim 4; mass 1.958 kg by
                    default (missions set body_mass and scale body_inertia, then mj_setConst).
                    Grasped on its +-y faces.  Placed through qpos of block_free (m->qpos0 before
                    mj_resetData): x = block_table.x - 0.14 .. -0.16 (centre 0.14..0.16 m behind the
                    front edge), y = block_table.y +- 0.05, yaw +-0.15 rad, z = 0.926 (it settles
                    to 0.925).  block_marker: the marker plate (visual only) on the -x face,
                    0.125 m square (the 0.10 m marker in a white margin); its -z face (the printed one)
                    faces -x of the block; the texture is written by `marionette marker --texture`.
       place_area   the place table; frame at the centre of the target rectangle ON the table top.
                    Default (1.20, 1.05, 0.80); top 0.6 (x) x 0.8 (y) m centred 0.15 m behind the
                    rectangle along x (its front edge at place_area.x - 0.15); geom
                    place_area_marker: green visual rectangle 0.35 (x) x 0.50 (y) m (the block's
                    footprint 0.25 x 0.40 plus 5 cm on every side).  Range: x = block_table.x - 0.15 +- 0.05,
                    y 0.95..1.25 (the tables 0.15..0.45 m apart); keep z 0.80.
     Cameras: the robot's head_camera; scene_camera from the side. -->
<mujoco model="bimanual_transport">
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
    <body name="place_area" pos="1.20 1.05 0.80">
      <geom name="place_table_top" type="box" size="0.3 0.4 0.02" pos="0.15 0 -0.02" material="wood" friction="0.8 0.005 0.0001"/>
      <geom name="place_area_marker" type="box" size="0.175 0.25 0.0005" pos="0 0 0.0005" material="place_marker" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="place_table_leg_0" type="box" size="0.025 0.025 0.38" pos="0.40 0.35 -0.42" material="table_leg"/>
      <geom name="place_table_leg_1" type="box" size="0.025 0.025 0.38" pos="0.40 -0.35 -0.42" material="table_leg"/>
      <geom name="place_table_leg_2" type="box" size="0.025 0.025 0.38" pos="-0.10 0.35 -0.42" material="table_leg"/>
      <geom name="place_table_leg_3" type="box" size="0.025 0.025 0.38" pos="-0.10 -0.35 -0.42" material="table_leg"/>
    </body>
    <camera name="scene_camera" pos="-0.6 -1.9 2.3" xyaxes="0.82159 -0.57008 0 0.24227 0.34915 0.90521" fovy="60"/>
  </worldbody>
</mujoco>
