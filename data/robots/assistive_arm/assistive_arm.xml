<!-- Marionette assistive 6-DoF torque-controlled arm with a DAGANA-like gripper (primitives only).
     2-DoF shoulder (yaw, pitch), elbow, 3-DoF roll-pitch-roll wrist (spherical: the wrist axes meet
     at the wrist_2 axis).  q = 0: arm stretched straight up (+z of arm_base).  Shoulder pitch axis
     0.20 m above the mount; shoulder -> gripper tip fully stretched = 0.42 + 0.20 + 0.16 + 0.04 +
     0.02 + 0.18 = 1.02 m.  Total mass 10.5 kg (incl. 1.3 kg base, 1.05 kg gripper); 4 kg payload
     class (mid-range; fully stretched horizontal the shoulder needs > 60 Nm with 4 kg).
     Two files, because MuJoCo 2.2 has no way to re-place an included body:
       assistive_arm.xml       (this file: defaults, assets, contact, actuators, sensors), included
                               at the top level of a world;
       assistive_arm_body.xml  (the arm_base body tree), included INSIDE a fixed world body that
                               places the arm, e.g.
         <include file="../robots/assistive_arm/assistive_arm.xml"/>
         <worldbody><body name="arm_mount" pos="..." quat="...">
             <include file="../robots/assistive_arm/assistive_arm_body.xml"/></body></worldbody>
     Collision bits: arm contype 2 conaffinity 1 (no self collision; collides with world objects). -->
<mujoco model="assistive_arm">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <default class="aarm">
      <joint damping="1" armature="0.05"/>
      <geom contype="0" conaffinity="0" group="1" condim="3" friction="1 0.005 0.0001"/>
      <site group="3"/>
      <motor ctrllimited="true"/>
      <default class="aarm_visual"><geom contype="0" conaffinity="0" group="1" mass="0"/></default>
      <default class="aarm_col"><geom contype="2" conaffinity="1" group="2"/></default>
      <default class="aarm_jaw">
        <geom contype="2" conaffinity="1" group="2" condim="4" friction="1.5 0.02 0.001"
              solref="0.004 1" solimp="0.95 0.99 0.001 0.5 2" priority="1" margin="0.0005"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="aa_dark" rgba="0.2 0.21 0.23 1" specular="0.4" shininess="0.4"/>
    <material name="aa_grey" rgba="0.45 0.46 0.48 1" specular="0.4" shininess="0.4"/>
    <material name="aa_white" rgba="0.9 0.91 0.92 1" specular="0.5" shininess="0.5"/>
    <material name="aa_orange" rgba="0.96 0.44 0.06 1" specular="0.3" shininess="0.3"/>
  </asset>

  <custom>
    <numeric name="vmax_shoulder_yaw" data="2"/>
    <numeric name="vmax_shoulder_pitch" data="2"/>
    <numeric name="vmax_elbow" data="2"/>
    <numeric name="vmax_wrist_1" data="2"/>
    <numeric name="vmax_wrist_2" data="2"/>
    <numeric name="vmax_wrist_3" data="2"/>
    <numeric name="vmax_dagana_jaw" data="3"/>
  </custom>

  <contact>
    <exclude body1="arm_base" body2="upper_arm_link"/>
    <exclude body1="forearm_link" body2="wrist_2_link"/>
    <exclude body1="wrist_1_link" body2="wrist_3_link"/>
    <exclude body1="wrist_2_link" body2="dagana_base"/>
    <exclude body1="wrist_3_link" body2="dagana_top_jaw"/>
  </contact>

  <actuator>
    <motor name="shoulder_yaw" joint="shoulder_yaw" ctrlrange="-60 60"/>
    <motor name="shoulder_pitch" joint="shoulder_pitch" ctrlrange="-60 60"/>
    <motor name="elbow" joint="elbow" ctrlrange="-30 30"/>
    <motor name="wrist_1" joint="wrist_1" ctrlrange="-10 10"/>
    <motor name="wrist_2" joint="wrist_2" ctrlrange="-10 10"/>
    <motor name="wrist_3" joint="wrist_3" ctrlrange="-10 10"/>
    <position name="dagana_jaw" joint="dagana_jaw" kp="50" ctrlrange="0 1.1" forcerange="-8 8"/>
  </actuator>

  <sensor>
    <force name="right_wrist_force" site="right_ft_site"/>
    <torque name="right_wrist_torque" site="right_ft_site"/>
  </sensor>
</mujoco>
