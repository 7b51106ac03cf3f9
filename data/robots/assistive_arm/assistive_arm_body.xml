<!-- Marionette assistive arm: kinematic tree (root body arm_base, fixed, no joint).
     Include INSIDE a fixed world body that places the arm; the defaults, assets, actuators
     and sensors are in assistive_arm.xml, which the world includes at the top level. -->
<mujoco model="assistive_arm_body">
    <body name="arm_base" childclass="aarm">
      <inertial pos="0 0 0.04" mass="1.3" diaginertia="0.004 0.004 0.004"/>
      <geom name="arm_base" class="aarm_col" type="cylinder" size="0.075 0.045" pos="0 0 0.045" material="aa_dark"/>
      <geom name="arm_base_plate" class="aarm_visual" type="cylinder" size="0.09 0.005" pos="0 0 0.005" material="aa_grey"/>
      <body name="shoulder_link" pos="0 0 0.1">
        <joint name="shoulder_yaw" type="hinge" axis="0 0 1" range="-2.967 2.967" armature="0.15" damping="1"/>
        <inertial pos="0 0 0.05" mass="1.8" diaginertia="0.00312 0.00312 0.00324"/>
        <geom name="shoulder_yaw_ring" class="aarm_visual" type="cylinder" size="0.064 0.008" pos="0 0 0.008" material="aa_orange"/>
        <geom name="shoulder_link" class="aarm_col" type="capsule" size="0.06" fromto="0 0 0.02 0 0 0.07" material="aa_white"/>
        <body name="upper_arm_link" pos="0 0 0.1">
          <joint name="shoulder_pitch" type="hinge" axis="0 1 0" range="-2.2 2.2" armature="0.15" damping="1"/>
          <inertial pos="0 0 0.21" mass="2.6" diaginertia="0.039845 0.039845 0.00325"/>
          <geom name="shoulder_pitch_housing" class="aarm_col" type="cylinder" size="0.062 0.06" quat="0.7071067812 0.7071067812 0 0" material="aa_grey"/>
          <geom name="shoulder_pitch_cap" class="aarm_visual" type="cylinder" size="0.05 0.066" quat="0.7071067812 0.7071067812 0 0" material="aa_orange"/>
          <geom name="upper_arm_link" class="aarm_col" type="capsule" size="0.05" fromto="0 0 0.065 0 0 0.395" material="aa_white"/>
          <body name="forearm_link" pos="0 0 0.42">
            <joint name="elbow" type="hinge" axis="0 1 0" range="-2.6 2.6" armature="0.08" damping="1"/>
            <inertial pos="0 0 0.1" mass="1.6" diaginertia="0.0061433 0.0061433 0.00162"/>
            <geom name="elbow_housing" class="aarm_col" type="cylinder" size="0.057 0.055" quat="0.7071067812 0.7071067812 0 0" material="aa_grey"/>
            <geom name="elbow_cap" class="aarm_visual" type="cylinder" size="0.045 0.061" quat="0.7071067812 0.7071067812 0 0" material="aa_orange"/>
            <geom name="forearm_link" class="aarm_col" type="capsule" size="0.045" fromto="0 0 0.06 0 0 0.1775" material="aa_white"/>
            <body name="wrist_1_link" pos="0 0 0.2">
              <joint name="wrist_1" type="hinge" axis="0 0 1" range="-2.967 2.967" armature="0.03" damping="1"/>
              <inertial pos="0 0 0.08" mass="1.1" diaginertia="0.0027867 0.0027867 0.00088"/>
              <geom name="wrist_1_ring" class="aarm_visual" type="cylinder" size="0.044 0.008" pos="0 0 0.008" material="aa_orange"/>
              <geom name="wrist_1_link" class="aarm_col" type="capsule" size="0.04" fromto="0 0 0.02 0 0 0.14" material="aa_grey"/>
              <body name="wrist_2_link" pos="0 0 0.16">
                <joint name="wrist_2" type="hinge" axis="0 1 0" range="-2.2 2.2" armature="0.03" damping="1"/>
                <inertial pos="0 0 0.02" mass="0.7" diaginertia="0.000346 0.000346 0.0005054"/>
                <geom name="wrist_2_housing" class="aarm_col" type="cylinder" size="0.05 0.048" quat="0.7071067812 0.7071067812 0 0" material="aa_grey"/>
                <geom name="wrist_2_cap" class="aarm_visual" type="cylinder" size="0.038 0.054" quat="0.7071067812 0.7071067812 0 0" material="aa_orange"/>
                <body name="wrist_3_link" pos="0 0 0.04">
                  <joint name="wrist_3" type="hinge" axis="0 0 1" range="-2.967 2.967" armature="0.02" damping="1"/>
                  <inertial pos="0 0 0.01" mass="0.35" diaginertia="0.0001189 0.0001189 0.0002144"/>
                  <geom name="wrist_3_ring" class="aarm_visual" type="cylinder" size="0.039 0.008" pos="0 0 0.008" material="aa_orange"/>
                  <geom name="wrist_3_flange" class="aarm_visual" type="cylinder" size="0.04 0.01" pos="0 0 0.01" material="aa_grey"/>
                  <!-- DAGANA-like 1-DoF beak gripper. Frame: +z tool axis, +x opening direction
                       (bottom jaw -> top jaw), +y hinge axis of the top jaw. dagana_jaw = 0 closed, 1.0 open. -->
                  <body name="dagana_base" pos="0 0 0.02">
                    <inertial pos="-0.01 0 0.05" mass="0.9" diaginertia="0.0016 0.0018 0.0009"/>
                    <geom name="dagana_housing" class="aarm_col" type="cylinder" size="0.045 0.03" pos="0 0 0.03" material="aa_dark"/>
                    <geom name="dagana_motor" class="aarm_visual" type="box" size="0.022 0.03 0.035" pos="0.04 0 0.03" material="aa_orange"/>
                    <geom name="dagana_ring" class="aarm_visual" type="cylinder" size="0.047 0.006" pos="0 0 0.008" material="aa_orange"/>
                    <geom name="dagana_bottom_jaw" class="aarm_jaw" type="box" size="0.007 0.0225 0.06" pos="-0.007 0 0.12" material="aa_grey"/>
                    <geom name="dagana_bottom_root" class="aarm_col" type="box" size="0.012 0.0225 0.012" pos="-0.012 0 0.06" material="aa_dark"/>
                    <site name="right_ee" pos="0.025 0 0.12" size="0.008" rgba="0 1 0 0.5" group="3"/>
                    <site name="right_tip" pos="0 0 0.18" size="0.006" rgba="1 0 0 0.5" group="3"/>
                    <site name="right_ft_site" pos="0 0 0" size="0.006" rgba="0 0 1 0.5" group="3"/>
                    <body name="dagana_top_jaw" pos="0 0 0.06">
                      <inertial pos="0.007 0 0.06" mass="0.15" diaginertia="0.000205 0.000185 0.000028"/>
                      <joint name="dagana_jaw" type="hinge" axis="0 1 0" range="0 1.1" armature="0.01" damping="0.5"/>
                      <geom name="dagana_top_jaw" class="aarm_jaw" type="box" size="0.007 0.0225 0.0425" pos="0.007 0 0.0425" material="aa_orange"/>
                      <!-- the jaw's last 3.5 cm: a pad on a sprung pivot 7 mm behind its face, which lies
                           flat on what the jaws close on (the beak's jaws meet at an angle; a rigid jaw
                           touches a short object at its upper edge only, tilts it and squeezes it out) -->
                      <body name="dagana_top_pad" pos="0.007 0 0.1025">
                        <inertial pos="0 0 0" mass="0.03" diaginertia="0.000004 0.000004 0.000002"/>
                        <joint name="dagana_pad" type="hinge" axis="0 1 0" range="-0.6 0.2" stiffness="0.3" armature="0.0002" damping="0.01"/>
                        <geom name="dagana_top_pad" class="aarm_jaw" type="box" size="0.007 0.0225 0.0175" material="aa_orange"/>
                      </body>
                      <geom name="dagana_top_knuckle" class="aarm_visual" type="cylinder" size="0.014 0.0265" pos="0.006 0 0" quat="0.7071067812 0.7071067812 0 0" material="aa_dark"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
</mujoco>
