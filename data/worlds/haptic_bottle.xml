<!-- Marionette world: the haptic-enabled TPO mission [T 5.3].  CENTAURO-like robot at the origin
     facing +x.  Four stations, visited in order:
       1. bottle_table ahead: a bottle stands on it, picked with the right gripper (DAGANA);
       2. obstacle: a low crate on the floor on the robot's left, between the table and the box
          (the wheels must go round it; the arms pass over it);
       3. box_drawer: a drawer unit further left with an open box on it, the bottle goes inside;
       4. button_drawer: a second drawer unit further left still with an emergency button on
          top, pressed from above with the LEFT end-effector (the ball hand, site left_ee).
     Movable elements (top-level bodies; code may set model.body_pos, world frame, metres).
     Defaults and the ranges the mission draws from:
       bottle_table  frame at the centre of its top (0.50 x 0.60 m), top at z 0.75
                     (1.05, -0.25, 0.75)  x 1.04..1.08  y -0.27..-0.23
       bottle        free body, radius 0.022 m, height 0.22 m, 0.255 kg (origin at its centre); qpos0 sets
                     where it stands: (0.92, -0.30, 0.86)  x 0.90..0.94  y -0.33..-0.27
       obstacle      frame at the centre of its footprint (0.50 x 0.40 m, 0.60 m high)
                     (0.55, 0.95, 0)  x 0.50..0.60  y 0.90..1.00
       box_drawer    frame at the centre of its top (0.50 x 0.50 m), top at z 0.55
                     (0.95, 1.60, 0.55)  x 0.93..0.97  y 1.55..1.65
       box           static child of box_drawer: open box, inner 0.24 x 0.24 m, walls 0.07 m
                     high (rim 0.075 m above the drawer top: a bottle held near its top clears it
                     with the gripper), floor 5 mm thick
       button_drawer frame at the centre of its top (0.40 x 0.40 m), top at z 0.85
                     (0.85, 2.85, 0.85)  x 0.82..0.88  y 2.80..2.90
       button        on the button_drawer, 0.12 m nearer the robot than the top's centre (static
                     child at (-0.12, 0, 0)): yellow base 9 x 9 x 3 cm,
                     red cap (button_cap on slide joint button_press, axis +z, range -0.01..0,
                     stiffness 300 N/m, springref +0.005: ~1.5 N pre-load, ~3.6 N presses it
                     7 mm), cap top 5 cm above the drawer top; touch sensor button_touch.
                     "Pressed": qpos(button_press) < -0.007.
     The wheel footprint (+-0.43 m along the base x, +-0.40 m along y; the legs have no
     collision geometry) passes the obstacle's near face (x = 0.30 at most) with the base at
     x <= -0.20.  Collisions that fail a task: any robot part touching the obstacle, the
     bottle table, either drawer unit or the box.
     Cameras: scene_camera ahead of the robot on its right, over the whole course. -->
