<!-- Marionette world: CENTAURO-like robot with a kinematically driven (mocap) plate that can be
     brought up under its hands: known, repeatable contacts for the contact-force estimation tests
     and demos.  The plate starts far below the floor; tests place it with mocap_pos. -->
<mujoco model="force_plate">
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
  </asset>
  <include file="../robots/centauro_like/centauro_like.xml"/>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 6" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="false" pos="-2 -3 3.5" dir="0.4 0.6 -0.6" diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false" attenuation="1 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat" condim="3"/>
    <body name="force_plate" mocap="true" pos="0.6 0 -2">
      <geom name="force_plate" type="box" size="0.07 0.6 0.02" material="wood" friction="0.8 0.01 0.001"/>
    </body>
    <camera name="scene_camera" pos="2.5 -2.1 1.65" xyaxes="0.666331 0.745656 0 -0.204752 0.18297 0.96156" fovy="45"/>
  </worldbody>
</mujoco>
