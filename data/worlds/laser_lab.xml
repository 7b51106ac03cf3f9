<!-- Marionette world: a laser-pointer lab for perception tests and datasets.  An RGB-D camera
     "rgbd" (D435-like: 42.5 deg vertical field of view, 1280x720) on a tripod at the origin,
     1.2 m high, looking along +x.  A whiteboard 1.0 m ahead (its face at x = 1.0), a wooden
     table, a dark fabric panel and a glossy black panel to the sides, a red mug and a small
     red LED as distractors (things a laser detector must not fire on).
     Movable (top-level bodies; code may set model.body_pos): whiteboard, table, fabric_panel,
     glossy_panel, red_mug, red_led. -->
<mujoco model="laser_lab">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.002"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="1024"/>
    <!-- exposed as an auto-exposure camera would: the whiteboard well below full scale -->
    <headlight ambient="0.27 0.27 0.27" diffuse="0.4 0.4 0.4" specular="0.1 0.1 0.1"/>
  </visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.55 0.55 0.52" rgb2="0.45 0.45 0.43" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8"/>
    <texture name="wood_tex" type="2d" builtin="gradient" rgb1="0.62 0.45 0.28" rgb2="0.45 0.3 0.18" width="128" height="128"/>
    <material name="wood" texture="wood_tex" rgba="0.65 0.48 0.3 1"/>
    <material name="whiteboard" rgba="0.93 0.93 0.92 1" specular="0.3" reflectance="0.05"/>
    <material name="fabric" rgba="0.18 0.2 0.28 1"/>
    <material name="glossy_black" rgba="0.05 0.05 0.06 1" specular="1" shininess="0.9" reflectance="0.3"/>
    <material name="red_plastic" rgba="0.8 0.08 0.06 1" specular="0.5"/>
    <material name="led" rgba="1 0.1 0.05 1" emission="1"/>
  </asset>
  <worldbody>
    <light pos="0.5 0 3" dir="0 0 -1" diffuse="0.5 0.5 0.5"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="floor_mat"/>
    <body name="tripod" pos="0 0 1.2">
      <geom name="tripod_head" type="box" size="0.02 0.045 0.015" rgba="0.1 0.1 0.1 1"/>
      <!-- optical axis along +x of the world: MuJoCo cameras look along -z -->
      <camera name="rgbd" pos="0.03 0 0" xyaxes="0 -1 0 0 0 1" fovy="42.5"/>
    </body>
    <body name="whiteboard" pos="1.01 0 1.1">
      <geom name="whiteboard_geom" type="box" size="0.01 0.6 0.45" material="whiteboard"/>
    </body>
    <body name="table" pos="0.8 0.9 0.0">
      <geom name="table_top" type="box" size="0.4 0.3 0.02" pos="0 0 0.74" material="wood"/>
    </body>
    <body name="fabric_panel" pos="1.3 -0.75 1.0">
      <geom name="fabric_geom" type="box" size="0.01 0.25 0.4" material="fabric"/>
    </body>
    <body name="glossy_panel" pos="1.6 0.9 1.1">
      <geom name="glossy_geom" type="box" size="0.3 0.01 0.3" material="glossy_black"/>
    </body>
    <body name="red_mug" pos="0.75 0.75 0.81">
      <geom name="red_mug_geom" type="cylinder" size="0.04 0.05" material="red_plastic"/>
    </body>
    <body name="red_led" pos="0.99 -0.45 1.45">
      <geom name="red_led_geom" type="sphere" size="0.004" material="led"/>
    </body>
  </worldbody>
</mujoco>