<mujoco model="haptic_bottle">
  <compiler autolimits="true" angle="radian"/>
  <!-- 1 kHz, semi-implicit Euler; elliptic friction cones + impratio for grasps that do not
       creep (as the other worlds). -->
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
    <texture name="wood_tex" type="2d" builtin="flat" rgb1="0.62 0.5 0.36" rgb2="0.55 0.43 0.3" mark="random" random="0.15" markrgb="0.5 0.38 0.26" width="256" height="256"/>
    <material name="table_top" texture="wood_tex" texrepeat="4 4" specular="0.2"/>
    <material name="table_leg" rgba="0.3 0.3 0.32 1"/>
    <material name="drawer" rgba="0.82 0.82 0.78 1" specular="0.2"/>
    <material name="drawer_front" rgba="0.7 0.72 0.7 1" specular="0.2"/>
    <material name="crate" rgba="0.75 0.45 0.2 1" specular="0.1"/>
    <material name="box" rgba="0.6 0.48 0.32 1" specular="0.1"/>
    <material name="bottle" rgba="0.25 0.55 0.85 0.9" specular="0.6" shininess="0.8"/>
    <material name="bottle_cap" rgba="0.95 0.95 0.95 1"/>
    <material name="button_base" rgba="0.95 0.8 0.1 1" specular="0.4" shininess="0.5"/>
    <material name="button_red" rgba="0.9 0.08 0.06 1" specular="0.5" shininess="0.6"/>
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="1.5 0 6" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="false" pos="-1.4 -3 3.5" dir="0.4 0.6 -0.6" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false" attenuation="1 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <!-- 1. the bottle table: frame at the centre of its top -->
    <body name="bottle_table" pos="1.05 -0.25 0.75">
      <geom name="bottle_table_top" type="box" size="0.25 0.30 0.02" pos="0 0 -0.02" material="table_top" friction="0.8 0.01 0.001"/>
      <geom name="bottle_table_leg_0" type="box" size="0.02 0.02 0.365" pos="0.22 0.27 -0.405" material="table_leg"/>
      <geom name="bottle_table_leg_1" type="box" size="0.02 0.02 0.365" pos="0.22 -0.27 -0.405" material="table_leg"/>
      <geom name="bottle_table_leg_2" type="box" size="0.02 0.02 0.365" pos="-0.22 0.27 -0.405" material="table_leg"/>
      <geom name="bottle_table_leg_3" type="box" size="0.02 0.02 0.365" pos="-0.22 -0.27 -0.405" material="table_leg"/>
    </body>
    <body name="bottle" pos="0.92 -0.30 0.86">
      <freejoint name="bottle_free"/>
      <!-- Collision: a capsule for the body (exact against the jaws, their proximity shells and
           the walls: cylinders go through MuJoCo's general convex test, whose depth is off for
           the shells' 15 cm margins) and a square foot it stands on, which only the world
           touches (contype 16). The cylinder is for looks. -->
      <geom name="bottle" type="capsule" size="0.022 0.0805" pos="0 0 0.0075" mass="0.24" rgba="0 0 0 0" group="3" condim="4" friction="1.0 0.01 0.001"/>
      <geom name="bottle_foot" type="box" size="0.015 0.015 0.01" pos="0 0 -0.10" mass="0.01" rgba="0 0 0 0" group="3" contype="16" conaffinity="1" condim="4" friction="1.0 0.01 0.001"/>
      <geom name="bottle_look" type="cylinder" size="0.022 0.11" material="bottle" contype="0" conaffinity="0" mass="0"/>
      <geom name="bottle_cap" type="cylinder" size="0.013 0.012" pos="0 0 0.122" mass="0.005" material="bottle_cap" contype="0" conaffinity="0"/>
    </body>
    <!-- 2. the obstacle: a low crate, frame at the centre of its footprint -->
    <body name="obstacle" pos="0.55 0.95 0">
      <geom name="obstacle" type="box" size="0.25 0.20 0.30" pos="0 0 0.30" material="crate"/>
    </body>
    <!-- 3. the box on its drawer unit: frame at the centre of the drawer's top -->
    <body name="box_drawer" pos="0.95 1.60 0.55">
      <geom name="box_drawer" type="box" size="0.25 0.25 0.275" pos="0 0 -0.275" material="drawer"/>
      <geom name="box_drawer_front_0" type="box" size="0.002 0.22 0.11" pos="-0.251 0 -0.14" material="drawer_front" contype="0" conaffinity="0"/>
      <geom name="box_drawer_front_1" type="box" size="0.002 0.22 0.11" pos="-0.251 0 -0.40" material="drawer_front" contype="0" conaffinity="0"/>
      <body name="box">
        <geom name="box_floor" type="box" size="0.13 0.13 0.0025" pos="0 0 0.0025" material="box"/>
        <geom name="box_wall_px" type="box" size="0.005 0.13 0.035" pos="0.125 0 0.04" material="box"/>
        <geom name="box_wall_nx" type="box" size="0.005 0.13 0.035" pos="-0.125 0 0.04" material="box"/>
        <geom name="box_wall_py" type="box" size="0.12 0.005 0.035" pos="0 0.125 0.04" material="box"/>
        <geom name="box_wall_ny" type="box" size="0.12 0.005 0.035" pos="0 -0.125 0.04" material="box"/>
      </body>
    </body>
    <!-- 4. the emergency button on its drawer unit: frame at the centre of the drawer's top -->
    <body name="button_drawer" pos="0.85 2.85 0.85">
      <geom name="button_drawer" type="box" size="0.20 0.20 0.425" pos="0 0 -0.425" material="drawer"/>
      <geom name="button_drawer_front_0" type="box" size="0.002 0.17 0.12" pos="-0.201 0 -0.17" material="drawer_front" contype="0" conaffinity="0"/>
      <geom name="button_drawer_front_1" type="box" size="0.002 0.17 0.12" pos="-0.201 0 -0.42" material="drawer_front" contype="0" conaffinity="0"/>
      <body name="button" pos="-0.12 0 0">
        <geom name="button_base_geom" type="box" size="0.045 0.045 0.015" pos="0 0 0.015" material="button_base"/>
        <body name="button_cap" pos="0 0 0.03">
          <joint name="button_press" type="slide" axis="0 0 1" range="-0.01 0" stiffness="300" springref="0.005" damping="3" armature="0.001" solreflimit="0.004 1"/>
          <geom name="button_cap_geom" type="cylinder" size="0.035 0.01" pos="0 0 0.01" mass="0.05" material="button_red" friction="1 0.005 0.0001"/>
          <site name="button_touch_site" type="cylinder" size="0.037 0.006" pos="0 0 0.02" rgba="1 1 0 0.3" group="3"/>
        </body>
      </body>
    </body>
    <camera name="scene_camera" pos="2.9 -1.3 2.5" xyaxes="0.7419 0.6705 0 -0.2996 0.3314 0.8947" fovy="50"/>
  </worldbody>
  <contact>
    <exclude body1="button" body2="button_cap"/>
  </contact>
  <sensor>
    <touch name="button_touch" site="button_touch_site"/>
  </sensor>
</mujoco>
