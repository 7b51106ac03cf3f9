<!-- Marionette world: the assistive table with a baguette on a cutting board (thesis 8.3.1: the
     robot holds the bread while the user cuts it with their healthy arm). The mission places the
     bread from its seed; these are rest poses. -->
<mujoco model="assist_bread">
  <include file="assistive_table.xml"/>
  <asset>
    <material name="crust" rgba="0.78 0.52 0.24 1" specular="0.05" shininess="0.1"/>
    <material name="board" rgba="0.55 0.38 0.22 1" specular="0.1" shininess="0.2"/>
  </asset>
  <worldbody>
    <!-- cutting board, 40 x 22 cm, 1.5 cm thick, lying on the table -->
    <body name="cutting_board" pos="-0.12 -0.22 0.75">
      <freejoint name="board_free"/>
      <geom name="cutting_board" type="box" size="0.2 0.11 0.0075" pos="0 0 0.0075" mass="0.8" material="board" friction="0.9 0.01 0.001"/>
    </body>
    <!-- baguette: 32 cm long, 6 cm wide, 5.5 cm high, 0.15 kg -->
    <body name="bread" pos="-0.12 -0.22 0.7925">
      <freejoint name="bread_free"/>
      <geom name="bread" type="box" size="0.16 0.03 0.0275" mass="0.15" material="crust" condim="4" friction="1.0 0.02 0.002"/>
    </body>
  </worldbody>
</mujoco>
