<!-- Marionette world: the assistive table with a wooden block and a container (thesis 8.3,
     pick-and-place). The mission places both from its seed; these are rest poses. -->
<mujoco model="assist_block">
  <include file="assistive_table.xml"/>
  <asset>
    <material name="block_wood" rgba="0.78 0.58 0.34 1" specular="0.15" shininess="0.2"/>
    <material name="container_mat" rgba="0.25 0.45 0.75 1" specular="0.2" shininess="0.3"/>
  </asset>
  <worldbody>
    <!-- 5 x 5 x 8 cm beech block, 0.13 kg -->
    <body name="block" pos="-0.15 0.05 0.7905">
      <freejoint name="block_free"/>
      <geom name="block" type="box" size="0.025 0.025 0.04" mass="0.13" material="block_wood" condim="4" friction="0.9 0.01 0.001"/>
    </body>
    <!-- open container, 18 x 18 cm inside, 7 cm high, 0.25 kg -->
    <body name="container" pos="-0.2 -0.15 0.75">
      <freejoint name="container_free"/>
      <geom name="container_floor" type="box" size="0.095 0.095 0.004" pos="0 0 0.004" mass="0.1" material="container_mat"/>
      <geom name="container_wall_px" type="box" size="0.004 0.095 0.035" pos="0.091 0 0.039" mass="0.0375" material="container_mat"/>
      <geom name="container_wall_nx" type="box" size="0.004 0.095 0.035" pos="-0.091 0 0.039" mass="0.0375" material="container_mat"/>
      <geom name="container_wall_py" type="box" size="0.087 0.004 0.035" pos="0 0.091 0.039" mass="0.0375" material="container_mat"/>
      <geom name="container_wall_ny" type="box" size="0.087 0.004 0.035" pos="0 -0.091 0.039" mass="0.0375" material="container_mat"/>
    </body>
  </worldbody>
</mujoco>
