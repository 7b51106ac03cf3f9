<!-- Marionette world: TPO "locomotion and pick & place box" [T 4.3.5].  CENTAURO-like robot at the
     origin facing +x.  2.5 m ahead a low passage the robot only passes squatted; behind it a box on
     a table (bimanual grasp: left ball hand + right DAGANA gripper squeeze it from the sides), and
     a place table 1.4 m to the left (+y) of the box line with a coloured target rectangle.
     Heights (robot, base at the origin, home arms; computed from the model):
       highest robot point  = top of the Velodyne puck (visual geom velodyne_puck):
                              1.449 m at pelvis_z = 0, 1.249 at -0.20, 1.199 at -0.25, 1.149 at -0.30
       highest COLLIDING point = top of head_collision (capsule): 1.428 m at pelvis_z = 0, 1.178 at
                              -0.25 (before the robot model replaced head_box by this capsule it was
                              1.373 / 1.123)
       arms in the home posture: highest point 1.207 m at pelvis_z = 0 (shoulder), 0.957 at -0.25
       passage_bar_geom bottom: z 1.30  => 0.149 m below the robot top at nominal height
                              (head_collision 0.128 m into the bar: the robot is stopped by it);
                              passes with pelvis_z <= -0.15 (visual top) / -0.13 (colliding top);
                              at -0.20 the top clears the bar by 0.051 m, at -0.25 by 0.101 m
                              (verified driving through at 0.5 m/s: blocked at pelvis_z 0 and
                              -0.10, no contact at -0.20 and -0.25).  Keep the arms at home (or
                              lower) under the bar.
     Movable elements (top-level bodies; code may set model.body_pos, world frame, metres):
       passage     frame on the floor at the middle of the opening.  Default (2.5, 0, 0).  Two posts
                   (0.1 x 0.1 m, inner faces at y = +-0.80) and a crossbar passage_bar_geom
                   (x 0.1 m deep, spans y +-0.90, z 1.30..1.38; site passage_bar_bottom at the bar's
                   bottom centre).  Range: x 2.3..2.6, y -0.05..0.05 (keep z 0).
       box_table   frame at the centre of the table-top surface.  Default (4.35, 0, 0.80); top
                   0.6 (x) x 0.8 (y) m, front edge at x = box_table.x - 0.30.  Range: x 4.3..4.5,
                   y -0.1..0.1; keep z 0.80.
       box         FREE body (joint box_free), frame at the box centre.  geom box_geom:
                   0.25 (x) x 0.40 (y) x 0.25 (z) m, 2.0 kg, friction 1.0, condim 4.  Default
                   (4.20, 0, 0.926) (1 mm above the table top; it settles to 0.925).  Because it has
                   a free joint, move it through qpos of box_free (d->qpos, or m->qpos0 before
                   mj_resetData), not only body_pos.  Range: x = box_table.x - 0.15 .. - 0.17
                   (box centre 0.13..0.15 m behind the table's front edge; farther back, the
                   forearms beside the box reach over the table top and hit it),
                   y = box_table.y +- 0.05, z = box_table.z + 0.126.  Grasp faces: y = box.y +- 0.20.
       place_area  the place table; frame at the centre of the target rectangle ON the table top.
                   Default (3.30, 1.40, 0.80); top 0.8 (x) x 0.6 (y) m, its robot-facing (-y)
                   edge at y = place_area.y - 0.15 (like the box on box_table); geom
                   place_area_marker = green visual rectangle 0.46 (x) x 0.28 (y) m, the footprint of
                   the box carried by a robot facing +y is 0.40 (x) x 0.25 (y).
                   Range: x 3.2..3.5, y 1.3..1.5 (1.3..1.5 m to the side of the box table line);
                   keep z 0.80.  Closer to the passage than x 3.2 the left arm hits the left post
                   while the robot places facing +y.
     Verified scripted run (scratch, PD + gravity compensation with robot.yaml gains, ~18 s, at the
     defaults and at the corners of the ranges; 0 unexpected robot-world contacts): squat to
     pelvis_z -0.25, drive to base x = box.x - 0.85 (arms at home: they reach x + 0.62), stand up,
     spread the arms (left_ee at (box.x, box.y + 0.30, box.z + 0.08), right_ee at (box.x,
     box.y - 0.2525, box.z + 0.08) with the tool axis (0.87, 0, 0.5)), drive 0.2 m forward, squeeze
     (targets 8 mm inside the faces), lift pelvis_z to +0.06 (box rises 6.8 cm, no slip), back off
     0.3 m, yaw +90 deg, drive to base (place_area.x, place_area.y - 0.65), lower pelvis_z to 0,
     open, back off.  The box ends within 2 cm of the rectangle centre, flat on the table.
     Grasp about 8-10 cm above the box centre: at the box centre height the right wrist (arm2_6)
     and the left forearm (arm1_5) hang below the table top.  The base is a velocity servo, so an
     unbalanced squeeze makes it creep: the whole-body controller holds the base position.
     The TPO mission (missions/src/tpo_locomotion_box.cc) raises the hands a further 0.16 m
     after the lift (the forearms then clear the place table) and aims the carried box 4 cm past
     the rectangle's centre (its near face then stays well inside the table edge). -->
