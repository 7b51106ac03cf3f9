# Adapters wrap one third-party library each; their headers stay inside.
add_subdirectory(urdf)     # tinyxml2: URDF -> KinematicModel
add_subdirectory(config)   # yaml-cpp: robot and mission configuration
add_subdirectory(mujoco)   # MuJoCo: simulation, MJCF -> KinematicModel, RobotIo
add_subdirectory(render)   # MuJoCo + EGL: headless RGB-D rendering
add_subdirectory(viewer)   # MuJoCo + GLFW: interactive window when a display exists
add_subdirectory(report)   # CSV, gnuplot plots, HTML report, ffmpeg video
add_subdirectory(transport)  # POSIX UDP: the socket the live links share
add_subdirectory(operator_input)  # TPO operator input: CSV playback, UDP stream
add_subdirectory(haptics)  # POSIX UDP: the wearable haptics boards (protocol in firmware/)
add_subdirectory(laser_sim)  # MuJoCo: simulated laser pointer spot, D435-like depth noise
add_subdirectory(perception)  # OpenCV: laser-spot detectors (HSV baseline), image I/O
add_subdirectory(laser_nn)  # libtorch: SpotNet laser-spot detector and its training
add_subdirectory(bt_xml)   # tinyxml2: BehaviorTree.CPP v4 XML trees, TreeNodesModel export
add_subdirectory(planning)  # OMPL + FCL + OctoMap: collision-free arm motion from depth images
add_subdirectory(groot2)   # ZeroMQ: Groot2 live monitor, .btlog transition logs
if(MARIONETTE_WITH_KDL)
  add_subdirectory(kdl)    # Orocos KDL: cross-checks and benchmark baseline
endif()
