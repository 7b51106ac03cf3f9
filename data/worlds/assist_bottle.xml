<!-- Marionette world: the assistive table with a capped bottle (thesis 8.3.2: the robot holds the
     bottle by its cap, the user holds the bottle with the healthy hand, the robot's yaw unscrews
     and screws the cap). The mission places the bottle from its seed; these are rest poses.
     The thread is two connects "cap_thread_a/_b" (bottle -> cap, on the axis), driven every step
     by the mission's ScrewThread model: the cap turns freely about the bottle's axis and rises
     with the pitch, against the thread's friction; past the last turn they let go (the cap is
     off), and a cap brought back onto the neck engages them again. The healthy hand is the mocap body
     "user_hand" (a body "user_*": part of the user for the clearance); it holds the bottle
     through the weld "hand_grip" while the user grasps it. -->
<mujoco model="assist_bottle">
  <include file="assistive_table.xml"/>
  <asset>
    <material name="pet" rgba="0.55 0.8 0.9 0.85" specular="0.5" shininess="0.6"/>
    <material name="label" rgba="0.15 0.45 0.8 1" specular="0.1" shininess="0.2"/>
    <material name="cap_mat" rgba="0.2 0.35 0.85 1" specular="0.2" shininess="0.3"/>
    <material name="glove" rgba="0.86 0.67 0.55 1" specular="0.1" shininess="0.1"/>
  </asset>
  <worldbody>
    <!-- 0.5 l PET bottle with 0.17 l of water: 6.6 cm wide, 20.5 cm to the neck's top, 0.2 kg.
         Body frame: the centre of the bottom, z up the axis. -->
    <body name="bottle" pos="-0.15 0.05 0.7502">
      <freejoint name="bottle_free"/>
      <geom name="bottle_body" type="cylinder" size="0.033 0.0845" pos="0 0 0.0855" mass="0.18" material="pet" friction="0.8 0.005 0.0001"/>
      <!-- what it stands on: an octagon of two crossed thin boxes (contact points at its corners;
           a cylinder on a box gets one point in MuJoCo 2.2 and balances on it) -->
      <geom name="bottle_base_0" type="box" size="0.0225 0.0225 0.001" pos="0 0 0.001" mass="0" rgba="0 0 0 0" friction="0.8 0.005 0.0001"/>
      <geom name="bottle_base_1" type="box" size="0.0225 0.0225 0.001" pos="0 0 0.001" quat="0.9238795 0 0 0.3826834" mass="0" rgba="0 0 0 0" friction="0.8 0.005 0.0001"/>
      <geom name="bottle_label" type="cylinder" size="0.0335 0.03" pos="0 0 0.09" mass="0" material="label" contype="0" conaffinity="0"/>
      <geom name="bottle_shoulder" type="cylinder" size="0.022 0.01" pos="0 0 0.18" mass="0.012" material="pet"/>
      <geom name="bottle_neck" type="cylinder" size="0.0135 0.0075" pos="0 0 0.1975" mass="0.008" material="pet"/>
    </body>
    <!-- the cap (a sports cap): 2.8 cm square, 2.8 cm high, 40 g (with its spout); closed, its centre 0.208 m over the bottle's bottom -->
    <body name="bottle_cap" pos="-0.15 0.05 0.9582">
      <freejoint name="cap_free"/>
      <!-- a square, ribbed cap: flat faces for the jaws (a round one gives a beak gripper's jaws
           a single contact point each to pivot about, and it slips out). Its contact parameters
           win over the jaws' (priority): MuJoCo's soft friction lets a light body held against a
           heavy load creep (slip speed ~ (1-d)/d / mass), so the impedance is near 1 -->
      <geom name="bottle_cap" type="box" size="0.014 0.014 0.014" mass="0.04" material="cap_mat" priority="2" condim="4" friction="2.5 0.05 0.001"
            solref="0.004 1" solimp="0.999 0.9999 0.001 0.5 2"/>
    </body>
    <!-- the user's healthy (right) hand, moved by the simulated user -->
    <body name="user_hand" mocap="true" pos="0.20 -0.37 0.805">
      <geom name="user_hand_palm" type="box" size="0.045 0.012 0.05" pos="0 -0.045 0" material="glove" contype="1" conaffinity="2"/>
      <geom name="user_hand_fingers" type="box" size="0.04 0.035 0.008" pos="0 -0.01 0.035" material="glove" contype="1" conaffinity="2"/>
    </body>
  </worldbody>
  <contact>
    <exclude body1="bottle" body2="bottle_cap"/>
    <exclude body1="bottle" body2="user_hand"/>
    <exclude body1="bottle_cap" body2="user_hand"/>
  </contact>
  <equality>
    <!-- the thread: two points of the axis (ScrewThread re-places them every step) -->
    <connect name="cap_thread_a" body1="bottle" body2="bottle_cap" anchor="0 0 0.198" solref="0.004 1"/>
    <connect name="cap_thread_b" body1="bottle" body2="bottle_cap" anchor="0 0 0.218" solref="0.004 1"/>
    <!-- the thread's friction: a weld re-aimed at the cap's pose every step, so only its damping of
         the relative motion acts (direct solref: no stiffness, damping 20/s) -->
    <weld name="cap_thread_friction" body1="bottle" body2="bottle_cap" relpose="0 0 0.208 1 0 0 0" solref="-0.000001 -20"/>
    <weld name="hand_grip" body1="user_hand" body2="bottle" active="false" solref="0.01 1"/>
  </equality>
</mujoco>