<mujoco model="tpo_locomotion_box">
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
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="2.5 0 6" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="false" pos="0.5 -3.5 3.5" dir="0.4 0.6 -0.6" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false" attenuation="1 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <!-- low passage: frame on the floor at the middle of the opening -->
    <body name="passage" pos="2.5 0 0">
      <geom name="passage_post_left" type="box" size="0.05 0.05 0.69" pos="0 0.85 0.69" material="passage"/>
      <geom name="passage_post_right" type="box" size="0.05 0.05 0.69" pos="0 -0.85 0.69" material="passage"/>
      <geom name="passage_bar_geom" type="box" size="0.05 0.90 0.04" pos="0 0 1.34" material="passage_bar"/>
      <site name="passage_bar_bottom" pos="0 0 1.30" size="0.01" rgba="1 1 1 0.6" group="3"/>
    </body>
    <!-- pick table: frame at the centre of the table-top surface -->
    <body name="box_table" pos="4.35 0 0.80">
      <geom name="box_table_top" type="box" size="0.3 0.4 0.02" pos="0 0 -0.02" material="wood" friction="0.8 0.005 0.0001"/>
      <geom name="box_table_leg_0" type="box" size="0.025 0.025 0.38" pos="0.25 0.35 -0.42" material="table_leg"/>
      <geom name="box_table_leg_1" type="box" size="0.025 0.025 0.38" pos="0.25 -0.35 -0.42" material="table_leg"/>
      <geom name="box_table_leg_2" type="box" size="0.025 0.025 0.38" pos="-0.25 0.35 -0.42" material="table_leg"/>
      <geom name="box_table_leg_3" type="box" size="0.025 0.025 0.38" pos="-0.25 -0.35 -0.42" material="table_leg"/>
    </body>
    <!-- the box: free body, frame at its centre; grasped on its +-y faces -->
    <body name="box" pos="4.20 0 0.926">
      <freejoint name="box_free"/>
      <geom name="box_geom" type="box" size="0.125 0.2 0.125" mass="2.0" material="cardboard" friction="1.0 0.02 0.0001" condim="4"/>
      <site name="box_site" pos="0 0 0" size="0.01" rgba="1 1 1 0.6" group="3"/>
    </body>
    <!-- place table: frame at the centre of the target rectangle, on the table top; the rectangle
         sits 0.15 m behind the robot-facing (-y) edge of the table, like the box on box_table -->
    <body name="place_area" pos="3.30 1.40 0.80">
      <geom name="place_table_top" type="box" size="0.4 0.3 0.02" pos="0 0.15 -0.02" material="wood" friction="0.8 0.005 0.0001"/>
      <geom name="place_area_marker" type="box" size="0.23 0.14 0.0005" pos="0 0 0.0005" material="place_marker" contype="0" conaffinity="0" group="1" mass="0"/>
      <geom name="place_table_leg_0" type="box" size="0.025 0.025 0.38" pos="0.35 0.40 -0.42" material="table_leg"/>
      <geom name="place_table_leg_1" type="box" size="0.025 0.025 0.38" pos="0.35 -0.10 -0.42" material="table_leg"/>
      <geom name="place_table_leg_2" type="box" size="0.025 0.025 0.38" pos="-0.35 0.40 -0.42" material="table_leg"/>
      <geom name="place_table_leg_3" type="box" size="0.025 0.025 0.38" pos="-0.35 -0.10 -0.42" material="table_leg"/>
      <site name="place_area_site" pos="0 0 0" size="0.01" rgba="1 1 1 0.6" group="3"/>
    </body>
    <camera name="scene_camera" pos="2.1 -2.5 4.2" xyaxes="0.99771 -0.067641 0 0.052271 0.771 0.63469" fovy="55"/>
  </worldbody>
</mujoco>
