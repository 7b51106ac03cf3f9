<!-- Marionette world: the assistive table with a soft ball and a small paper cup (thesis 8.3.3,
     pick-and-place: the precise one). The mission places both from its seed; these are rest poses. -->
<mujoco model="assist_ball">
  <include file="assistive_table.xml"/>
  <!-- the soft friction of MuJoCo's contacts lets a held ball creep out of the jaws' V in seconds;
       noslip iterations remove that creep -->
  <option noslip_iterations="5"/>
  <asset>
    <material name="ball_mat" rgba="0.95 0.75 0.1 1" specular="0.1" shininess="0.1"/>
    <material name="cup_mat" rgba="0.85 0.85 0.8 1" specular="0.1" shininess="0.2"/>
  </asset>
  <worldbody>
    <!-- 6 cm foam ball, 25 g -->
    <body name="ball" pos="-0.15 0.05 0.78">
      <freejoint name="ball_free"/>
      <!-- foam: grippy (rolling friction, condim 6). Its own contact parameters (priority over the
           jaws and the table) are firm: a soft one sinks 1.6 cm into the table under the closing
           jaws, which squeeze it to their tips (MuJoCo's point contacts cannot give a foam ball's
           grip by deforming around the jaws). -->
      <geom name="ball" type="sphere" size="0.03" mass="0.025" material="ball_mat" condim="6" friction="1.5 0.05 0.02"
            solref="0.003 1" solimp="0.95 0.99 0.001" priority="2"/>
    </body>
    <!-- paper cup: 9 cm inner diameter, 9 cm high, 60 g -->
    <body name="cup" pos="-0.2 -0.15 0.75">
      <freejoint name="cup_free"/>
      <!-- the floor collides as a square inside the round one: a sphere on a thin cylinder (MuJoCo's
           general convex collider) jitters, and the ball in the cup never comes to rest -->
      <geom name="cup_floor" type="box" size="0.037 0.037 0.002" pos="0 0 0.002" mass="0.012" group="3" material="cup_mat"/>
      <geom name="cup_floor_look" type="cylinder" size="0.053 0.002" pos="0 0 0.002" mass="0" contype="0" conaffinity="0" material="cup_mat"/>
      <geom name="cup_wall_0" type="box" size="0.0040 0.0142 0.0450" pos="0.0490 0.0000 0.0490" quat="1.000000 0 0 0.000000" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_1" type="box" size="0.0040 0.0142 0.0450" pos="0.0424 0.0245 0.0490" quat="0.965926 0 0 0.258819" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_2" type="box" size="0.0040 0.0142 0.0450" pos="0.0245 0.0424 0.0490" quat="0.866025 0 0 0.500000" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_3" type="box" size="0.0040 0.0142 0.0450" pos="0.0000 0.0490 0.0490" quat="0.707107 0 0 0.707107" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_4" type="box" size="0.0040 0.0142 0.0450" pos="-0.0245 0.0424 0.0490" quat="0.500000 0 0 0.866025" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_5" type="box" size="0.0040 0.0142 0.0450" pos="-0.0424 0.0245 0.0490" quat="0.258819 0 0 0.965926" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_6" type="box" size="0.0040 0.0142 0.0450" pos="-0.0490 0.0000 0.0490" quat="0.000000 0 0 1.000000" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_7" type="box" size="0.0040 0.0142 0.0450" pos="-0.0424 -0.0245 0.0490" quat="-0.258819 0 0 0.965926" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_8" type="box" size="0.0040 0.0142 0.0450" pos="-0.0245 -0.0424 0.0490" quat="-0.500000 0 0 0.866025" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_9" type="box" size="0.0040 0.0142 0.0450" pos="-0.0000 -0.0490 0.0490" quat="-0.707107 0 0 0.707107" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_10" type="box" size="0.0040 0.0142 0.0450" pos="0.0245 -0.0424 0.0490" quat="-0.866025 0 0 0.500000" mass="0.004" material="cup_mat"/>
      <geom name="cup_wall_11" type="box" size="0.0040 0.0142 0.0450" pos="0.0424 -0.0245 0.0490" quat="-0.965926 0 0 0.258819" mass="0.004" material="cup_mat"/>
    </body>
  </worldbody>
</mujoco>
