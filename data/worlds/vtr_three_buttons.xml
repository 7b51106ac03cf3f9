<!-- Marionette world: manipulability-aware shared locomanipulation, "reaching specific
     locations with the end-effector" [T 6.4.1].  CENTAURO-like robot at the origin facing +x;
     three push buttons on grey stands ahead and to the robot's left, at three heights, pressed
     from above with the LEFT end-effector (the ball hand, site left_ee).  Button 3 stands high
     enough that pressing it with the pelvis at its nominal height needs the arm at a VTR below
     the z threshold: reached well, it needs the pelvis raised (squat up, pelvis_z up to +0.1).
     Movable elements (top-level bodies; code may set model.body_pos, world frame, metres):
       stand_K   (K = 1, 2, 3) frame at the centre of the stand's top face; the stand is a
                 0.16 x 0.16 m pillar 1.6 m long hanging below the frame (a lower frame sinks it
                 into the floor: that is how its height is set).  Defaults and ranges the
                 missions draw from (x, y, top z):
                   stand_1 (1.10, 0.76, 0.80)  x 1.00..1.20  y 0.72..0.80  z 0.78..0.88
                   stand_2 (1.90, 0.76, 1.00)  x 1.80..2.00  y 0.72..0.80  z 0.95..1.05
                   stand_3 (2.70, 0.76, 1.25)  x 2.60..2.80  y 0.72..0.80  z 1.22..1.28
                 The stands stand in a row on the robot's left: the wheel footprint (+-0.43 m
                 along the base x, +-0.40 m along y; the legs have no collision geometry) passes
                 them when the base keeps at least 0.48 m to their right.
       button_K  on each stand (static child body button_K at the stand frame): grey base 9 x 9 x 3 cm, red cap (child body button_cap_K on
                 slide joint button_press_K, axis +z, range -0.01..0, stiffness 300 N/m,
                 springref +0.005: ~1.5 N pre-load, ~3.6 N presses it 7 mm), cap top 5 cm above
                 the stand top; touch sensor button_touch_K on site button_touch_site_K.
                 "Pressed": qpos(button_press_K) < -0.007.
     Cameras: scene_camera behind the robot's right, over the whole course. -->
<mujoco model="vtr_three_buttons">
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
    <material name="stand" rgba="0.55 0.57 0.6 1" specular="0.3" shininess="0.3"/>
    <material name="button_base" rgba="0.35 0.36 0.38 1" specular="0.4" shininess="0.5"/>
    <material name="button_red" rgba="0.9 0.08 0.06 1" specular="0.5" shininess="0.6"/>
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="1.5 0 6" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="false" pos="-1.4 -3 3.5" dir="0.4 0.6 -0.6" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false" attenuation="1 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <!-- button 1: frame at the centre of the stand's top face -->
    <body name="stand_1" pos="1.10 0.76 0.80">
      <geom name="stand_geom_1" type="box" size="0.08 0.08 0.8" pos="0 0 -0.8" material="stand"/>
      <body name="button_1">
        <geom name="button_base_geom_1" type="box" size="0.045 0.045 0.015" pos="0 0 0.015" material="button_base"/>
        <body name="button_cap_1" pos="0 0 0.03">
          <joint name="button_press_1" type="slide" axis="0 0 1" range="-0.01 0" stiffness="300" springref="0.005" damping="3" armature="0.001" solreflimit="0.004 1"/>
          <geom name="button_cap_geom_1" type="cylinder" size="0.035 0.01" pos="0 0 0.01" mass="0.05" material="button_red" friction="1 0.005 0.0001"/>
          <site name="button_touch_site_1" type="cylinder" size="0.037 0.006" pos="0 0 0.02" rgba="1 1 0 0.3" group="3"/>
        </body>
      </body>
    </body>
    <!-- button 2: frame at the centre of the stand's top face -->
    <body name="stand_2" pos="1.90 0.76 1.00">
      <geom name="stand_geom_2" type="box" size="0.08 0.08 0.8" pos="0 0 -0.8" material="stand"/>
      <body name="button_2">
        <geom name="button_base_geom_2" type="box" size="0.045 0.045 0.015" pos="0 0 0.015" material="button_base"/>
        <body name="button_cap_2" pos="0 0 0.03">
          <joint name="button_press_2" type="slide" axis="0 0 1" range="-0.01 0" stiffness="300" springref="0.005" damping="3" armature="0.001" solreflimit="0.004 1"/>
          <geom name="button_cap_geom_2" type="cylinder" size="0.035 0.01" pos="0 0 0.01" mass="0.05" material="button_red" friction="1 0.005 0.0001"/>
          <site name="button_touch_site_2" type="cylinder" size="0.037 0.006" pos="0 0 0.02" rgba="1 1 0 0.3" group="3"/>
        </body>
      </body>
    </body>
    <!-- button 3: frame at the centre of the stand's top face -->
    <body name="stand_3" pos="2.70 0.76 1.25">
      <geom name="stand_geom_3" type="box" size="0.08 0.08 0.8" pos="0 0 -0.8" material="stand"/>
      <body name="button_3">
        <geom name="button_base_geom_3" type="box" size="0.045 0.045 0.015" pos="0 0 0.015" material="button_base"/>
        <body name="button_cap_3" pos="0 0 0.03">
          <joint name="button_press_3" type="slide" axis="0 0 1" range="-0.01 0" stiffness="300" springref="0.005" damping="3" armature="0.001" solreflimit="0.004 1"/>
          <geom name="button_cap_geom_3" type="cylinder" size="0.035 0.01" pos="0 0 0.01" mass="0.05" material="button_red" friction="1 0.005 0.0001"/>
          <site name="button_touch_site_3" type="cylinder" size="0.037 0.006" pos="0 0 0.02" rgba="1 1 0 0.3" group="3"/>
        </body>
      </body>
    </body>
    <camera name="scene_camera" pos="-0.9 -2.3 2.7" xyaxes="0.78087 -0.62470 0 0.27693 0.34616 0.89637" fovy="55"/>
  </worldbody>
  <contact>
    <!-- the caps slide into their bases when pressed -->
    <exclude body1="button_1" body2="button_cap_1"/>
    <exclude body1="button_2" body2="button_cap_2"/>
    <exclude body1="button_3" body2="button_cap_3"/>
  </contact>
  <sensor>
    <touch name="button_touch_1" site="button_touch_site_1"/>
    <touch name="button_touch_2" site="button_touch_site_2"/>
    <touch name="button_touch_3" site="button_touch_site_3"/>
  </sensor>
</mujoco>
