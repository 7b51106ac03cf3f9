# The assistive laser interface (thesis ch. 8) for the assistive arm at its table
# (data/worlds/assistive_table.xml). World frame: table top centre at (0, 0, 0.75), x along the
# table's width, y along its length away from the seated user (at -y), z up. See the README
# section "Assistive laser interface" for what each part does.
tool_site: right_tip          # the gripper's tip: goals and keyboard motions are for this frame
camera: workspace_camera      # the RGB-D camera over the table (laser spots and the octomap)

keyboard:                     # the printed sheet (marionette keyboard --out sheet.png)
  center: [0.33, -0.10, 0.7505]   # on the table, right of the user, clear of their hands
  yaw: 0.0                    # rad; 0: the "+" row away from the user
  press_s: 1.0                # spot inside a button this long presses it (thesis: 1 s)
  linear_speed: 0.025         # m/s (thesis)
  yaw_speed: 0.25             # rad/s (thesis)

dwell:                        # environment mode: a still spot becomes a goal
  time_s: 3.0                 # thesis: 3 s
  radius_m: 0.04              # thesis: 0.04 m
  cancel_after_s: 1.0         # pointing elsewhere this long cancels an unreached goal

goal:
  approach_height_m: 0.10     # the tip stops this far above the pointed surface, tool down
  carry_height_m: 0.16        # ... while the gripper holds something (it hangs below the tip)
  table_height_m: 0.75        # world z of the table top: a held object reaches down to it at the grasp
                              # (a tall one is carried high enough: that much + approach_height_m)

planning:
  planner: RRTConnect         # any OMPL geometric planner by name (marionette bench plan --help)
  time_limit_s: 1.0
  check_resolution_rad: 0.02  # largest joint step between collision-checked states
  simplify_time_s: 0.004      # shortcutting budget; < 0: OMPL's unbounded simplifySolution
  velocity_scale: 0.5         # of the joint velocity/acceleration limits, near a person
  padding_m: 0.01             # added to every arm capsule

octomap:                      # built online from the workspace camera's depth
  resolution_m: 0.02
  pixel_stride: 4             # every 4th pixel in both directions
  crop_min: [-0.7, -0.5, 0.70]
  crop_max: [0.7, 0.5, 1.70]
  robot_filter_margin_m: 0.04 # depth points this close to the arm are the arm
  rate_hz: 2

restricted_boxes:             # never entered by a planned path (world frame)
  - {name: table, center: [0.0, 0.0, 0.385], half_size: [0.6, 0.4, 0.385]}   # up to 2 cm over the top
  - {name: user, center: [0.05, -0.72, 0.75], half_size: [0.35, 0.39, 0.75]}  # the seated user, hands included
