<!-- Marionette world: TPO "single arm button reaching" [T 4.3.4].  CENTAURO-like robot at the
     origin facing +x; a table in front; a spring-loaded push button on the table, behind a low
     wall of bricks.  The right arm (DAGANA gripper, site right_tip) must lift the elbow over the
     bricks and bend the wrist down to press the button from above; base and pelvis stay put.
     Movable elements (top-level bodies; code may set model.body_pos, world frame, metres):
       table    body frame at the centre of the table-top surface, default (0.85, 0, 0.75), top
                0.76 x 1.2 m (front edge x = 0.47).  Keep it fixed (the front edge must stay
                >= 0.45 m ahead: the pelvis chassis spans x <= 0.29, z 0.64..0.81).
       bricks   the brick wall, one static body; frame at the centre of the wall's bottom face on
                the table top.  Default (0.62, -0.20, 0.75).  Geoms brick_geom_0..4: 22 x 10 x 6.5 cm
                bricks, long side along y, two courses (3 + 2, staggered): wall x 0.57..0.67,
                y -0.53..+0.13 (bottom course) / -0.42..+0.02 (top course), top at z 0.88 (13 cm
                above the table).  Keep it FIXED at the default: in the home posture the right
                wrist (arm2_6) is 5 cm from its front face; moved in y by +-0.04 or back by 0.02
                the simple joint-ordered paths below stop being collision-free.
       button   push button; body frame at the centre of the bottom face of its base, ON the table
                top.  Default (0.76, -0.20, 0.75).  Range: x 0.74..0.78, y -0.28..-0.20,
                z = table top (0.75).
                  button_base_geom  fixed grey base box 9 x 9 x 3 cm
                  button_cap        child body (frame 3 cm above the button frame) on slide joint
                                    button_press (axis +z, range -0.01..0: pressed by at most 1 cm),
                                    stiffness 300 N/m, springref +0.005 (the cap rests pre-loaded
                                    on the upper limit with ~1.0 N; ~4.0 N presses it the full
                                    1 cm), damping 3 N s/m
                  button_cap_geom   red cylinder r 0.035; cap top 5 cm above the table (z 0.80)
                  button_touch      touch sensor (N) on site button_touch_site covering the cap top
                "Pressed": qpos(button_press) < -0.007 (or button_touch above ~3 N).
     Reachability (scratch IK + collision checks, pelvis_z = 0, torso and base fixed, checked at the
     corners and centre of the button range): right_tip reaches the cap top (z 0.80) and 1.5 cm
     below it with the tool axis straight down, 1-3 cm clear of bricks and button base; the arm has
     the elbow lifted (j_arm2_2 ~ -2.3..-2.6: shoulder abducted, elbow above the shoulder, ~1.26 m)
     and the wrist bent down.  Moving the home-posture gripper straight at the cap (position-only,
     or keeping the home tool axis) runs the wrist into brick_geom_3 after ~15 % of the way; so
     does a straight joint-space interpolation home -> goal.  A collision-free joint path (1-2 cm
     clearance) is: j_arm2_2 first (lift the elbow), then j_arm2_4, then j_arm2_3, j_arm2_1, then
     the wrist j_arm2_5..7 (Blocking-Link style: elbow force first, then the wrist). -->
<mujoco model="tpo_button">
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
    <material name="brick" rgba="0.68 0.27 0.18 1" specular="0.05" shininess="0.1"/>
    <material name="brick_dark" rgba="0.58 0.22 0.15 1" specular="0.05" shininess="0.1"/>
    <material name="button_base" rgba="0.35 0.36 0.38 1" specular="0.4" shininess="0.5"/>
    <material name="button_red" rgba="0.9 0.08 0.06 1" specular="0.5" shininess="0.6"/>
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0.6 0 6" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="false" pos="-1.4 -3 3.5" dir="0.4 0.6 -0.6" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false" attenuation="1 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <!-- body frame at the centre of the table-top surface (z = 0.75) -->
    <body name="table" pos="0.85 0 0.75">
      <geom name="table_top" type="box" size="0.38 0.6 0.02" pos="0 0 -0.02" material="wood" friction="0.8 0.005 0.0001"/>
      <geom name="table_leg_0" type="box" size="0.025 0.025 0.355" pos="0.33 0.55 -0.395" material="table_leg"/>
      <geom name="table_leg_1" type="box" size="0.025 0.025 0.355" pos="0.33 -0.55 -0.395" material="table_leg"/>
      <geom name="table_leg_2" type="box" size="0.025 0.025 0.355" pos="-0.33 0.55 -0.395" material="table_leg"/>
      <geom name="table_leg_3" type="box" size="0.025 0.025 0.355" pos="-0.33 -0.55 -0.395" material="table_leg"/>
    </body>
    <!-- brick wall: frame at the centre of the wall's bottom face, on the table top -->
    <body name="bricks" pos="0.62 -0.20 0.75">
      <geom name="brick_geom_0" type="box" size="0.05 0.11 0.0325" pos="0 -0.222 0.0325" material="brick"/>
      <geom name="brick_geom_1" type="box" size="0.05 0.11 0.0325" pos="0 0 0.0325" material="brick_dark"/>
      <geom name="brick_geom_2" type="box" size="0.05 0.11 0.0325" pos="0 0.222 0.0325" material="brick"/>
      <geom name="brick_geom_3" type="box" size="0.05 0.11 0.0325" pos="0 -0.111 0.0975" material="brick"/>
      <geom name="brick_geom_4" type="box" size="0.05 0.11 0.0325" pos="0 0.111 0.0975" material="brick_dark"/>
    </body>
    <!-- push button: frame at the centre of the base's bottom face, on the table top -->
    <body name="button" pos="0.76 -0.20 0.75">
      <geom name="button_base_geom" type="box" size="0.045 0.045 0.015" pos="0 0 0.015" material="button_base"/>
      <body name="button_cap" pos="0 0 0.03">
        <joint name="button_press" type="slide" axis="0 0 1" range="-0.01 0" stiffness="300" springref="0.005" damping="3" armature="0.001" solreflimit="0.004 1"/>
        <geom name="button_cap_geom" type="cylinder" size="0.035 0.01" pos="0 0 0.01" mass="0.05" material="button_red" friction="1 0.005 0.0001"/>
        <site name="button_touch_site" type="cylinder" size="0.037 0.006" pos="0 0 0.02" rgba="1 1 0 0.3" group="3"/>
      </body>
    </body>
    <camera name="scene_camera" pos="1.9 -1.5 1.75" xyaxes="0.71984 0.69414 0 -0.29152 0.30231 0.90754" fovy="45"/>
  </worldbody>
  <contact>
    <!-- the cap slides into its base when pressed -->
    <exclude body1="button" body2="button_cap"/>
  </contact>
  <sensor>
    <touch name="button_touch" site="button_touch_site"/>
  </sensor>
</mujoco>
