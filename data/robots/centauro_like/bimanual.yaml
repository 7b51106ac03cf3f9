# Bimanual grasp and transport of objects of unknown mass (thesis §6.3) for the CENTAURO-like
# robot: the object's marker, the grasp laws, the hands, the autonomous approach.
marker:                      # ArUco marker on the object's top (data/textures/aruco_4x4_50_id7.png)
  dictionary: DICT_4X4_50
  id: 7
  size_m: 0.10               # side of the black square, m (measure it on a printed marker)
grasp:
  initial_force_n: 45        # squeeze before the mass is known, N per hand (thesis: 45/40/35)
  safety_gain: 1.4           # k in f = k m g / (2 mu_s)
  static_friction: 0.6       # mu_s assumed at the contacts
  mass_samples: 500          # force samples (1 kHz cycles) averaged into the mass estimate
  force_ramp_s: 1.0          # the squeeze goes from the initial force to f in this time
  damping: [2500, 2500, 2500]   # D of the cooperative admittance, N s/m
  stiffness: [200, 200, 200]    # K (leader-follower), N/m
  max_correction_speed: 0.05    # m/s, per hand
  lift_m: 0.05               # lift before the mass is estimated, m
hands:
  left: {site: left_ee, contact_offset_m: 0.071}    # ball hand: site to its surface
  right: {site: right_ee, contact_offset_m: 0.04, contact_ahead_m: 0.06}
                             # the gripper's outer face; it touches with its lower jaw's end, 6 cm
                             # ahead of the site: the approach aims that point at the face's centre
approach:
  widen_m: 0.08              # first this far outside the object's sides, m
  speed: 0.10                # hand speed limit, m/s
  gain: 2.0                  # 1/s on the hand position error
transport:                   # the operator's TPO Cartesian input while the object is held
  gain: 0.25                 # object velocity per N of the right wrist's virtual force, m/(N s)
  max_speed: 0.06            # m/s
  base_gain: 0.6             # base velocity per N of the left wrist's force (drive directly), m/(N s)
