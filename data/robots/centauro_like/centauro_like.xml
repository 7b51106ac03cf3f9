<!-- Marionette CENTAURO-like robot (primitives only).  Generated from the numbers of the
     reference CENTAURO URDF (joint origins / axes / limits / inertials of torso, arms, head);
     base and legs are a kinematic stand-in.  Include it from a world file:
       <include file="../robots/centauro_like/centauro_like.xml"/>
     Collision bits: world objects use the MuJoCo default contype=conaffinity=1.
       robot body (pelvis/torso/head) contype 2 conaffinity 13, left arm 4/9, right arm 8/5,
       legs/wheels and decorations 0/0.  => no contact inside one group, arms collide with
       world objects, with the other arm and with the body; legs never touch anything.
     Nominal pelvis height (pelvis_z = 0): 0.71885 m above the floor (SRDF "home" leg pose). -->
<mujoco model="centauro_like">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <default class="centauro">
      <joint damping="1" armature="0.05" solreflimit="0.004 1"/>
      <geom contype="0" conaffinity="0" group="1" condim="3" friction="1 0.005 0.0001"/>
      <site group="3"/>
      <motor ctrllimited="true"/>
      <default class="centauro_visual"><geom contype="0" conaffinity="0" group="1" mass="0"/></default>
      <!-- margin = gap: MuJoCo reports pairs closer than 15 cm (for self-collision avoidance)
           without any contact force until they really touch. -->
      <default class="centauro_body"><geom contype="2" conaffinity="13" group="2" margin="0.15" gap="0.15"/></default>
      <default class="centauro_left"><geom contype="4" conaffinity="9" group="2" margin="0.15" gap="0.15"/></default>
      <default class="centauro_right"><geom contype="8" conaffinity="5" group="2" margin="0.15" gap="0.15"/></default>
      <!-- Proximity shells of the gripper jaws: capsules just inside each jaw box that give the
           jaws' distances to collision avoidance (the jaws themselves have no margin, for their
           soft grasp contacts). gap > margin: a shell pushes only beyond 1 cm of penetration,
           which the jaw's own contact never allows, so grasps feel only the jaws. -->
      <default class="centauro_jaw_shell"><geom type="capsule" contype="8" conaffinity="5" group="3" margin="0.15" gap="0.16" size="0.005" rgba="0 0 0 0"/></default>
      <default class="centauro_jaw">
        <geom contype="8" conaffinity="5" group="2" condim="4" friction="1.5 0.02 0.001"
              solref="0.004 1" solimp="0.95 0.99 0.001 0.5 2" priority="1" margin="0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="cl_dark" rgba="0.17 0.17 0.19 1" specular="0.4" shininess="0.4"/>
    <material name="cl_grey" rgba="0.42 0.43 0.45 1" specular="0.4" shininess="0.4"/>
    <material name="cl_light" rgba="0.75 0.76 0.78 1" specular="0.5" shininess="0.5"/>
    <material name="cl_orange" rgba="0.96 0.44 0.06 1" specular="0.3" shininess="0.3"/>
    <material name="cl_white" rgba="0.93 0.93 0.93 1" specular="0.3" shininess="0.3"/>
    <material name="cl_rubber" rgba="0.06 0.06 0.06 1" specular="0.1" shininess="0.1"/>
    <material name="cl_lens" rgba="0.05 0.05 0.25 1" specular="0.9" shininess="0.9"/>
  </asset>

  <!-- Joint velocity limits (rad/s or m/s), looked up as numeric "vmax_<joint>". -->
  <custom>
    <numeric name="vmax_base_x" data="1.5"/>
    <numeric name="vmax_base_y" data="1.5"/>
    <numeric name="vmax_base_yaw" data="1.5"/>
    <numeric name="vmax_pelvis_z" data="0.3"/>
    <numeric name="vmax_torso_yaw" data="5.7"/>
    <numeric name="vmax_j_arm1_1" data="3.86"/>
    <numeric name="vmax_j_arm1_2" data="3.86"/>
    <numeric name="vmax_j_arm1_3" data="6.06"/>
    <numeric name="vmax_j_arm1_4" data="6.06"/>
    <numeric name="vmax_j_arm1_5" data="11.72"/>
    <numeric name="vmax_j_arm1_6" data="11.72"/>
    <numeric name="vmax_j_arm1_7" data="20.35"/>
    <numeric name="vmax_j_arm2_1" data="3.86"/>
    <numeric name="vmax_j_arm2_2" data="3.86"/>
    <numeric name="vmax_j_arm2_3" data="6.06"/>
    <numeric name="vmax_j_arm2_4" data="6.06"/>
    <numeric name="vmax_j_arm2_5" data="11.72"/>
    <numeric name="vmax_j_arm2_6" data="11.72"/>
    <numeric name="vmax_j_arm2_7" data="20.35"/>
    <numeric name="vmax_head_pitch" data="5.7"/>
    <numeric name="vmax_dagana_jaw" data="3"/>
  </custom>

  <worldbody>
    <body name="base_link" childclass="centauro">
      <!-- Planar base: slides along the WORLD x / y axes (applied before the yaw), then yaw. -->
      <joint name="base_x" type="slide" axis="1 0 0" pos="0 0 0" armature="0" damping="0"/>
      <joint name="base_y" type="slide" axis="0 1 0" pos="0 0 0" armature="0" damping="0"/>
      <joint name="base_yaw" type="hinge" axis="0 0 1" pos="0 0 0" armature="0" damping="0"/>
      <inertial pos="0 0 0.3" mass="40" diaginertia="2.5 2.5 3.3"/>
      <site name="base_site" pos="0 0 0" size="0.01"/>
      <!-- leg 1 (lower part, fixed to the base) -->
      <geom name="shin_1" class="centauro_visual" type="capsule" size="0.042" fromto="0.3494214287 0.3497726202 0.24 0.3494214287 0.3497726202 0.6663184834" material="cl_dark"/>
      <geom name="shin_cover_1" class="centauro_visual" type="cylinder" size="0.046 0.05" pos="0.3494214287 0.3497726202 0.33" material="cl_white"/>
      <geom name="ankle_1" class="centauro_visual" type="capsule" size="0.055" fromto="0.3494214287 0.3497726202 0.17 0.3494214287 0.3497726202 0.25" material="cl_grey"/>
      <geom name="wheel_1" class="centauro_visual" type="cylinder" size="0.078 0.05" pos="0.3494214287 0.3497726202 0.078" quat="0.7071067812 0.7071067812 0 0" material="cl_rubber"/>
      <geom name="wheel_hub_1" class="centauro_visual" type="cylinder" size="0.04 0.052" pos="0.3494214287 0.3497726202 0.078" quat="0.7071067812 0.7071067812 0 0" material="cl_orange"/>
      <!-- leg 2 (lower part, fixed to the base) -->
      <geom name="shin_2" class="centauro_visual" type="capsule" size="0.042" fromto="0.3494214287 -0.3497726203 0.24 0.3494214287 -0.3497726203 0.6663184834" material="cl_dark"/>
      <geom name="shin_cover_2" class="centauro_visual" type="cylinder" size="0.046 0.05" pos="0.3494214287 -0.3497726203 0.33" material="cl_white"/>
      <geom name="ankle_2" class="centauro_visual" type="capsule" size="0.055" fromto="0.3494214287 -0.3497726203 0.17 0.3494214287 -0.3497726203 0.25" material="cl_grey"/>
      <geom name="wheel_2" class="centauro_visual" type="cylinder" size="0.078 0.05" pos="0.3494214287 -0.3497726203 0.078" quat="0.7071067812 0.7071067812 0 0" material="cl_rubber"/>
      <geom name="wheel_hub_2" class="centauro_visual" type="cylinder" size="0.04 0.052" pos="0.3494214287 -0.3497726203 0.078" quat="0.7071067812 0.7071067812 0 0" material="cl_orange"/>
      <!-- leg 3 (lower part, fixed to the base) -->
      <geom name="shin_3" class="centauro_visual" type="capsule" size="0.042" fromto="-0.3494216029 0.3497727815 0.24 -0.3494216029 0.3497727815 0.6663184834" material="cl_dark"/>
      <geom name="shin_cover_3" class="centauro_visual" type="cylinder" size="0.046 0.05" pos="-0.3494216029 0.3497727815 0.33" material="cl_white"/>
      <geom name="ankle_3" class="centauro_visual" type="capsule" size="0.055" fromto="-0.3494216029 0.3497727815 0.17 -0.3494216029 0.3497727815 0.25" material="cl_grey"/>
      <geom name="wheel_3" class="centauro_visual" type="cylinder" size="0.078 0.05" pos="-0.3494216029 0.3497727815 0.078" quat="0.7071067812 0.7071067812 0 0" material="cl_rubber"/>
      <geom name="wheel_hub_3" class="centauro_visual" type="cylinder" size="0.04 0.052" pos="-0.3494216029 0.3497727815 0.078" quat="0.7071067812 0.7071067812 0 0" material="cl_orange"/>
      <!-- leg 4 (lower part, fixed to the base) -->
      <geom name="shin_4" class="centauro_visual" type="capsule" size="0.042" fromto="-0.3494216029 -0.3497727815 0.24 -0.3494216029 -0.3497727815 0.6663184834" material="cl_dark"/>
      <geom name="shin_cover_4" class="centauro_visual" type="cylinder" size="0.046 0.05" pos="-0.3494216029 -0.3497727815 0.33" material="cl_white"/>
      <geom name="ankle_4" class="centauro_visual" type="capsule" size="0.055" fromto="-0.3494216029 -0.3497727815 0.17 -0.3494216029 -0.3497727815 0.25" material="cl_grey"/>
      <geom name="wheel_4" class="centauro_visual" type="cylinder" size="0.078 0.05" pos="-0.3494216029 -0.3497727815 0.078" quat="0.7071067812 0.7071067812 0 0" material="cl_rubber"/>
      <geom name="wheel_hub_4" class="centauro_visual" type="cylinder" size="0.04 0.052" pos="-0.3494216029 -0.3497727815 0.078" quat="0.7071067812 0.7071067812 0 0" material="cl_orange"/>

      <body name="pelvis" pos="0 0 0.71885">
        <!-- squat: pelvis_z = 0 is the nominal standing height 0.71885 m -->
        <joint name="pelvis_z" type="slide" axis="0 0 1" pos="0 0 0" range="-0.3 0.1" armature="1" damping="50"/>
        <inertial pos="-0.0016320207 0.0026534004 0.079167428" mass="26.584529" fullinertia="0.39195477 1.0000709 1.0679989 0.024781259 0.017108607 0.0052627106"/>
        <site name="pelvis_site" pos="0 0 0" size="0.01"/>
        <!-- Box-box contacts computed with a margin can report false deep penetrations (and
             apply wrong forces), so boxes collide without margin; two capsules inside the
             chassis carry the proximity margin for collision avoidance. -->
        <geom name="pelvis_chassis" class="centauro_body" type="box" size="0.29 0.17 0.075" pos="0 0 0.02" material="cl_dark" margin="0" gap="0"/>
        <geom name="pelvis_proximity_0" class="centauro_body" type="capsule" size="0.07 0.2" pos="0 0.09 0.02" quat="0.7071068 0 0.7071068 0" rgba="0 0 0 0" group="3"/>
        <geom name="pelvis_proximity_1" class="centauro_body" type="capsule" size="0.07 0.2" pos="0 -0.09 0.02" quat="0.7071068 0 0.7071068 0" rgba="0 0 0 0" group="3"/>
        <geom name="pelvis_top" class="centauro_visual" type="box" size="0.22 0.15 0.02" pos="-0.04 0 0.105" material="cl_grey"/>
        <geom name="pelvis_side_l" class="centauro_visual" type="box" size="0.2 0.004 0.05" pos="0 0.172 0.02" material="cl_orange"/>
        <geom name="pelvis_side_r" class="centauro_visual" type="box" size="0.2 0.004 0.05" pos="0 -0.172 0.02" material="cl_orange"/>
        <geom name="pelvis_front" class="centauro_visual" type="box" size="0.004 0.12 0.05" pos="0.292 0 0.02" material="cl_white"/>
        <geom name="pelvis_d435i" class="centauro_visual" type="box" size="0.0125 0.045 0.0125" pos="0.27187 0 0.0340997" quat="0.9657246887 0 0.2595685373 0" material="cl_lens"/>
        <!-- leg 1 (upper part, moves with the pelvis) -->
        <geom name="hip_yaw_motor_1" class="centauro_visual" type="cylinder" size="0.055 0.04" pos="0.25 0.125 -0.0866" material="cl_grey"/>
        <geom name="hip_pitch_motor_1" class="centauro_visual" type="cylinder" size="0.06" fromto="0.1313858088 0.2531242899 -0.1191 0.2129075897 0.1650663587 -0.1191" material="cl_orange"/>
        <geom name="thigh_1" class="centauro_visual" type="capsule" size="0.048" fromto="0.1721466993 0.2090953243 -0.1191 0.3494214287 0.3497726202 -0.2125315166" material="cl_dark"/>
        <geom name="knee_1" class="centauro_visual" type="cylinder" size="0.058 0.045" pos="0.3494214287 0.3497726202 -0.2125315166" material="cl_orange"/>
        <!-- leg 2 (upper part, moves with the pelvis) -->
        <geom name="hip_yaw_motor_2" class="centauro_visual" type="cylinder" size="0.055 0.04" pos="0.25 -0.125 -0.0866" material="cl_grey"/>
        <geom name="hip_pitch_motor_2" class="centauro_visual" type="cylinder" size="0.06" fromto="0.2129075897 -0.1650663587 -0.1191 0.1313858088 -0.2531242899 -0.1191" material="cl_orange"/>
        <geom name="thigh_2" class="centauro_visual" type="capsule" size="0.048" fromto="0.1721466993 -0.2090953243 -0.1191 0.3494214287 -0.3497726203 -0.2125315166" material="cl_dark"/>
        <geom name="knee_2" class="centauro_visual" type="cylinder" size="0.058 0.045" pos="0.3494214287 -0.3497726203 -0.2125315166" material="cl_orange"/>
        <!-- leg 3 (upper part, moves with the pelvis) -->
        <geom name="hip_yaw_motor_3" class="centauro_visual" type="cylinder" size="0.055 0.04" pos="-0.25 0.125 -0.0866" material="cl_grey"/>
        <geom name="hip_pitch_motor_3" class="centauro_visual" type="cylinder" size="0.06" fromto="-0.1313858088 0.2531242899 -0.1191 -0.2129075897 0.1650663587 -0.1191" material="cl_orange"/>
        <geom name="thigh_3" class="centauro_visual" type="capsule" size="0.048" fromto="-0.1721466993 0.2090953243 -0.1191 -0.3494216029 0.3497727815 -0.2125315166" material="cl_dark"/>
        <geom name="knee_3" class="centauro_visual" type="cylinder" size="0.058 0.045" pos="-0.3494216029 0.3497727815 -0.2125315166" material="cl_orange"/>
        <!-- leg 4 (upper part, moves with the pelvis) -->
        <geom name="hip_yaw_motor_4" class="centauro_visual" type="cylinder" size="0.055 0.04" pos="-0.25 -0.125 -0.0866" material="cl_grey"/>
        <geom name="hip_pitch_motor_4" class="centauro_visual" type="cylinder" size="0.06" fromto="-0.2129075897 -0.1650663587 -0.1191 -0.1313858088 -0.2531242899 -0.1191" material="cl_orange"/>
        <geom name="thigh_4" class="centauro_visual" type="capsule" size="0.048" fromto="-0.1721466993 -0.2090953243 -0.1191 -0.3494216029 -0.3497727815 -0.2125315166" material="cl_dark"/>
        <geom name="knee_4" class="centauro_visual" type="cylinder" size="0.058 0.045" pos="-0.3494216029 -0.3497727815 -0.2125315166" material="cl_orange"/>

        <body name="torso_2" pos="0.2 0 0.256">
          <joint name="torso_yaw" type="hinge" axis="0 0 1" range="-2.618 2.618" armature="0.1" damping="2"/>
          <inertial pos="-0.019497794 0.0045317835 0.13768283" mass="12.553731" fullinertia="0.063643392 0.02680235 0.04743015 8.939e-05 -0.00086873 -4.657e-05"/>
          <geom name="torso_2" class="centauro_body" type="capsule" size="0.1344904" fromto="0.000726 0.04781 0.074454 -0.00079 -0.047614 0.074851" material="cl_dark"/>
          <geom name="torso_waist" class="centauro_visual" type="cylinder" size="0.11 0.025" pos="0 0 0.0" material="cl_orange"/>
          <geom name="torso_chest" class="centauro_visual" type="box" size="0.09 0.13 0.105" pos="0.02 0 0.11" material="cl_dark"/>
          <geom name="torso_plate" class="centauro_visual" type="box" size="0.004 0.09 0.07" pos="0.112 0 0.12" material="cl_white"/>
          <geom name="shoulder_housing_1" class="centauro_visual" type="cylinder" size="0.065" fromto="0.01620326655 0.1179648895 0.1062071049 0.0457475 0.169137 0.116626" material="cl_orange"/>
          <geom name="shoulder_housing_2" class="centauro_visual" type="cylinder" size="0.065" fromto="0.01620326655 -0.1179648895 0.1062071049 0.0457475 -0.169137 0.116626" material="cl_orange"/>
          <body name="neck_1" pos="0.0030637045 0.0061607221 0.158">
            <inertial pos="0 0 0" mass="0.33878686" fullinertia="0.0003718568 0.0001886879 0.0005023443 -9.42983e-05 -2.80644e-05 -1.54534e-05"/>
            <!-- Collision: a capsule along the column (a cylinder's distance with a margin is unreliable, see the gripper housing). -->
            <geom name="neck_column" class="centauro_visual" type="cylinder" size="0.05 0.04" pos="0 0 0.04" material="cl_grey"/>
            <geom name="neck_column_collision" class="centauro_body" type="capsule" size="0.05 0.04" pos="0 0 0.04" rgba="0 0 0 0" group="3"/>
            <geom name="head_box" class="centauro_visual" type="box" size="0.07 0.078 0.085" pos="-0.025 0 0.155" material="cl_dark"/>
            <!-- collision stand-in for the head box: box-box contacts with the thin gripper jaws
                 can report deep false penetrations, capsule-box contacts do not -->
            <geom name="head_collision" class="centauro_body" type="capsule" size="0.08 0.06" pos="-0.025 0 0.155" rgba="0 0 0 0" group="3"/>
            <geom name="head_face" class="centauro_visual" type="box" size="0.004 0.06 0.06" pos="0.046 0 0.2" material="cl_white"/>
            <geom name="head_ear_l" class="centauro_visual" type="box" size="0.035 0.004 0.06" pos="-0.02 0.08 0.16" material="cl_orange"/>
            <geom name="head_ear_r" class="centauro_visual" type="box" size="0.035 0.004 0.06" pos="-0.02 -0.08 0.16" material="cl_orange"/>
            <body name="velodyne" pos="0.0822724 0 0.242">
              <inertial pos="0 0 0" mass="0.33878686" fullinertia="0.0003718568 0.0001886879 0.0005023443 -9.42983e-05 -2.80644e-05 -1.54534e-05"/>
              <geom name="velodyne_puck" class="centauro_visual" type="cylinder" size="0.0515 0.036" pos="0 0 0.0377" material="cl_light"/>
              <geom name="velodyne_band" class="centauro_visual" type="cylinder" size="0.0525 0.012" pos="0 0 0.04" material="cl_rubber"/>
              <body name="velodyne_calib_base_link" pos="0 0 0">
                <inertial pos="0 0 0.03585" mass="0.83" fullinertia="0.000908059425 0.000908059425 0.0011049624 0 0 0"/>
              </body>
            </body>
            <body name="head" pos="0.06 0 0.1375">
              <!-- head_pitch axis is -y: positive values tilt the camera UP, negative DOWN -->
              <joint name="head_pitch" type="hinge" axis="0 -1 0" range="-1.1 1.1" armature="0.01" damping="0.5"/>
              <inertial pos="0 0 0" mass="0.33878686" fullinertia="0.0003718568 0.0001886879 0.0005023443 -9.42983e-05 -2.80644e-05 -1.54534e-05"/>
              <geom name="head_motor" class="centauro_visual" type="capsule" size="0.0261699" fromto="0.012761 -0.065273 0.004086 0.018312 0.055903 0.000932" material="cl_grey"/>
              <body name="head_d435" pos="0.03015 0.0175 0">
                <inertial pos="0 0 0" mass="0.564" fullinertia="0.003881243 0.00049894 0.003879257 0 0 0"/>
                <geom name="head_d435" class="centauro_visual" type="box" size="0.0125 0.045 0.0125" pos="0 -0.0175 0" material="cl_light"/>
                <geom name="head_d435_glass" class="centauro_visual" type="box" size="0.001 0.04 0.009" pos="0.0126 -0.0175 0" material="cl_lens"/>
              </body>
              <!-- colour camera: looks along +x of head (forward, horizontal at head_pitch = 0), image up = +z.
                   MuJoCo camera frame: x right, y up, looks along -z.  The site has the same frame. -->
              <camera name="head_camera" pos="0.04465 0.0325 0" xyaxes="0 -1 0 0 0 1" fovy="42.5"/>
              <site name="head_camera_site" pos="0.04465 0.0325 0" xyaxes="0 -1 0 0 0 1" size="0.006"/>
            </body>
          </body>
          <body name="arm1_1" pos="0.0457475 0.169137 0.116626" quat="0.9622501806 0.08418601854 -0.02255757678 -0.2578341714">
            <joint name="j_arm1_1" type="hinge" axis="0 1 0" range="-3.312 1.615" armature="0.1" damping="1"/>
            <inertial pos="-0.0074457212 0.03410796 0.00010978102" mass="1.9628675" fullinertia="0.0053547717 0.0033923328 0.0068921413 0.00036428926 1.5089568e-05 5.5692312e-05"/>
            <geom name="arm1_1" class="centauro_left" type="capsule" size="0.05590872" fromto="-0.000737 0.051053 0.000286 0.0364 0.055429 -0.00024" material="cl_dark"/>
            <geom name="arm1_1_ring" class="centauro_visual" type="cylinder" size="0.062" fromto="0 -0.014 0 0 0.014 0" material="cl_orange"/>
            <body name="arm1_2" pos="-0.09015 0.062 0" quat="0.9961947079 -0.08715563058 0 0">
              <joint name="j_arm1_2" type="hinge" axis="1 0 0" range="0.02 3.431" armature="0.1" damping="1"/>
              <inertial pos="0.058142302 5.7450803e-05 -0.077477683" mass="1.8595811" fullinertia="0.013776643 0.015677464 0.0046317657 3.7788675e-05 0.0037690171 -9.4893549e-06"/>
              <geom name="arm1_2" class="centauro_left" type="capsule" size="0.0560516" fromto="0.037052 1e-06 -0.006192 0.090424 0 -0.122526" material="cl_dark"/>
              <geom name="arm1_2_ring" class="centauro_visual" type="cylinder" size="0.062" fromto="-0.014 0 0 0.014 0 0" material="cl_orange"/>
              <body name="arm1_3" pos="0.09015 0 -0.21815">
                <joint name="j_arm1_3" type="hinge" axis="0 0 1" range="-2.552 2.566" armature="0.08" damping="1"/>
                <inertial pos="0.014625194 0.0008172672 -0.028333545" mass="1.6678109" fullinertia="0.0064480435 0.0073372077 0.0036738448 -0.00015639093 0.0012205359 8.9941532e-05"/>
                <geom name="arm1_3" class="centauro_left" type="capsule" size="0.07168968" fromto="-7e-06 4e-06 -0.007396 0.014622 -0.008186 -0.065862" material="cl_grey"/>
                <geom name="arm1_3_ring" class="centauro_visual" type="cylinder" size="0.058" fromto="0 0 -0.014 0 0 0.014" material="cl_orange"/>
                <body name="arm1_4" pos="0.045 0.05515 -0.074">
                  <joint name="j_arm1_4" type="hinge" axis="0 1 0" range="-2.465 0.28" armature="0.08" damping="1"/>
                  <inertial pos="-0.0076833067 -0.040302205 -0.043492779" mass="1.3157289" fullinertia="0.004330394 0.0038539919 0.0017594689 -0.00011737391 -0.00041923199 -0.00079573038"/>
                  <geom name="arm1_4" class="centauro_left" type="capsule" size="0.04803432" fromto="-0.014976 -0.055102 -0.080907 5.6e-05 -0.026598 4.9e-05" material="cl_dark"/>
                  <geom name="arm1_4_ring" class="centauro_visual" type="cylinder" size="0.056" fromto="0 -0.014 0 0 0.014 0" material="cl_orange"/>
                  <body name="arm1_5" pos="-0.015 -0.05515 -0.095">
                    <joint name="j_arm1_5" type="hinge" axis="0 0 1" range="-2.569 2.562" armature="0.05" damping="1"/>
                    <inertial pos="-0.00011079615 0.011590836 -0.07816026" mass="1.4908547" fullinertia="0.0085692128 0.0077454159 0.0027441921 1.7856252e-05 1.9379365e-05 -0.00032860094"/>
                    <geom name="arm1_5" class="centauro_left" type="capsule" size="0.06432864" fromto="-8e-06 -0.002412 -0.123645 1e-06 0.013936 -0.040897" material="cl_grey"/>
                    <geom name="arm1_5_ring" class="centauro_visual" type="cylinder" size="0.05" fromto="0 0 -0.014 0 0 0.014" material="cl_orange"/>
                    <body name="arm1_6" pos="0 0.049 -0.156">
                      <joint name="j_arm1_6" type="hinge" axis="0 1 0" range="-1.529 1.509" armature="0.05" damping="1"/>
                      <inertial pos="-4.6502396e-06 -0.038014094 -0.069926878" mass="1.1263612" fullinertia="0.0051871784 0.0048037789 0.0012771388 2.724437e-05 2.2833496e-06 -0.00072165653"/>
                      <geom name="arm1_6" class="centauro_left" type="capsule" size="0.04666104" fromto="3.8e-05 -0.052327 -0.11393 -3.6e-05 -0.034584 -0.001065" material="cl_dark"/>
                      <geom name="arm1_6_ring" class="centauro_visual" type="cylinder" size="0.045" fromto="0 -0.014 0 0 0.014 0" material="cl_orange"/>
                      <body name="arm1_7" pos="0 -0.049 -0.174">
                        <joint name="j_arm1_7" type="hinge" axis="0 0 1" range="-2.565 2.569" armature="0.05" damping="1"/>
                        <inertial pos="0 0 0.03127057" mass="0.27966428" fullinertia="0.00014415192 0.0001441701 6.0500616e-05 9.8651826e-08 0 0"/>
                        <geom name="arm1_7" class="centauro_left" type="capsule" size="0.0207073" fromto="0.00119 -0.004426 0.010134 -0.00119 0.004426 0.010134" material="cl_dark"/>
                        <geom name="arm1_7_ring" class="centauro_visual" type="cylinder" size="0.03" fromto="0 0 -0.014 0 0 0.014" material="cl_orange"/>
                        <body name="ft_arm1" pos="0 0 0">
                          <inertial pos="8.2161929e-05 0.0026334189 -0.016465877" mass="0.37827821" fullinertia="0.00023321716 0.00020626291 0.00027399881 2.3681435e-06 -1.8039102e-06 3.158829e-05"/>
                        </body>
                        <body name="arm1_8" pos="0 0 0">
                          <inertial pos="-1.0072498e-05 3.7590658e-05 0.019772332" mass="1.27" fullinertia="0.0023061092 0.0023053155 0.0030675616 2.9181758e-07 -2.1246684e-07 7.9290978e-07"/>
                          <geom name="ball1" class="centauro_left" type="sphere" size="0.0709883" pos="0 1.5e-06 -0.010502" material="cl_light"/>
                          <site name="left_ee" pos="0 1.5e-06 -0.010502" size="0.01" rgba="0 1 0 0.5"/>
                          <site name="left_ball_tip" pos="0 0 -0.07" size="0.006" rgba="1 0 0 0.5"/>
                          <site name="left_ft_site" pos="0 0 0" size="0.006" rgba="0 0 1 0.5"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="arm2_1" pos="0.0457475 -0.169137 0.116626" quat="0.9622501806 -0.08418601854 -0.02255757678 0.2578341714">
            <joint name="j_arm2_1" type="hinge" axis="0 1 0" range="-3.3458 1.6012" armature="0.1" damping="1"/>
            <inertial pos="-0.0074457212 -0.03410796 0.00010978102" mass="1.9628675" fullinertia="0.0053547717 0.0033923328 0.0068921413 -0.00036428926 1.5089568e-05 -5.5692312e-05"/>
            <geom name="arm2_1" class="centauro_right" type="capsule" size="0.05590872" fromto="-0.000737 -0.051053 0.000286 0.0364 -0.055429 -0.00024" material="cl_dark"/>
            <geom name="arm2_1_ring" class="centauro_visual" type="cylinder" size="0.062" fromto="0 -0.014 0 0 0.014 0" material="cl_orange"/>
            <body name="arm2_2" pos="-0.09015 -0.062 0" quat="0.9961947079 0.08715563058 0 0">
              <joint name="j_arm2_2" type="hinge" axis="1 0 0" range="-3.4258 -0.0138" armature="0.1" damping="1"/>
              <inertial pos="0.058142302 -5.7450803e-05 -0.077477683" mass="1.8595811" fullinertia="0.013776643 0.015677464 0.0046317657 -3.7788675e-05 0.0037690171 9.4893549e-06"/>
              <geom name="arm2_2" class="centauro_right" type="capsule" size="0.0560516" fromto="0.037052 -1e-06 -0.006192 0.090424 0 -0.122526" material="cl_dark"/>
              <geom name="arm2_2_ring" class="centauro_visual" type="cylinder" size="0.062" fromto="-0.014 0 0 0.014 0 0" material="cl_orange"/>
              <body name="arm2_3" pos="0.09015 0 -0.21815">
                <joint name="j_arm2_3" type="hinge" axis="0 0 1" range="-2.5614 2.5606" armature="0.08" damping="1"/>
                <inertial pos="0.014625194 -0.0008172672 -0.028333545" mass="1.6678109" fullinertia="0.0064480435 0.0073372077 0.0036738448 0.00015639093 0.0012205359 -8.9941532e-05"/>
                <geom name="arm2_3" class="centauro_right" type="capsule" size="0.07168968" fromto="-7e-06 -4e-06 -0.007396 0.014622 0.008186 -0.065862" material="cl_grey"/>
                <geom name="arm2_3_ring" class="centauro_visual" type="cylinder" size="0.058" fromto="0 0 -0.014 0 0 0.014" material="cl_orange"/>
                <body name="arm2_4" pos="0.045 -0.05515 -0.074">
                  <joint name="j_arm2_4" type="hinge" axis="0 1 0" range="-2.4794 0.2886" armature="0.08" damping="1"/>
                  <inertial pos="-0.0076833067 0.040302205 -0.043492779" mass="1.3157289" fullinertia="0.004330394 0.0038539919 0.0017594689 0.00011737391 -0.00041923199 0.00079573038"/>
                  <geom name="arm2_4" class="centauro_right" type="capsule" size="0.04803432" fromto="-0.014976 0.055102 -0.080907 5.6e-05 0.026598 4.9e-05" material="cl_dark"/>
                  <geom name="arm2_4_ring" class="centauro_visual" type="cylinder" size="0.056" fromto="0 -0.014 0 0 0.014 0" material="cl_orange"/>
                  <body name="arm2_5" pos="-0.015 0.05515 -0.095">
                    <joint name="j_arm2_5" type="hinge" axis="0 0 1" range="-2.5394 2.5546" armature="0.05" damping="1"/>
                    <inertial pos="-0.00011079615 -0.011590836 -0.07816026" mass="1.4908547" fullinertia="0.0085692128 0.0077454159 0.0027441921 -1.7856252e-05 1.9379365e-05 0.00032860094"/>
                    <geom name="arm2_5" class="centauro_right" type="capsule" size="0.06432864" fromto="-8e-06 0.002412 -0.123645 1e-06 -0.013936 -0.040897" material="cl_grey"/>
                    <geom name="arm2_5_ring" class="centauro_visual" type="cylinder" size="0.05" fromto="0 0 -0.014 0 0 0.014" material="cl_orange"/>
                    <body name="arm2_6" pos="0 -0.049 -0.156">
                      <joint name="j_arm2_6" type="hinge" axis="0 1 0" range="-1.5154 1.5156" armature="0.05" damping="1"/>
                      <inertial pos="-4.6502396e-06 0.038014094 -0.069926878" mass="1.1263612" fullinertia="0.0051871784 0.0048037789 0.0012771388 -2.724437e-05 2.2833496e-06 0.00072165653"/>
                      <geom name="arm2_6" class="centauro_right" type="capsule" size="0.04666104" fromto="3.8e-05 0.052327 -0.11393 -3.6e-05 0.034584 -0.001065" material="cl_dark"/>
                      <geom name="arm2_6_ring" class="centauro_visual" type="cylinder" size="0.045" fromto="0 -0.014 0 0 0.014 0" material="cl_orange"/>
                      <body name="arm2_7" pos="0 0.049 -0.174">
                        <joint name="j_arm2_7" type="hinge" axis="0 0 1" range="-2.5554 2.5686" armature="0.05" damping="1"/>
                        <inertial pos="0 0 0.03127057" mass="0.27966428" fullinertia="0.00014415192 0.0001441701 6.0500616e-05 -9.8651826e-08 0 0"/>
                        <geom name="arm2_7" class="centauro_right" type="capsule" size="0.0207073" fromto="0.00119 0.004426 0.010134 -0.00119 -0.004426 0.010134" material="cl_dark"/>
                        <geom name="arm2_7_ring" class="centauro_visual" type="cylinder" size="0.03" fromto="0 0 -0.014 0 0 0.014" material="cl_orange"/>
                        <body name="ft_arm2" pos="0 0 0">
                          <inertial pos="8.2161929e-05 -0.0026334189 -0.016465877" mass="0.37827821" fullinertia="0.00023321716 0.00020626291 0.00027399881 -2.3681435e-06 -1.8039102e-06 -3.158829e-05"/>
                        </body>
                        <body name="arm2_8" pos="0 0 0">
                          <inertial pos="0 0 -0.004" mass="0.05" diaginertia="2e-5 2e-5 3e-5"/>
                          <geom name="dagana_flange" class="centauro_visual" type="cylinder" size="0.04 0.005" pos="0 0 -0.005" material="cl_grey"/>
                          <!-- DAGANA-like 1-DoF beak gripper. Frame: +z tool axis, +x opening direction
                               (bottom jaw -> top jaw), +y hinge axis of the top jaw. dagana_jaw = 0 closed, 1.0 open. -->
                          <body name="dagana_base" pos="0 0 -0.01" quat="0 1 0 0">
                            <inertial pos="-0.01 0 0.05" mass="0.9" diaginertia="0.0016 0.0018 0.0009"/>
                            <!-- Collision: a sphere around the housing cylinder (corners within 4 mm). With a
                                 margin, MuJoCo 2.2's cylinder-box distance jumps (general convex collision
                                 inflated by the margin: 8.3 cm to 1.9 cm in one step), which defeats the
                                 collision avoidance; sphere-box distances are exact. -->
                            <geom name="dagana_housing" class="centauro_visual" type="cylinder" size="0.045 0.03" pos="0 0 0.03" material="cl_dark"/>
                            <geom name="dagana_housing_collision" class="centauro_right" type="sphere" size="0.05" pos="0 0 0.03" rgba="0 0 0 0" group="3"/>
                            <geom name="dagana_motor" class="centauro_visual" type="box" size="0.022 0.03 0.035" pos="0.04 0 0.03" material="cl_orange"/>
                            <geom name="dagana_ring" class="centauro_visual" type="cylinder" size="0.047 0.006" pos="0 0 0.008" material="cl_orange"/>
                            <geom name="dagana_bottom_jaw" class="centauro_jaw" type="box" size="0.007 0.0225 0.06" pos="-0.007 0 0.12" material="cl_grey"/>
                            <geom name="dagana_bottom_jaw_shell_a" class="centauro_jaw_shell" fromto="-0.007 0.0155 0.065 -0.007 0.0155 0.175"/>
                            <geom name="dagana_bottom_jaw_shell_b" class="centauro_jaw_shell" fromto="-0.007 -0.0155 0.065 -0.007 -0.0155 0.175"/>
                            <geom name="dagana_bottom_root" class="centauro_right" type="box" size="0.012 0.0225 0.012" pos="-0.012 0 0.06" material="cl_dark" margin="0" gap="0"/>
                            <site name="right_ee" pos="0.025 0 0.12" size="0.008" rgba="0 1 0 0.5" group="3"/>
                            <site name="right_tip" pos="0 0 0.18" size="0.006" rgba="1 0 0 0.5" group="3"/>
                            <site name="right_ft_site" pos="0 0 0" size="0.006" rgba="0 0 1 0.5" group="3"/>
                            <body name="dagana_top_jaw" pos="0 0 0.06">
                              <inertial pos="0.007 0 0.06" mass="0.15" diaginertia="0.000205 0.000185 0.000028"/>
                              <joint name="dagana_jaw" type="hinge" axis="0 1 0" range="0 1.1" armature="0.01" damping="0.5"/>
                              <geom name="dagana_top_jaw" class="centauro_jaw" type="box" size="0.007 0.0225 0.06" pos="0.007 0 0.06" material="cl_orange"/>
                              <geom name="dagana_top_jaw_shell_a" class="centauro_jaw_shell" fromto="0.007 0.0155 0.005 0.007 0.0155 0.115"/>
                              <geom name="dagana_top_jaw_shell_b" class="centauro_jaw_shell" fromto="0.007 -0.0155 0.005 0.007 -0.0155 0.115"/>
                              <geom name="dagana_top_knuckle" class="centauro_visual" type="cylinder" size="0.014 0.0265" pos="0.006 0 0" quat="0.7071067812 0.7071067812 0 0" material="cl_dark"/>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso_2" body2="arm1_2"/>
    <exclude body1="torso_2" body2="arm2_2"/>
    <exclude body1="torso_2" body2="arm1_3"/>
    <exclude body1="torso_2" body2="arm2_3"/>
    <exclude body1="neck_1" body2="arm1_1"/>
    <exclude body1="neck_1" body2="arm2_1"/>
    <exclude body1="neck_1" body2="arm1_2"/>
    <exclude body1="neck_1" body2="arm2_2"/>
    <exclude body1="pelvis" body2="arm1_1"/>
    <exclude body1="pelvis" body2="arm2_1"/>
    <exclude body1="arm2_6" body2="dagana_base"/>
    <exclude body1="arm2_7" body2="dagana_top_jaw"/>
    <exclude body1="arm2_6" body2="dagana_top_jaw"/>
    <exclude body1="arm1_6" body2="arm1_8"/>
    <exclude body1="arm2_6" body2="arm2_8"/>
  </contact>

  <actuator>
    <!-- base: velocity servos, ctrl = joint velocity (world-frame x/y in m/s, yaw in rad/s) -->
    <velocity name="base_x" joint="base_x" kv="8000" ctrlrange="-1.5 1.5" forcerange="-8000 8000"/>
    <velocity name="base_y" joint="base_y" kv="8000" ctrlrange="-1.5 1.5" forcerange="-8000 8000"/>
    <velocity name="base_yaw" joint="base_yaw" kv="1500" ctrlrange="-1.5 1.5" forcerange="-3000 3000"/>
    <!-- torque motors: ctrl = joint force/torque, range = URDF effort -->
    <motor name="pelvis_z" joint="pelvis_z" ctrlrange="-3000 3000"/>
    <motor name="torso_yaw" joint="torso_yaw" ctrlrange="-147 147"/>
    <motor name="j_arm1_1" joint="j_arm1_1" ctrlrange="-147 147"/>
    <motor name="j_arm1_2" joint="j_arm1_2" ctrlrange="-147 147"/>
    <motor name="j_arm1_3" joint="j_arm1_3" ctrlrange="-147 147"/>
    <motor name="j_arm1_4" joint="j_arm1_4" ctrlrange="-147 147"/>
    <motor name="j_arm1_5" joint="j_arm1_5" ctrlrange="-55 55"/>
    <motor name="j_arm1_6" joint="j_arm1_6" ctrlrange="-55 55"/>
    <motor name="j_arm1_7" joint="j_arm1_7" ctrlrange="-28.32 28.32"/>
    <motor name="j_arm2_1" joint="j_arm2_1" ctrlrange="-147 147"/>
    <motor name="j_arm2_2" joint="j_arm2_2" ctrlrange="-147 147"/>
    <motor name="j_arm2_3" joint="j_arm2_3" ctrlrange="-147 147"/>
    <motor name="j_arm2_4" joint="j_arm2_4" ctrlrange="-147 147"/>
    <motor name="j_arm2_5" joint="j_arm2_5" ctrlrange="-55 55"/>
    <motor name="j_arm2_6" joint="j_arm2_6" ctrlrange="-55 55"/>
    <motor name="j_arm2_7" joint="j_arm2_7" ctrlrange="-28.32 28.32"/>
    <motor name="head_pitch" joint="head_pitch" ctrlrange="-20 20"/>
    <!-- gripper: position servo, ctrl = target jaw angle (0 closed .. 1.0 open) -->
    <position name="dagana_jaw" joint="dagana_jaw" kp="50" ctrlrange="0 1.1" forcerange="-8 8"/>
  </actuator>

  <sensor>
    <!-- ground-truth wrist wrenches (force exerted on the end-effector subtree, site frame) -->
    <force name="left_wrist_force" site="left_ft_site"/>
    <torque name="left_wrist_torque" site="left_ft_site"/>
    <force name="right_wrist_force" site="right_ft_site"/>
    <torque name="right_wrist_torque" site="right_ft_site"/>
  </sensor>
</mujoco>
